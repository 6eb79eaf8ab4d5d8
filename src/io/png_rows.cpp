#include "io/png_rows.hpp"

// Compiled once per SIMD target; the functions below dispatch to the best the CPU runs.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "io/png_rows.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include <cstdlib>
#include <cstring>

#ifndef FACET_IO_PNG_ROWS_ONCE
#define FACET_IO_PNG_ROWS_ONCE
namespace facet::io {
namespace {

enum Filter : std::uint8_t { kNone = 0, kSub = 1, kUp = 2, kAverage = 3, kPaeth = 4 };

// The specification's predictors of a byte from the bytes to its left (a), above (b) and
// above-left (c), one byte at a time: for the bytes of a row's first pixel and its last few,
// which the lanes do not cover.
std::uint8_t predictOne(Filter filter, int a, int b, int c) {
    switch (filter) {
        case kNone:
            return 0;
        case kSub:
            return std::uint8_t(a);
        case kUp:
            return std::uint8_t(b);
        case kAverage:
            return std::uint8_t((a + b) >> 1);
        case kPaeth: {
            const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b),
                      pc = std::abs(p - c);
            return std::uint8_t(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
        }
    }
    return 0;
}

// A filtered byte's magnitude as a signed number (−128 is 128: it fits a byte).
std::uint32_t magnitude(std::uint8_t v) {
    return v < 128 ? v : 256u - v;
}

}  // namespace
}  // namespace facet::io
#endif

HWY_BEFORE_NAMESPACE();
namespace facet::io::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<std::uint8_t>;
using V = hn::Vec<D>;

// The four predictions of a vector of bytes from their left (a), above (b) and above-left (c)
// neighbours. Paeth's without leaving bytes: pa = |b − c| and pb = |a − c|, and
// pc = |(b − c) + (a − c)| is pa + pb when the two differences have one sign and |pa − pb|
// otherwise (saturated at 255, which pa and pb never exceed, so the comparisons are unchanged).
struct Predictions {
    V sub, up, average, paeth;
};

HWY_INLINE V AbsDiff(V x, V y) {
    return hn::Sub(hn::Max(x, y), hn::Min(x, y));
}

HWY_INLINE Predictions Predict(D d, V a, V b, V c) {
    const V average = hn::Sub(hn::AverageRound(a, b), hn::And(hn::Xor(a, b), hn::Set(d, 1)));
    const V pa = AbsDiff(b, c), pb = AbsDiff(a, c);
    const V bAtLeastC = hn::VecFromMask(d, hn::Eq(hn::Max(b, c), b));
    const V aAtLeastC = hn::VecFromMask(d, hn::Eq(hn::Max(a, c), a));
    const V pc =
        hn::IfThenElse(hn::Eq(bAtLeastC, aAtLeastC), hn::SaturatedAdd(pa, pb), AbsDiff(pa, pb));
    const auto aWins = hn::Eq(hn::Min(pa, hn::Min(pb, pc)), pa);
    const auto bWins = hn::Eq(hn::Min(pb, pc), pb);
    return {a, b, average, hn::IfThenElse(aWins, a, hn::IfThenElse(bWins, b, c))};
}

// The filtered bytes' magnitudes, summed in 64-bit lanes.
HWY_INLINE hn::Vec<hn::Repartition<std::uint64_t, D>> Magnitudes(D d, V filtered) {
    return hn::SumsOf8(hn::Min(filtered, hn::Sub(hn::Zero(d), filtered)));
}

void PackRgb(const std::uint8_t* HWY_RESTRICT rgba, std::size_t pixels,
             std::uint8_t* HWY_RESTRICT rgb) {
    const D d;
    const std::size_t lanes = hn::Lanes(d);
    std::size_t i = 0;
    for (; i + lanes <= pixels; i += lanes) {
        V r, g, b, a;
        hn::LoadInterleaved4(d, rgba + 4 * i, r, g, b, a);
        hn::StoreInterleaved3(r, g, b, d, rgb + 3 * i);
    }
    for (; i < pixels; ++i)
        for (int k = 0; k < 3; ++k) rgb[3 * i + k] = rgba[4 * i + k];
}

