// Intersection lines: where two triangles of the scene pass through each other (a leg entering a
// body), the segment they share. Found with a uniform grid over the eye-space bounds, each pair
// tested once (in the cell holding the low corner of the overlap of their boxes); triangles that
// share a corner are neighbors on one surface and are not tested.
#pragma once

#include "lines/line_items.hpp"
#include "raster/draw_data.hpp"

namespace facet::lines {

// Appends the intersection segments as lines owned by both triangles, in a fixed order.
void collectIntersections(const raster::DrawData& draw, LineItems& out);

}  // namespace facet::lines
