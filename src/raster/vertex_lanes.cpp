#include "raster/vertex_lanes.hpp"

#include <algorithm>
#include <cstring>

#include "raster/clip.hpp"

// Compiled once per SIMD target; transformVertices dispatches to the best the CPU runs.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/vertex_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace facet::raster::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Row r of glm's mat4 · vec4 with w = 1, in its order: (m0·x + m1·y) + (m2·z + m3·1).
template <class D, class V>
V Transformed(D d, const glm::mat4& m, int r, V x, V y, V z) {
    const V xy = hn::Add(hn::Mul(hn::Set(d, m[0][r]), x), hn::Mul(hn::Set(d, m[1][r]), y));
    return hn::Add(xy, hn::Add(hn::Mul(hn::Set(d, m[2][r]), z), hn::Set(d, m[3][r])));
}

// A whole vector of vertices from `positions` (3 floats each), written to out[0 … count).
template <class D>
void TransformVector(D d, const float* positions, std::size_t count, const glm::mat4& mvp,
                     float guardX, float guardY, int width, int height, glm::vec4* clip,
                     std::uint32_t* outcode, WindowVertex* window) {
    using V = hn::Vec<D>;
    const hn::RebindToSigned<D> di;
    const hn::RebindToUnsigned<D> du;
    constexpr std::size_t kMaxLanes = hn::MaxLanes(d);
    V px, py, pz;
    hn::LoadInterleaved3(d, positions, px, py, pz);
    auto row = [&](int r) { return Transformed(d, mvp, r, px, py, pz); };
    const V cx = row(0), cy = row(1), cz = row(2), cw = row(3);

    // outcodeOf: bit k set where its plane's distance is not ≥ 0 (NaN included).
    const V zero = hn::Zero(d), gx = hn::Set(d, guardX), gy = hn::Set(d, guardY);
    auto code = hn::Zero(du);
    auto beyond = [&](V distance, int bit) {
        code = hn::Or(code, hn::IfThenElseZero(hn::RebindMask(du, hn::Not(hn::Ge(distance, zero))),
                                               hn::Set(du, std::uint32_t(1) << bit)));
    };
    beyond(hn::Add(cz, cw), 0);
    beyond(hn::Sub(cw, cz), 1);
    beyond(hn::Add(cx, hn::Mul(gx, cw)), 2);
    beyond(hn::Sub(hn::Mul(gx, cw), cx), 3);
    beyond(hn::Add(cy, hn::Mul(gy, cw)), 4);
    beyond(hn::Sub(hn::Mul(gy, cw), cy), 5);
    beyond(hn::Add(cx, cw), 6);
    beyond(hn::Sub(cw, cx), 7);
    beyond(hn::Add(cy, cw), 8);
    beyond(hn::Sub(cw, cy), 9);

    // toWindow.
    const V one = hn::Set(d, 1.0f);
    const V invW = hn::Div(one, cw);
    const V nx = hn::Mul(cx, invW), ny = hn::Mul(cy, invW), nz = hn::Mul(cz, invW);
    const auto finite = hn::And(hn::And(hn::IsFinite(nx), hn::IsFinite(ny)), hn::IsFinite(nz));
    const auto unclipped = hn::Eq(hn::And(code, hn::Set(du, kClipPlanes)), hn::Zero(du));
    code = hn::Or(code, hn::IfThenElseZero(hn::AndNot(hn::RebindMask(du, finite), unclipped),
                                           hn::Set(du, kNoProjection)));
    const V halfWidth = hn::Set(d, 0.5f * float(width)),
            halfHeight = hn::Set(d, 0.5f * float(height));
    const V x = hn::Add(hn::Mul(nx, halfWidth), halfWidth);
    const V yUp = hn::Add(hn::Mul(ny, halfHeight), halfHeight);
    const V subpixels = hn::Set(d, float(kSubpixelOne));
    const auto fixedX = hn::NearestInt(hn::Mul(x, subpixels));
    const auto fixedY = hn::Sub(hn::Set(di, std::int32_t(height * kSubpixelOne)),
                                hn::NearestInt(hn::Mul(yUp, subpixels)));
    const V fy = hn::Sub(hn::Set(d, float(height)), yUp);
    const V z = hn::Min(hn::Max(hn::Mul(hn::Add(nz, one), hn::Set(d, 0.5f)), zero), one);

    HWY_ALIGN float lanes[8][kMaxLanes];
    HWY_ALIGN std::int32_t fixed[2][kMaxLanes];
    HWY_ALIGN std::uint32_t codes[kMaxLanes];
    hn::Store(cx, d, lanes[0]), hn::Store(cy, d, lanes[1]);
    hn::Store(cz, d, lanes[2]), hn::Store(cw, d, lanes[3]);
    hn::Store(x, d, lanes[4]), hn::Store(fy, d, lanes[5]);
    hn::Store(z, d, lanes[6]), hn::Store(invW, d, lanes[7]);
    hn::Store(fixedX, di, fixed[0]), hn::Store(fixedY, di, fixed[1]);
    hn::Store(code, du, codes);
    for (std::size_t k = 0; k < count; ++k) {
        if (clip) clip[k] = {lanes[0][k], lanes[1][k], lanes[2][k], lanes[3][k]};
        outcode[k] = codes[k];
        window[k] = {fixed[0][k], fixed[1][k], lanes[4][k], lanes[5][k], lanes[6][k], lanes[7][k]};
    }
}

