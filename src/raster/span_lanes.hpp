// A span of a set-up triangle drawn in SIMD lanes, a vector of pixels at a time: depth test and
// write, then a constant color (flat), the perspective-correct interpolation of the corners'
// colors (gouraud) or no color, and the surface ids where asked for. Each lane does the scalar
// rasterizer's arithmetic in its order (tile_raster.cpp), so depths and colors are the same bits.
#pragma once

#include <cstdint>

#include <glm/vec4.hpp>

#include "raster/setup.hpp"

namespace facet::raster {

// Pixels [first, last] of a row of a record: pixel 0 is column x, and the row's centers lie dy
// below the record's origin. Every pointer is at pixel 0 of the span's row.
struct SpanPixels {
    int x = 0;
    float dy = 0.0f;
    std::int64_t first = 0, last = -1;
    bool depthTest = true, depthWrite = true;  // GL_LESS
    float* depth = nullptr;
    std::uint8_t* rgba = nullptr;          // null: no color (a depth and ids pass)
    const glm::vec4* colors = nullptr;     // the three corners' colors to interpolate, or null:
    std::uint32_t color = 0;               // every pixel this RGBA8 (in memory order)
    std::uint32_t* triangleIds = nullptr;  // null: no ids
    std::uint32_t* recordIds = nullptr;
    std::uint32_t triangle = 0, record = 0;
};

// Draws the span's pixels of `t`, which clipping did not cut (t.baryIndex < 0: its weights are
// the corners' own). Colors are written with alpha 255, as the surfaces' pass writes them.
void drawSpan(const SetupTriangle& t, const SpanPixels& span);

}  // namespace facet::raster
