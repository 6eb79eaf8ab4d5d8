// Visibility of lines against the frame's surfaces, decided per pixel the line crosses.
//
// Each line is clipped, projected and cut into pieces of equal length, at most a pixel along
// its major axis (so at most √2 px); each piece is judged at its midpoint p (window depth
// z_line(p), exact: depth is linear along a projected line) against the nearest surfaces the
// rasterizer found at the pixel centers around p — its own cell's and the 2×2 surrounding p:
//   - visible where its own cell shows no surface, or one of those centers shows a triangle the
//     line lies on (an owner): the eye sees the line's own face right beside it (an item buffer);
//   - otherwise hidden iff a surface T seen at one of them is nearer at p than the line, by its
//     depth plane, z_T(p) < z_line(p) − 2⁻²⁰, and T's projection holds p (to 10⁻⁵ px, T being
//     nearer all over that disk). This keeps lines whose faces are too thin to cover any center
//     (foreshortened at an outline, slivers) when nothing is in front of them. The surface that
//     hid the line's previous piece is asked first (behind a wall it mostly hides the next one
//     too); any surface nearer at p whose projection holds p truly hides it.
// Owners are never asked about depth: a line cannot fight its own faces, so no depth offset is
// needed and none can break a line up or let a hidden one through. The planes and extents come
// from the setup record that drew each center (a triangle cut by the near plane is a fan of
// records; the one seen at p's own cell is taken to reach p).
// Precision: visibility changes are placed to within the piece they happen in (at most √2 px):
// where a nearer surface's outline passes between p and a center that sees the line's face, the
// piece counts as visible. A surface no center sees (a sliver thinner than a pixel) hides
// nothing.
// The work is split by job: decideVisibility (here) cuts the frame's lines into tasks run in
// parallel; lines/line_judge.cpp judges a task's lines piece by piece, asking the item buffer
// (raster/surface_ids.hpp: its triangle names, and hidesPoint for the depth planes); and
// lines/runs.cpp merges the pieces' states into runs.
#pragma once

#include <facet/render.hpp>

#include "lines/line_items.hpp"
#include "lines/line_judge.hpp"
#include "lines/runs.hpp"
#include "raster/draw_data.hpp"
#include "raster/surface_ids.hpp"

namespace facet::lines {

// The work of deciding, kept from frame to frame (no allocation a frame): the tasks the lines
// are cut into, each task's runs, and each thread's batch.
struct VisibilityWork {
    std::vector<LineTask> tasks;
    RunBlocks runs;
    JudgeBatches batches;
};

// Decides which parts of every item are visible and hands them back as runs (work.runs).
// Without `ids` (wire frame) every line is visible. `margin` (pixels) keeps lines just outside
// the image, whose width reaches in.
void decideVisibility(const LineItems& lines, const raster::DrawData& draw, const Frame& frame,
                      const raster::SurfaceIds* ids, bool keepHidden, float margin,
                      VisibilityWork& work);

}  // namespace facet::lines
