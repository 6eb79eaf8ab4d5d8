#include "raster/span_lanes.hpp"

#include <algorithm>
#include <cstring>

// Compiled once per SIMD target; gouraudSpan() dispatches to the best the CPU runs.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/span_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace facet::raster::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void GouraudSpan(const SetupTriangle& t, const glm::vec4* colors, int x, float dy,
                 std::int64_t first, std::int64_t last, bool depthTest, bool depthWrite,
                 float* depth, std::uint8_t* rgba) {
    const hn::ScalableTag<float> d;
    const hn::RebindToUnsigned<decltype(d)> du;
    using V = hn::Vec<decltype(d)>;
    using VU = hn::Vec<decltype(du)>;
    const std::size_t lanes = hn::Lanes(d);
    const V zero = hn::Zero(d), one = hn::Set(d, 1.0f), half = hn::Set(d, 0.5f);
    const V originX = hn::Set(d, t.originX);
    const V l1dx = hn::Set(d, t.l1dx), l2dx = hn::Set(d, t.l2dx);
    const V l1y = hn::Set(d, t.l1dy * dy), l2y = hn::Set(d, t.l2dy * dy);
    const V z0 = hn::Set(d, t.z0), dz1 = hn::Set(d, t.dz1), dz2 = hn::Set(d, t.dz2);
    const V invW0 = hn::Set(d, t.invW[0]), invW1 = hn::Set(d, t.invW[1]),
            invW2 = hn::Set(d, t.invW[2]);
    const V scale = hn::Set(d, 255.0f);
    const VU opaque = hn::Set(du, 0xFF000000u);
    // The last vector of a span is read and written through these when it is not whole.
    HWY_ALIGN float depthTail[hn::MaxLanes(d)] = {};
    HWY_ALIGN std::uint32_t rgbaTail[hn::MaxLanes(du)] = {};
    auto* pixels = reinterpret_cast<std::uint32_t*>(rgba);

    for (std::int64_t i = first; i <= last; i += std::int64_t(lanes)) {
        const std::size_t count = std::min<std::size_t>(lanes, std::size_t(last - i + 1));
        const auto inSpan = hn::FirstN(d, count);
        float* depthAt = depth + i;
        std::uint32_t* rgbaAt = pixels + i;
        // AVX2 and AVX-512 load and store a part of a vector without touching the rest; before
        // them, the last vector of a span goes through the tail buffers.
        constexpr bool kMasked = HWY_TARGET <= HWY_AVX2;
        if (!kMasked && count < lanes) {
            std::memcpy(depthTail, depthAt, count * sizeof(float));
            std::memcpy(rgbaTail, rgbaAt, count * sizeof(std::uint32_t));
            depthAt = depthTail, rgbaAt = rgbaTail;
        }
        // dx = float(x + i) + 0.5 − originX, l = ldx·dx + ldy·dy, z = z0 + l1·dz1 + l2·dz2
        const V dx = hn::Sub(hn::Add(hn::Iota(d, float(x + i)), half), originX);
        const V l1 = hn::Add(hn::Mul(l1dx, dx), l1y);
        const V l2 = hn::Add(hn::Mul(l2dx, dx), l2y);
        const V z = hn::Add(hn::Add(z0, hn::Mul(l1, dz1)), hn::Mul(l2, dz2));
        const V stored = kMasked ? hn::MaskedLoad(inSpan, d, depthAt) : hn::LoadU(d, depthAt);
        auto pass = inSpan;
        if (depthTest) pass = hn::And(pass, hn::Lt(z, stored));  // GL_LESS
        if (depthWrite) {
            if constexpr (kMasked)
                hn::BlendedStore(z, pass, d, depthAt);
            else
                hn::StoreU(hn::IfThenElse(pass, z, stored), d, depthAt);
        }
        // The perspective-correct weights (perspectiveWeights): l/w, over their sum.
        const V p0 = hn::Mul(hn::Sub(hn::Sub(one, l1), l2), invW0);
        const V p1 = hn::Mul(l1, invW1), p2 = hn::Mul(l2, invW2);
        const V sum = hn::Add(hn::Add(p0, p1), p2);
        const V w0 = hn::Div(p0, sum), w1 = hn::Div(p1, sum), w2 = hn::Div(p2, sum);
        // w0·c0 + w1·c1 + w2·c2, to 8 bits as toUnorm8 rounds (half to even)
        auto channel = [&](int c) {
            const V v = hn::Add(hn::Add(hn::Mul(w0, hn::Set(d, colors[0][c])),
                                        hn::Mul(w1, hn::Set(d, colors[1][c]))),
                                hn::Mul(w2, hn::Set(d, colors[2][c])));
            return hn::BitCast(du, hn::NearestInt(hn::Mul(hn::Min(hn::Max(v, zero), one), scale)));
        };
        const VU color = hn::Or(hn::Or(channel(0), hn::ShiftLeft<8>(channel(1))),
                                hn::Or(hn::ShiftLeft<16>(channel(2)), opaque));
        if constexpr (kMasked) {
            hn::BlendedStore(color, hn::RebindMask(du, pass), du, rgbaAt);
            continue;
        }
        const VU old = hn::LoadU(du, rgbaAt);
        hn::StoreU(hn::IfThenElse(hn::RebindMask(du, pass), color, old), du, rgbaAt);
        if (count < lanes) {
            std::memcpy(depth + i, depthTail, count * sizeof(float));
            std::memcpy(pixels + i, rgbaTail, count * sizeof(std::uint32_t));
        }
    }
}

}  // namespace facet::raster::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace facet::raster {

HWY_EXPORT(GouraudSpan);

void gouraudSpan(const SetupTriangle& t, const glm::vec4* colors, int x, float dy,
                 std::int64_t first, std::int64_t last, bool depthTest, bool depthWrite,
                 float* depth, std::uint8_t* rgba) {
    HWY_DYNAMIC_DISPATCH(GouraudSpan)
    (t, colors, x, dy, first, last, depthTest, depthWrite, depth, rgba);
}

}  // namespace facet::raster
#endif
