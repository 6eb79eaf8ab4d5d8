#include "lines/segment_coverage.hpp"

#include <algorithm>
#include <cmath>

// Compiled once per SIMD target; coverBand() dispatches to the best the CPU runs.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lines/segment_coverage.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace facet::lines::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// For pixel centers at (apX, apY) from the segment's start, a to a + ab: the parameter of the
// segment's point nearest each (0 at a, 1 at a + ab).
template <class D, class V>
V NearestAlong(D d, V apX, V apY, V abX, V abY, V invLen2) {
    const V along = hn::Mul(hn::Add(hn::Mul(apX, abX), hn::Mul(apY, abY)), invLen2);
    return hn::Min(hn::Max(along, hn::Zero(d)), hn::Set(d, 1.0f));
}

// Coverage of those pixels, whose nearest points lie at t, by a line `radius` wide on either
// side: the overlap of each pixel's unit extent across the line with the line, from the
// distance to the nearest point.
template <class D, class V>
V CoverageAt(D d, V apX, V apY, V abX, V abY, V t, V radius) {
    const V zero = hn::Zero(d);
    const V dX = hn::Sub(apX, hn::Mul(t, abX));
    const V dY = hn::Sub(apY, hn::Mul(t, abY));
    const V distance = hn::Sqrt(hn::Add(hn::Mul(dX, dX), hn::Mul(dY, dY)));
    return hn::Max(zero, hn::Sub(hn::Min(hn::Set(d, 0.5f), hn::Add(distance, radius)),
                                 hn::Max(hn::Set(d, -0.5f), hn::Sub(distance, radius))));
}

#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX2
// A box of at most 4×4 pixels from (x0, y0), nearly every segment of a dense mesh's lines, in
// rows of four lanes: four rows to a vector of 16 lanes, two to one of 8. The arithmetic of a
// vector per row (the same results), a quarter or half as often. Rows past the box gain
// nothing and are only marked touched.
template <class D>
void Cover4x4(D d, const Segment& s, float radius, int x0, int y0, float* rows, std::size_t stride,
              RowSpan* touched) {
    const hn::Half<D> dHalf;
    const hn::Full128<float> d4;
    constexpr std::size_t kLanes = hn::MaxLanes(d);
    static_assert(kLanes == 8 || kLanes == 16);
    constexpr int kRowsPerVector = int(kLanes / 4);
    alignas(64) static constexpr float kColumn[16] = {0.5f, 1.5f, 2.5f, 3.5f, 0.5f, 1.5f,
                                                      2.5f, 3.5f, 0.5f, 1.5f, 2.5f, 3.5f,
                                                      0.5f, 1.5f, 2.5f, 3.5f};
    alignas(64) static constexpr float kRow[16] = {0.5f, 0.5f, 0.5f, 0.5f, 1.5f, 1.5f, 1.5f, 1.5f,
                                                   2.5f, 2.5f, 2.5f, 2.5f, 3.5f, 3.5f, 3.5f, 3.5f};
    const glm::vec2 ab = s.b - s.a;
    const float len2 = ab.x * ab.x + ab.y * ab.y;
    const auto abX = hn::Set(d, ab.x), abY = hn::Set(d, ab.y);
    const auto invLen2 = hn::Set(d, len2 > 0.0f ? 1.0f / len2 : 0.0f);
    const auto vRadius = hn::Set(d, radius);
    const auto apX =
        hn::Sub(hn::Add(hn::Set(d, float(x0)), hn::Load(d, kColumn)), hn::Set(d, s.a.x));
    for (int first = 0; first < 4; first += kRowsPerVector) {
        const auto apY = hn::Sub(hn::Add(hn::Set(d, float(y0)), hn::Load(d, kRow + 4 * first)),
                                 hn::Set(d, s.a.y));
        const auto covered = CoverageAt(d, apX, apY, abX, abY,
                                        NearestAlong(d, apX, apY, abX, abY, invLen2), vRadius);
        float* row[4];
        for (int r = 0; r < kRowsPerVector; ++r) row[r] = rows + (first + r) * stride + x0;
        if constexpr (kLanes == 16) {
            const hn::Full256<float> d8;
            const auto held =
                hn::Combine(d, hn::Combine(d8, hn::LoadU(d4, row[3]), hn::LoadU(d4, row[2])),
                            hn::Combine(d8, hn::LoadU(d4, row[1]), hn::LoadU(d4, row[0])));
            const auto kept = hn::Max(held, covered);
            const auto low = hn::LowerHalf(dHalf, kept), high = hn::UpperHalf(dHalf, kept);
            hn::StoreU(hn::LowerHalf(d4, low), d4, row[0]);
            hn::StoreU(hn::UpperHalf(d4, low), d4, row[1]);
            hn::StoreU(hn::LowerHalf(d4, high), d4, row[2]);
            hn::StoreU(hn::UpperHalf(d4, high), d4, row[3]);
        } else {
            const auto held = hn::Combine(d, hn::LoadU(d4, row[1]), hn::LoadU(d4, row[0]));
            const auto kept = hn::Max(held, covered);
            hn::StoreU(hn::LowerHalf(d4, kept), d4, row[0]);
            hn::StoreU(hn::UpperHalf(d4, kept), d4, row[1]);
        }
    }
    for (int r = 0; r < 4; ++r) {
        touched[r].first = std::min(touched[r].first, x0);
        touched[r].last = std::max(touched[r].last, x0 + 3);
    }
}
#endif

