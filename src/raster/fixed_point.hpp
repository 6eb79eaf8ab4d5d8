// Sub-pixel fixed point, as GPUs and llvmpipe use: 8 fractional bits, so vertices snap to 1/256
// of a pixel. Window coordinates are kept inside a guard band of ±kGuardBand pixels beyond the
// viewport (clipping makes sure of it), and the viewport is at most kMaxImageSide pixels, so a
// snapped coordinate is below 2^15 · 2^8 = 2^23 in magnitude, an edge delta below 2^24, and
// the products in an edge function below 2^48: int64 holds them with room to spare.
#pragma once

#include <cstdint>

namespace facet::raster {

inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixelOne = 1 << kSubpixelBits;  // 256
inline constexpr std::int64_t kHalfPixel = kSubpixelOne / 2;      // pixel centers at +0.5
inline constexpr float kGuardBand = 8192.0f;                      // pixels beyond each side

inline std::int64_t floorDiv(std::int64_t a, std::int64_t b) {
    std::int64_t q = a / b;
    return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

}  // namespace facet::raster