void TransformVertices(const glm::vec3* positions, std::size_t count, const glm::mat4& mvp,
                       float guardX, float guardY, int width, int height, glm::vec4* clip,
                       std::uint32_t* outcode, WindowVertex* window) {
    const hn::ScalableTag<float> d;
    const std::size_t lanes = hn::Lanes(d);
    const float* p = &positions[0].x;
    std::size_t i = 0;
    for (; i + lanes <= count; i += lanes)
        TransformVector(d, p + 3 * i, lanes, mvp, guardX, guardY, width, height,
                        clip ? clip + i : nullptr, outcode + i, window + i);
    if (i == count) return;
    // The last, partial vector from a copy (loads past the positions could leave the pages).
    HWY_ALIGN float rest[3 * hn::MaxLanes(d)] = {};
    std::memcpy(rest, p + 3 * i, (count - i) * 3 * sizeof(float));
    TransformVector(d, rest, count - i, mvp, guardX, guardY, width, height,
                    clip ? clip + i : nullptr, outcode + i, window + i);
}

// A whole vector of vertices' eye-space positions and normals (positions and normals: 3 floats
// each, normals null for none), written for out's vertices [0, count).
template <class D>
void EyeVector(D d, const float* positions, const float* normals, std::size_t count,
               const glm::mat4& modelView, const glm::mat3& normalMatrix, const EyeOutputs& out) {
    using V = hn::Vec<D>;
    constexpr std::size_t kMaxLanes = hn::MaxLanes(d);
    V px, py, pz;
    hn::LoadInterleaved3(d, positions, px, py, pz);
    // glm's mat4 · vec4 with w = 1, then glm's vec3 / w.
    auto row = [&](int r) { return Transformed(d, modelView, r, px, py, pz); };
    const V w = row(3);
    V v[6] = {hn::Div(row(0), w), hn::Div(row(1), w), hn::Div(row(2), w)};
    v[3] = v[4] = v[5] = hn::Zero(d);
    if (normals) {
        V nx, ny, nz;
        hn::LoadInterleaved3(d, normals, nx, ny, nz);
        // glm's mat3 · vec3, left to right, then length = sqrt((x·x + y·y) + z·z).
        auto turned = [&](int r) {
            return hn::Add(hn::Add(hn::Mul(hn::Set(d, normalMatrix[0][r]), nx),
                                   hn::Mul(hn::Set(d, normalMatrix[1][r]), ny)),
                           hn::Mul(hn::Set(d, normalMatrix[2][r]), nz));
        };
        const V tx = turned(0), ty = turned(1), tz = turned(2);
        const V length =
            hn::Sqrt(hn::Add(hn::Add(hn::Mul(tx, tx), hn::Mul(ty, ty)), hn::Mul(tz, tz)));
        const auto positive = hn::Gt(length, hn::Zero(d));
        v[3] = hn::IfThenElseZero(positive, hn::Div(tx, length));
        v[4] = hn::IfThenElseZero(positive, hn::Div(ty, length));
        v[5] = hn::IfThenElseZero(positive, hn::Div(tz, length));
    }
    const bool whole = count == hn::Lanes(d);
    for (int k = 0; k < 6; ++k) {
        if (!out.rows[k]) continue;
        if (whole) {
            hn::StoreU(v[k], d, out.rows[k]);
        } else {
            HWY_ALIGN float lanes[kMaxLanes];
            hn::Store(v[k], d, lanes);
            std::memcpy(out.rows[k], lanes, count * sizeof(float));
        }
    }
    for (int a = 0; a < 2; ++a) {
        glm::vec3* to = a == 0 ? out.positions : out.normals;
        if (!to) continue;
        if (whole) {
            hn::StoreInterleaved3(v[3 * a], v[3 * a + 1], v[3 * a + 2], d, &to[0].x);
        } else {
            HWY_ALIGN float lanes[3 * kMaxLanes];
            hn::StoreInterleaved3(v[3 * a], v[3 * a + 1], v[3 * a + 2], d, lanes);
            std::memcpy(&to[0].x, lanes, count * 3 * sizeof(float));
        }
    }
}

