// Visibility of lines against the frame's surfaces, decided per pixel the line crosses.
//
// Each line is clipped, projected and walked cell by cell through the pixel grid; the piece in
// each cell is judged at its midpoint p (window depth z_line(p), exact: depth is linear along a
// projected line) against the nearest surfaces the rasterizer found at the pixel centers c
// around p — its own cell's and the four surrounding p:
//   - no surface at its own cell, or a triangle the line lies on (an owner): visible.
//   - otherwise p is hidden by a surface T seen there when T is nearer at p,
//     z_T(c) + ∇z_T·(p − c) < z_line(p) − 2⁻²⁰ (T's plane carried from its center to p), and
//     T's projection holds p. Owners are never asked: a line cannot fight its own faces, so no
//     depth offset is needed and none can break a line up or let a hidden one through.
// A triangle whose corners are clipped has no window corners to test p against; the one at p's
// own cell is taken to hold it.
// Precision: visibility changes are placed to the pixel cell the line crosses them in (a piece
// is at most √2 px long), and a piece is judged exactly against every surface seen at those
// centers; a surface no center sees (a sliver thinner than a pixel) hides nothing.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include <facet/render.hpp>

#include "lines/line_items.hpp"
#include "raster/draw_data.hpp"
#include "raster/tile_raster.hpp"

namespace facet::lines {

inline constexpr std::uint32_t kUniqueEnd = UINT32_MAX;

// A straight stretch of one line, all visible or all hidden, in image coordinates.
struct Run {
    glm::vec2 a, b;
    std::uint32_t keyA,
        keyB;  // the line's end (a vertex) where the run reaches it, else kUniqueEnd
    bool visible;
};

// The runs of a frame, in item order: block after block of items (kept between frames).
using RunBlocks = std::vector<std::vector<Run>>;

// Cuts every item into runs. Without `ids` (wire frame) every line is visible. `margin`
// (pixels) keeps lines just outside the image, whose width reaches in.
void cutIntoRuns(const LineItems& lines, const raster::DrawData& draw, const Frame& frame,
                 const raster::SurfaceIds* ids, bool keepHidden, float margin, RunBlocks& out);

}  // namespace facet::lines
