#include "raster/span_lanes.hpp"

#include <algorithm>
#include <cstring>

// Compiled once per SIMD target; the functions of the header dispatch to the best the CPU runs.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/span_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace facet::raster::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// One span, as the functions of the header describe it.
struct SpanPixels {
    int x = 0;
    float dy = 0.0f;
    std::int64_t first = 0, last = -1;
    bool depthTest = true, depthWrite = true;
    float* depth = nullptr;
    std::uint8_t* rgba = nullptr;       // null: no color
    const glm::vec4* colors = nullptr;  // the corners' colors to interpolate, or null: `color`
    std::uint32_t color = 0;
    std::uint32_t* triangleIds = nullptr;  // null: no ids
    std::uint32_t* recordIds = nullptr;
    std::uint32_t triangle = 0, record = 0;
};

// AVX2 and AVX-512 load and store a part of a vector without touching the rest; before them, a
// span's last, partial vector goes through buffers of a whole one.
constexpr bool kMasked = HWY_TARGET <= HWY_AVX2;

template <bool kColor, bool kInterpolate, bool kIds>
void Draw(const SetupTriangle& t, const SpanPixels& s) {
    const hn::ScalableTag<float> d;
    const hn::RebindToUnsigned<decltype(d)> du;
    using V = hn::Vec<decltype(d)>;
    using VU = hn::Vec<decltype(du)>;
    const std::size_t lanes = hn::Lanes(d);
    const V zero = hn::Zero(d), one = hn::Set(d, 1.0f), half = hn::Set(d, 0.5f);
    const V originX = hn::Set(d, t.originX);
    const V l1dx = hn::Set(d, t.l1dx), l2dx = hn::Set(d, t.l2dx);
    const V l1y = hn::Set(d, t.l1dy * s.dy), l2y = hn::Set(d, t.l2dy * s.dy);
    const V z0 = hn::Set(d, t.z0), dz1 = hn::Set(d, t.dz1), dz2 = hn::Set(d, t.dz2);
    const VU constant = hn::Set(du, s.color);
    const VU triangle = hn::Set(du, s.triangle), record = hn::Set(du, s.record);
    auto* const pixels = reinterpret_cast<std::uint32_t*>(s.rgba);

    // The lanes' colors: w0·c0 + w1·c1 + w2·c2 with the perspective-correct weights
    // (perspectiveWeights: l/w over their sum), to 8 bits as toUnorm8 rounds (half to even).
    auto interpolated = [&](V l1, V l2) {
        const V p0 = hn::Mul(hn::Sub(hn::Sub(one, l1), l2), hn::Set(d, t.invW[0]));
        const V p1 = hn::Mul(l1, hn::Set(d, t.invW[1])), p2 = hn::Mul(l2, hn::Set(d, t.invW[2]));
        const V sum = hn::Add(hn::Add(p0, p1), p2);
        const V w0 = hn::Div(p0, sum), w1 = hn::Div(p1, sum), w2 = hn::Div(p2, sum);
        auto channel = [&](int c) {
            const V v = hn::Add(hn::Add(hn::Mul(w0, hn::Set(d, s.colors[0][c])),
                                        hn::Mul(w1, hn::Set(d, s.colors[1][c]))),
                                hn::Mul(w2, hn::Set(d, s.colors[2][c])));
            const V clamped = hn::Min(hn::Max(v, zero), one);
            return hn::BitCast(du, hn::NearestInt(hn::Mul(clamped, hn::Set(d, 255.0f))));
        };
        return hn::Or(hn::Or(channel(0), hn::ShiftLeft<8>(channel(1))),
                      hn::Or(hn::ShiftLeft<16>(channel(2)), hn::Set(du, 0xFF000000u)));
    };

    // Stores v's lanes where `mask` is set into count ≤ lanes pixels from p.
    auto store = [&](auto dTag, auto v, auto mask, auto* p, std::size_t count) {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (kMasked) {
            hn::BlendedStore(v, mask, dTag, p);
        } else if (count == lanes) {
            hn::StoreU(hn::IfThenElse(mask, v, hn::LoadU(dTag, p)), dTag, p);
        } else {
            HWY_ALIGN T whole[hn::MaxLanes(dTag)] = {};
            std::memcpy(whole, p, count * sizeof(T));
            hn::Store(hn::IfThenElse(mask, v, hn::Load(dTag, whole)), dTag, whole);
            std::memcpy(p, whole, count * sizeof(T));
        }
    };

    for (std::int64_t i = s.first; i <= s.last; i += std::int64_t(lanes)) {
        const std::size_t count = std::min<std::size_t>(lanes, std::size_t(s.last - i + 1));
        const auto inSpan = hn::FirstN(d, count);
        // dx = float(x + i) + 0.5 − originX, l = ldx·dx + ldy·dy, z = z0 + l1·dz1 + l2·dz2
        const V dx = hn::Sub(hn::Add(hn::Iota(d, float(s.x + i)), half), originX);
        const V l1 = hn::Add(hn::Mul(l1dx, dx), l1y);
        const V l2 = hn::Add(hn::Mul(l2dx, dx), l2y);
        const V z = hn::Add(hn::Add(z0, hn::Mul(l1, dz1)), hn::Mul(l2, dz2));
        auto pass = inSpan;
        if (s.depthTest) {
            V stored;
            if constexpr (kMasked) {
                stored = hn::MaskedLoad(inSpan, d, s.depth + i);
            } else if (count == lanes) {
                stored = hn::LoadU(d, s.depth + i);
            } else {
                HWY_ALIGN float whole[hn::MaxLanes(d)] = {};
                std::memcpy(whole, s.depth + i, count * sizeof(float));
                stored = hn::Load(d, whole);
            }
            pass = hn::And(pass, hn::Lt(z, stored));
        }
        if (s.depthWrite) store(d, z, pass, s.depth + i, count);
        const auto passU = hn::RebindMask(du, pass);
        if constexpr (kIds) {
            store(du, triangle, passU, s.triangleIds + i, count);
            store(du, record, passU, s.recordIds + i, count);
        }
        if constexpr (kColor && kInterpolate)
            store(du, interpolated(l1, l2), passU, pixels + i, count);
        else if constexpr (kColor)
            store(du, constant, passU, pixels + i, count);
    }
}

