// A span of a gouraud triangle drawn in SIMD lanes: depth test and write, perspective-correct
// weights and the interpolated color, a vector of pixels at a time. Each lane does the scalar
// rasterizer's arithmetic in its order (tile_raster.cpp), so depths and colors are the same bits.
#pragma once

#include <cstdint>

#include <glm/vec4.hpp>

#include "raster/setup.hpp"

namespace facet::raster {

// Pixels [first, last] of the span of record `t` whose pixel 0 is column x, on the row whose
// centers lie dy below the record's origin: each depth-tested (GL_LESS) when `depthTest`, its
// depth written when `depthWrite`, and where it passes given the color interpolated from the
// corners' `colors` as RGBA8 with alpha 255. `depth` and `rgba` point at pixel 0. For records
// not cut by clipping (t.baryIndex < 0).
void gouraudSpan(const SetupTriangle& t, const glm::vec4* colors, int x, float dy,
                 std::int64_t first, std::int64_t last, bool depthTest, bool depthWrite,
                 float* depth, std::uint8_t* rgba);

}  // namespace facet::raster
