// Visibility of lines against the frame's surfaces, decided per pixel the line crosses.
//
// Each line is clipped, projected and walked cell by cell through the pixel grid; the piece in
// each cell is judged at its midpoint p against the nearest surface at the cell's center c:
//   - no surface, or a triangle the line lies on (its owner): visible. Owners never hide their
//     own edges, so no depth fight can break a line up, whatever the slope.
//   - another triangle T: visible when z_line(p) ≤ z_T(c) + ∇z_T·(p − c) + |p − c|·(|∇z_T| +
//     |∇z_F|) + 2⁻²⁰, F the owner with the steepest slope. T's plane is carried from c to p;
//     the slope margin covers T not reaching p: on a convex solid the plane of a front face F
//     supports the whole solid, so z_F(c) ≤ z_T(c), hence z_T(p) − z_line(p) ≥
//     −|∇z_T − ∇z_F|·|p − c| and a visible edge always passes.
//     A hidden line passes only where it is within the depth T gains over |p − c| ≤ 0.71 px,
//     i.e. where it comes out from behind T within that pixel.
// So visibility changes are placed to the pixel cell the line crosses them in (a piece is at
// most √2 px long), and whether a piece is visible is exact whenever the center's surface
// covers the piece.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include <facet/render.hpp>

#include "lines/line_items.hpp"
#include "lines/triangle_views.hpp"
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
void cutIntoRuns(const LineItems& lines, const raster::DrawData& draw, const TriangleViews& views,
                 const Frame& frame, const raster::SurfaceIds* ids, bool keepHidden, float margin,
                 RunBlocks& out);

}  // namespace facet::lines