void GouraudSpan(const SetupTriangle& t, const glm::vec4* colors, int x, float dy,
                 std::int64_t first, std::int64_t last, bool depthTest, bool depthWrite,
                 float* depth, std::uint8_t* rgba) {
    SpanPixels s;
    s.x = x, s.dy = dy, s.first = first, s.last = last;
    s.depthTest = depthTest, s.depthWrite = depthWrite, s.depth = depth;
    s.rgba = rgba, s.colors = colors;
    Draw<true, true, false>(t, s);
}

void FlatSpan(const SetupTriangle& t, std::uint32_t color, int x, float dy, std::int64_t first,
              std::int64_t last, bool depthTest, bool depthWrite, float* depth,
              std::uint8_t* rgba) {
    SpanPixels s;
    s.x = x, s.dy = dy, s.first = first, s.last = last;
    s.depthTest = depthTest, s.depthWrite = depthWrite, s.depth = depth;
    s.rgba = rgba, s.color = color;
    Draw<true, false, false>(t, s);
}

void DepthSpan(const SetupTriangle& t, int x, float dy, std::int64_t first, std::int64_t last,
               bool depthTest, bool depthWrite, float* depth, std::uint32_t* triangleIds,
               std::uint32_t* recordIds, std::uint32_t triangle, std::uint32_t record) {
    SpanPixels s;
    s.x = x, s.dy = dy, s.first = first, s.last = last;
    s.depthTest = depthTest, s.depthWrite = depthWrite, s.depth = depth;
    s.triangleIds = triangleIds, s.recordIds = recordIds, s.triangle = triangle, s.record = record;
    if (triangleIds)
        Draw<false, false, true>(t, s);
    else
        Draw<false, false, false>(t, s);
}

}  // namespace facet::raster::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace facet::raster {

HWY_EXPORT(GouraudSpan);
HWY_EXPORT(FlatSpan);
HWY_EXPORT(DepthSpan);

void gouraudSpan(const SetupTriangle& t, const glm::vec4* colors, int x, float dy,
                 std::int64_t first, std::int64_t last, bool depthTest, bool depthWrite,
                 float* depth, std::uint8_t* rgba) {
    HWY_DYNAMIC_DISPATCH(GouraudSpan)
    (t, colors, x, dy, first, last, depthTest, depthWrite, depth, rgba);
}

void flatSpan(const SetupTriangle& t, std::uint32_t color, int x, float dy, std::int64_t first,
              std::int64_t last, bool depthTest, bool depthWrite, float* depth,
              std::uint8_t* rgba) {
    HWY_DYNAMIC_DISPATCH(FlatSpan)
    (t, color, x, dy, first, last, depthTest, depthWrite, depth, rgba);
}

void depthSpan(const SetupTriangle& t, int x, float dy, std::int64_t first, std::int64_t last,
               bool depthTest, bool depthWrite, float* depth, std::uint32_t* triangleIds,
               std::uint32_t* recordIds, std::uint32_t triangle, std::uint32_t record) {
    HWY_DYNAMIC_DISPATCH(DepthSpan)
    (t, x, dy, first, last, depthTest, depthWrite, depth, triangleIds, recordIds, triangle, record);
}

}  // namespace facet::raster
#endif
