// How a color channel is stored in the frame's RGBA8 pixels.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace facet::raster {

// Float to 8-bit unorm as llvmpipe converts it: scale by 255, round half to even.
inline std::uint8_t toUnorm8(float c) {
    return std::uint8_t(std::lrint(std::clamp(c, 0.0f, 1.0f) * 255.0f));
}

}  // namespace facet::raster
