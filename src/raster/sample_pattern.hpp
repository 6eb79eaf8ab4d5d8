// Where a pixel's samples lie under multisampling: the standard positions of Direct3D and Vulkan
// (Mesa's u_default_sample_positions, which llvmpipe uses), in GL's window space from the
// pixel's lower-left corner, y up, as GL puts them in a framebuffer it renders to. Kept in the
// rasterizer's fixed point (1/256 pixel: every position is a multiple of 1/16) and turned to its
// rows, y down: a sample at y up above the pixel's bottom lies 1 − y below its top.
#pragma once

#include <algorithm>
#include <cstdint>

#include "raster/fixed_point.hpp"

namespace facet::raster {

inline constexpr int kMaxSamples = 16;

// The box a pixel's samples span, in fixed-point units right of and below its top-left corner:
// which pixels a triangle's bounding box may reach.
struct SampleBox {
    std::int32_t lowX = kHalfPixel, highX = kHalfPixel, lowY = kHalfPixel, highY = kHalfPixel;
};

struct SamplePattern {
    int count = 1;
    // Sample s at (x[s], y[s]) fixed-point units right of and below the pixel's top-left corner.
    std::int32_t x[kMaxSamples] = {kHalfPixel};
    std::int32_t y[kMaxSamples] = {kHalfPixel};
    SampleBox box;
};

// Whether `count` samples a pixel is a pattern there is (1, 2, 4, 8 or 16).
inline bool isSampleCount(int count) {
    return count == 1 || count == 2 || count == 4 || count == 8 || count == 16;
}

// The pattern of `count` samples (isSampleCount).
inline SamplePattern samplePattern(int count) {
    // In sixteenths of a pixel, GL's window space (y up), sample by sample.
    static constexpr std::int32_t k1[][2] = {{8, 8}};
    static constexpr std::int32_t k2[][2] = {{12, 12}, {4, 4}};
    static constexpr std::int32_t k4[][2] = {{6, 2}, {14, 6}, {2, 10}, {10, 14}};
    static constexpr std::int32_t k8[][2] = {{9, 5},  {7, 11}, {13, 9},  {5, 3},
                                             {3, 13}, {1, 7},  {11, 15}, {15, 1}};
    static constexpr std::int32_t k16[][2] = {
        {9, 9},  {7, 5}, {5, 10}, {12, 7}, {3, 6}, {10, 13}, {13, 11}, {11, 3},
        {6, 14}, {8, 1}, {4, 2},  {2, 12}, {0, 8}, {15, 4},  {14, 15}, {1, 0}};
    const std::int32_t(*positions)[2] = count == 2    ? k2
                                        : count == 4  ? k4
                                        : count == 8  ? k8
                                        : count == 16 ? k16
                                                      : k1;
    SamplePattern p;
    p.count = isSampleCount(count) ? count : 1;
    constexpr std::int32_t kSixteenth = std::int32_t(kSubpixelOne / 16);
    for (int s = 0; s < p.count; ++s) {
        p.x[s] = positions[s][0] * kSixteenth;
        p.y[s] = std::int32_t(kSubpixelOne) - positions[s][1] * kSixteenth;
    }
    p.box.lowX = *std::min_element(p.x, p.x + p.count);
    p.box.highX = *std::max_element(p.x, p.x + p.count);
    p.box.lowY = *std::min_element(p.y, p.y + p.count);
    p.box.highY = *std::max_element(p.y, p.y + p.count);
    return p;
}

}  // namespace facet::raster
