#include "lines/owner_test.hpp"

// Compiled once per SIMD target; testOwners() dispatches to the best the CPU runs.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lines/owner_test.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace facet::lines::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The same arithmetic as the one-piece test in visibility.cpp (LineJudge::neighbours), lane by
// lane: the same cells, so the same answers.
std::size_t TestOwners(const double* px, const double* py, const std::uint32_t* first,
                       const std::uint32_t* second, std::size_t count,
                       const std::uint32_t* triangle, int width, int height, std::int32_t* state,
                       std::int32_t* asked) {
    const hn::ScalableTag<double> dd;
    const hn::Rebind<std::int32_t, decltype(dd)> di;
    const hn::Rebind<std::uint32_t, decltype(dd)> du;
    const std::size_t lanes = hn::Lanes(dd);
    // Cells from one conversion each (truncation is the floor above −kShift).
    constexpr int kShift = 1 << 16;
    const auto shift = hn::Set(dd, double(kShift)), shiftHalf = hn::Set(dd, kShift - 0.5);
    const auto iShift = hn::Set(di, kShift), zero = hn::Zero(di), one = hn::Set(di, 1);
    const auto lastX = hn::Set(di, width - 1), lastY = hn::Set(di, height - 1);
    const auto rowLength = hn::Set(di, width);
    const auto noSurface = hn::Set(du, UINT32_MAX);
    std::size_t askedCount = 0;
    for (std::size_t j = 0; j < count; j += lanes) {
        const auto x = hn::LoadU(dd, px + j), y = hn::LoadU(dd, py + j);
        const auto cx = hn::Sub(hn::DemoteTo(di, hn::Add(x, shift)), iShift);
        const auto cy = hn::Sub(hn::DemoteTo(di, hn::Add(y, shift)), iShift);
        const auto outside = hn::Or(hn::Or(hn::Lt(cx, zero), hn::Lt(cy, zero)),
                                    hn::Or(hn::Gt(cx, lastX), hn::Gt(cy, lastY)));
        const auto x0 = hn::Max(zero, hn::Sub(hn::DemoteTo(di, hn::Add(x, shiftHalf)), iShift));
        const auto y0 = hn::Max(zero, hn::Sub(hn::DemoteTo(di, hn::Add(y, shiftHalf)), iShift));
        const auto x1 = hn::Min(lastX, hn::Add(x0, one)), y1 = hn::Min(lastY, hn::Add(y0, one));
        const auto row0 = hn::Mul(y0, rowLength), row1 = hn::Mul(y1, rowLength);
        // Outside the image, cell 0 is read instead (and the answer is kOutside).
        auto seen = [&](decltype(zero) cell) {
            return hn::GatherIndex(du, triangle, hn::IfThenZeroElse(outside, cell));
        };
        const auto own = seen(hn::Add(hn::Mul(cy, rowLength), cx));
        const auto s00 = seen(hn::Add(row0, x0)), s01 = seen(hn::Add(row0, x1));
        const auto s10 = seen(hn::Add(row1, x0)), s11 = seen(hn::Add(row1, x1));
        const auto f = hn::LoadU(du, first + j), s = hn::LoadU(du, second + j);
        auto shows = [&](decltype(own) t) { return hn::Or(hn::Eq(t, f), hn::Eq(t, s)); };
        const auto near = hn::Or(hn::Or(hn::Eq(own, noSurface), shows(s00)),
                                 hn::Or(hn::Or(shows(s01), shows(s10)), shows(s11)));
        const auto isAsked = hn::AndNot(outside, hn::Not(hn::RebindMask(di, near)));
        const auto answer = hn::IfThenElse(isAsked, hn::Set(di, kAsked), hn::Set(di, kVisible));
        hn::StoreU(hn::IfThenElse(outside, hn::Set(di, kOutside), answer), di, state + j);
        // (lanes past `count` are not asked for)
        const auto inRange = hn::FirstN(di, count - j);
        askedCount += hn::CompressStore(hn::Iota(di, std::int32_t(j)), hn::And(isAsked, inRange),
                                        di, asked + askedCount);
    }
    return askedCount;
}

}  // namespace facet::lines::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace facet::lines {

HWY_EXPORT(TestOwners);

std::size_t testOwners(const double* px, const double* py, const std::uint32_t* first,
                       const std::uint32_t* second, std::size_t count,
                       const std::uint32_t* triangle, int width, int height, std::int32_t* state,
                       std::int32_t* asked) {
    return HWY_DYNAMIC_DISPATCH(TestOwners)(px, py, first, second, count, triangle, width, height,
                                            state, asked);
}

}  // namespace facet::lines
#endif