void EyeVertices(const glm::vec3* positions, const glm::vec3* normals, std::size_t count,
                 const glm::mat4& modelView, const glm::mat3& normalMatrix, const EyeOutputs& out) {
    const hn::ScalableTag<float> d;
    const std::size_t lanes = hn::Lanes(d);
    auto at = [&](std::size_t i) {
        EyeOutputs o;
        if (out.positions) o.positions = out.positions + i;
        if (out.normals) o.normals = out.normals + i;
        for (int k = 0; k < 6; ++k)
            if (out.rows[k]) o.rows[k] = out.rows[k] + i;
        return o;
    };
    const float* p = &positions[0].x;
    const float* n = normals ? &normals[0].x : nullptr;
    std::size_t i = 0;
    for (; i + lanes <= count; i += lanes)
        EyeVector(d, p + 3 * i, n ? n + 3 * i : nullptr, lanes, modelView, normalMatrix, at(i));
    if (i == count) return;
    // The last, partial vector from copies (loads past the arrays could leave the pages).
    HWY_ALIGN float restP[3 * hn::MaxLanes(d)] = {}, restN[3 * hn::MaxLanes(d)] = {};
    std::memcpy(restP, p + 3 * i, (count - i) * 3 * sizeof(float));
    if (n) std::memcpy(restN, n + 3 * i, (count - i) * 3 * sizeof(float));
    EyeVector(d, restP, n ? restN : nullptr, count - i, modelView, normalMatrix, at(i));
}

}  // namespace facet::raster::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace facet::raster {

HWY_EXPORT(TransformVertices);
HWY_EXPORT(EyeVertices);

void transformVertices(const glm::vec3* positions, std::size_t count, const glm::mat4& mvp,
                       float guardX, float guardY, int width, int height, glm::vec4* clip,
                       std::uint32_t* outcode, WindowVertex* window) {
    HWY_DYNAMIC_DISPATCH(TransformVertices)
    (positions, count, mvp, guardX, guardY, width, height, clip, outcode, window);
}

void eyeVertices(const glm::vec3* positions, const glm::vec3* normals, std::size_t count,
                 const glm::mat4& modelView, const glm::mat3& normalMatrix, const EyeOutputs& out) {
    HWY_DYNAMIC_DISPATCH(EyeVertices)(positions, normals, count, modelView, normalMatrix, out);
}

}  // namespace facet::raster
#endif
