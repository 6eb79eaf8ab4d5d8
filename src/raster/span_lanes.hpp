// A span of a set-up triangle drawn in SIMD lanes, a vector of pixels at a time: depth test and
// write, then a constant color (flat), the perspective-correct interpolation of the corners'
// colors (gouraud) or no color, and the surface ids where asked for. Each lane does the scalar
// rasterizer's arithmetic in its order (tile_raster.cpp), so depths and colors are the same bits.
#pragma once

#include <cstdint>

#include <glm/vec4.hpp>

#include "raster/setup.hpp"

namespace facet::raster {

// Each draws pixels [first, last] of a row of record `t`: pixel 0 is column x, the row's
// centers lie dy below the record's origin, and every pointer is at pixel 0 of the span's row.
// Depth-tested (GL_LESS) when `depthTest`, written when `depthWrite`; colors are written with
// alpha 255, as the surfaces' pass writes them. (Everything by value, in registers: a struct
// built by the caller and read at once by the callee costs a store-forwarding stall or two a
// span, measured as 1.4× the reduced bunny's frame.)

// Gouraud: the color interpolated from the three corners' `colors`, perspective-correct, for a
// record clipping did not cut (t.baryIndex < 0: its weights are the corners' own).
void gouraudSpan(const SetupTriangle& t, const glm::vec4* colors, int x, float dy,
                 std::int64_t first, std::int64_t last, bool depthTest, bool depthWrite,
                 float* depth, std::uint8_t* rgba);

// Flat: every pixel `color`, RGBA8 in memory order.
void flatSpan(const SetupTriangle& t, std::uint32_t color, int x, float dy, std::int64_t first,
              std::int64_t last, bool depthTest, bool depthWrite, float* depth, std::uint8_t* rgba);

// Depth only, and where `triangleIds` is not null the ids `triangle` and `record` stored in it
// and in `recordIds`.
void depthSpan(const SetupTriangle& t, int x, float dy, std::int64_t first, std::int64_t last,
               bool depthTest, bool depthWrite, float* depth, std::uint32_t* triangleIds,
               std::uint32_t* recordIds, std::uint32_t triangle, std::uint32_t record);

}  // namespace facet::raster