void CoverBand(const Segment* segments, std::size_t count, float radius, int width,
               std::size_t stride, int rowBegin, int rowEnd, float* coverage, RowSpan* touched,
               float* depth) {
    const hn::ScalableTag<float> d;
    const int lanes = int(hn::Lanes(d));
    const float limit = radius + 0.5f;  // farthest a covered pixel's center can be
    const auto vRadius = hn::Set(d, radius);
    const auto laneCenters = hn::Iota(d, 0.5f);
    for (std::size_t k = 0; k < count; ++k) {
        const Segment& s = segments[k];
        const glm::vec2 ab = s.b - s.a;
        const float len2 = ab.x * ab.x + ab.y * ab.y;
        const auto abX = hn::Set(d, ab.x), abY = hn::Set(d, ab.y);
        const auto invLen2 = hn::Set(d, len2 > 0.0f ? 1.0f / len2 : 0.0f);
        const auto aX = hn::Set(d, s.a.x);
        // A segment this close to level reaches every row it is near along its whole length.
        const bool level = std::abs(ab.y) < 1e-6f;
        const float invAbY = level ? 0.0f : 1.0f / ab.y;
        const int y0 = std::max(rowBegin, int(std::ceil(std::min(s.a.y, s.b.y) - limit - 0.5f)));
        const int y1 = std::min(rowEnd - 1, int(std::floor(std::max(s.a.y, s.b.y) + limit - 0.5f)));
        const auto za = hn::Set(d, s.za), dz = hn::Set(d, s.zb - s.za);
        // Distances from a row of pixel centers (x, x + 1, …) to the segment, to coverage (and
        // depth, in the rows `depth` lays out as `coverage`).
        auto cover = [&](float* row, int x, decltype(hn::Zero(d)) apY) {
            const auto apX = hn::Sub(hn::Add(hn::Set(d, float(x)), laneCenters), aX);
            const auto t = NearestAlong(d, apX, apY, abX, abY, invLen2);
            const auto covered = CoverageAt(d, apX, apY, abX, abY, t, vRadius);
            hn::StoreU(hn::Max(hn::LoadU(d, row + x), covered), d, row + x);
            if (!depth) return;
            float* nearest = depth + (row - coverage) + x;
            const auto held = hn::LoadU(d, nearest);
            const auto z = hn::MulAdd(t, dz, za);
            hn::StoreU(hn::IfThenElse(hn::Gt(covered, hn::Zero(d)), hn::Min(held, z), held), d,
                       nearest);
        };
        const int boxX0 = std::max(0, int(std::ceil(std::min(s.a.x, s.b.x) - limit - 0.5f)));
        const int boxX1 =
            std::min(width - 1, int(std::floor(std::max(s.a.x, s.b.x) + limit - 0.5f)));
        if (boxX0 > boxX1) continue;  // beside the image (its width reaches in no further)
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX2
        if (!depth && boxX1 - boxX0 < 4 && y0 <= y1 && y1 - y0 < 4 && y0 + 4 <= rowEnd) {
            Cover4x4(hn::ScalableTag<float>(), s, radius, boxX0, y0,
                     coverage + std::size_t(y0 - rowBegin) * stride, stride,
                     touched + (y0 - rowBegin));
            continue;
        }
#endif
        if (boxX1 - boxX0 < lanes) {
            // The segment's whole box is one vector wide (most lines of a dense mesh): a vector
            // per row, no span to work out.
            for (int y = y0; y <= y1; ++y) {
                cover(coverage + std::size_t(y - rowBegin) * stride, boxX0,
                      hn::Set(d, float(y) + 0.5f - s.a.y));
                RowSpan& span = touched[y - rowBegin];
                span.first = std::min(span.first, boxX0);
                span.last = std::max(span.last, boxX0 + lanes - 1);
            }
            continue;
        }
        for (int y = y0; y <= y1; ++y) {
            const float cy = float(y) + 0.5f;
            // Only the part of the segment within `limit` of the row's centers can reach them:
            // its x extent, widened by `limit`, bounds the pixels to visit.
            float t0 = 0.0f, t1 = 1.0f;
            if (!level) {
                t0 = (cy - limit - s.a.y) * invAbY, t1 = (cy + limit - s.a.y) * invAbY;
                if (t0 > t1) std::swap(t0, t1);
                t0 = std::max(t0, 0.0f), t1 = std::min(t1, 1.0f);
            }
            const float xa = s.a.x + t0 * ab.x, xb = s.a.x + t1 * ab.x;
            const int x0 = std::max(0, int(std::ceil(std::min(xa, xb) - limit - 0.5f)));
            const int x1 = std::min(width - 1, int(std::floor(std::max(xa, xb) + limit - 0.5f)));
            const auto apY = hn::Set(d, cy - s.a.y);
            float* row = coverage + std::size_t(y - rowBegin) * stride;
            int x = x0;
            for (; x <= x1; x += lanes) cover(row, x, apY);
            if (x0 > x1) continue;
            RowSpan& span = touched[y - rowBegin];
            span.first = std::min(span.first, x0);
            span.last = std::max(span.last, x - 1);
        }
    }
}

std::size_t LanesOfFloat() {
    return hn::Lanes(hn::ScalableTag<float>());
}

}  // namespace facet::lines::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace facet::lines {

HWY_EXPORT(CoverBand);

// The lanes of the target CoverBand runs on (HWY_MAX_BYTES here would be the last target
// compiled, not the one chosen).
HWY_EXPORT(LanesOfFloat);

std::size_t coverageRowPadding() {
    return HWY_DYNAMIC_DISPATCH(LanesOfFloat)();
}

void coverBand(const Segment* segments, std::size_t count, float radius, int width,
               std::size_t stride, int rowBegin, int rowEnd, float* coverage, RowSpan* touched,
               float* depth) {
    HWY_DYNAMIC_DISPATCH(CoverBand)
    (segments, count, radius, width, stride, rowBegin, rowEnd, coverage, touched, depth);
}

}  // namespace facet::lines
#endif
