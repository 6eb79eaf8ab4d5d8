// Coverage of a set-up triangle, row by row. The span of covered pixel centers on a row is
// solved exactly from the three integer edge functions (no per-pixel test, no rounding), so it is
// both the rasterizer's fast path and its definition.
#pragma once

#include <algorithm>
#include <cstdint>

#include "raster/fixed_point.hpp"
#include "raster/setup.hpp"

namespace facet::raster {

// One covered run of a row: pixels [x + first, x + last] of row y.
struct Span {
    int y;
    int x;
    std::int64_t first, last;
};

// Rows at most this many pixels wide are scanned rather than solved.
inline constexpr std::int64_t kScanBelow = 8;

// The run of a row's pixels whose points (sampleX + i·kSubpixelOne, sampleY) are inside all
// three edges, for i in [0, last]: narrows [first, last] to it (first > last: none), solved
// exactly from the edge functions.
[[gnu::always_inline]] inline void solveRun(const SetupTriangle& t, std::int64_t sampleX,
                                            std::int64_t sampleY, std::int64_t& first,
                                            std::int64_t& last) {
    for (int k = 0; k < 3; ++k) {
        const std::int64_t e = t.c[k] + t.a[k] * sampleX + t.b[k] * sampleY;
        const std::int64_t step = t.a[k] * kSubpixelOne;  // from one pixel to the next
        if (step > 0) {
            // the first i with e + i·step ≥ 0
            if (e < 0) first = std::max(first, floorDiv(-e + step - 1, step));
        } else if (step < 0) {
            // e + i·step ≥ 0 ⇔ i ≤ e / −step
            last = e < 0 ? -1 : std::min(last, e / -step);
        } else if (e < 0) {
            last = -1;
        }
    }
}

// Calls visit(span) for every row of `t` inside [x0, x1] × [y0, y1] with covered pixels.
template <class Visit>
[[gnu::always_inline]] inline void forEachSpan(const SetupTriangle& t, int x0, int y0, int x1,
                                               int y1, Visit&& visit) {
    const int minX = std::max(t.minX, x0), maxX = std::min(t.maxX, x1);
    const int minY = std::max(t.minY, y0), maxY = std::min(t.maxY, y1);
    if (minX > maxX) return;
    const std::int64_t sampleX = std::int64_t(minX) * kSubpixelOne + kHalfPixel;
    Span span;
    span.x = minX;
    for (int y = minY; y <= maxY; ++y) {
        const std::int64_t sampleY = std::int64_t(y) * kSubpixelOne + kHalfPixel;
        std::int64_t first = 0, last = maxX - minX;
        if (last < kScanBelow) {
            // A narrow box (most of a dense mesh's triangles): its centers tested one by one,
            // exact as the solve below, without its divisions. The covered ones are a run.
            std::int64_t e[3], step[3];
            for (int k = 0; k < 3; ++k) {
                e[k] = t.c[k] + t.a[k] * sampleX + t.b[k] * sampleY;
                step[k] = t.a[k] * kSubpixelOne;
            }
            // (The sign bit of the three ORed: set when any edge is negative.)
            auto inside = [&](std::int64_t i) {
                return ((e[0] + i * step[0]) | (e[1] + i * step[1]) | (e[2] + i * step[2])) >= 0;
            };
            std::int64_t i = 0;
            while (i <= last && !inside(i)) ++i;
            first = i;
            while (i <= last && inside(i)) ++i;
            last = i - 1;
            if (first > last) continue;
            span.y = y;
            span.first = first;
            span.last = last;
            visit(span);
            continue;
        }
        solveRun(t, sampleX, sampleY, first, last);
        if (first > last) continue;
        span.y = y;
        span.first = first;
        span.last = last;
        visit(span);
    }
}

}  // namespace facet::raster