void FilterRow(const std::uint8_t* HWY_RESTRICT row, const std::uint8_t* HWY_RESTRICT above,
               std::size_t bytes, int pixel, std::uint8_t* HWY_RESTRICT out) {
    const D d;
    const hn::Repartition<std::uint64_t, D> d64;
    const std::size_t lanes = hn::Lanes(d), px = std::size_t(pixel);
    const std::size_t head = std::min(px, bytes);
    // Lanes cover [head, body); the bytes before and after are taken one at a time.
    const std::size_t body = bytes < px + lanes ? head : head + (bytes - head) / lanes * lanes;
    auto at = [&](const std::uint8_t* r, std::size_t x) { return x < px || !r ? 0 : r[x - px]; };
    auto aboveAt = [&](std::size_t x) { return above ? int(above[x]) : 0; };
    const int filters = above ? 5 : 2;  // the first row: None and Sub

    // A row the same as the one above (a background's) is Up's, its bytes all zero, unless it is
    // all zero itself, when None's cost is as low and None comes first. (What the costs would
    // say, without their passes: Sub's is 0 only for a row of zeros too, and Average and Paeth
    // come after Up.)
    if (above && std::memcmp(row, above, bytes) == 0) {
        const bool zeros = row[0] == 0 && std::memcmp(row, row + 1, bytes - 1) == 0;
        out[0] = zeros ? kNone : kUp;
        std::memset(out + 1, 0, bytes);
        return;
    }
    std::uint32_t cost[5] = {};
    auto costOne = [&](std::size_t x) {
        const int a = at(row, x), b = aboveAt(x), c = above ? at(above, x) : 0;
        for (int f = 0; f < filters; ++f)
            cost[f] += magnitude(std::uint8_t(row[x] - predictOne(Filter(f), a, b, c)));
    };
    for (std::size_t x = 0; x < head; ++x) costOne(x);
    auto sums = hn::Zero(d64);
    auto sumSub = sums, sumUp = sums, sumAverage = sums, sumPaeth = sums;
    if (above) {
        for (std::size_t x = head; x < body; x += lanes) {
            const V v = hn::LoadU(d, row + x);
            const Predictions p = Predict(d, hn::LoadU(d, row + x - px), hn::LoadU(d, above + x),
                                          hn::LoadU(d, above + x - px));
            sums = hn::Add(sums, Magnitudes(d, v));
            sumSub = hn::Add(sumSub, Magnitudes(d, hn::Sub(v, p.sub)));
            sumUp = hn::Add(sumUp, Magnitudes(d, hn::Sub(v, p.up)));
            sumAverage = hn::Add(sumAverage, Magnitudes(d, hn::Sub(v, p.average)));
            sumPaeth = hn::Add(sumPaeth, Magnitudes(d, hn::Sub(v, p.paeth)));
        }
    } else {
        for (std::size_t x = head; x < body; x += lanes) {
            const V v = hn::LoadU(d, row + x);
            sums = hn::Add(sums, Magnitudes(d, v));
            sumSub = hn::Add(sumSub, Magnitudes(d, hn::Sub(v, hn::LoadU(d, row + x - px))));
        }
    }
    const hn::Vec<decltype(d64)> laneSums[5] = {sums, sumSub, sumUp, sumAverage, sumPaeth};
    for (int f = 0; f < filters; ++f)
        cost[f] += std::uint32_t(hn::GetLane(hn::SumOfLanes(d64, laneSums[f])));
    for (std::size_t x = body; x < bytes; ++x) costOne(x);

    // The first of the least cost, in the filters' order (as libpng breaks ties).
    Filter best = kNone;
    for (int f = 1; f < filters; ++f)
        if (cost[f] < cost[best]) best = Filter(f);
    out[0] = best;
    std::uint8_t* filtered = out + 1;
    if (best == kNone) {
        std::memcpy(filtered, row, bytes);
        return;
    }
    auto filterOne = [&](std::size_t x) {
        filtered[x] = std::uint8_t(
            row[x] - predictOne(best, at(row, x), aboveAt(x), above ? at(above, x) : 0));
    };
    for (std::size_t x = 0; x < head; ++x) filterOne(x);
    for (std::size_t x = head; x < body; x += lanes) {
        const V v = hn::LoadU(d, row + x), a = hn::LoadU(d, row + x - px);
        V predicted = a;  // Sub, and the first row's only other filter
        if (best != kSub) {
            const Predictions p =
                Predict(d, a, hn::LoadU(d, above + x), hn::LoadU(d, above + x - px));
            predicted = best == kUp ? p.up : best == kAverage ? p.average : p.paeth;
        }
        hn::StoreU(hn::Sub(v, predicted), d, filtered + x);
    }
    for (std::size_t x = body; x < bytes; ++x) filterOne(x);
}

}  // namespace facet::io::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace facet::io {

HWY_EXPORT(PackRgb);
HWY_EXPORT(FilterRow);

void packRgb(const std::uint8_t* rgba, std::size_t pixels, std::uint8_t* rgb) {
    HWY_DYNAMIC_DISPATCH(PackRgb)(rgba, pixels, rgb);
}

void filterRow(const std::uint8_t* row, const std::uint8_t* above, std::size_t bytes, int pixel,
               std::uint8_t* out) {
    HWY_DYNAMIC_DISPATCH(FilterRow)(row, above, bytes, pixel, out);
}

}  // namespace facet::io
#endif
