// What the line stage asks of each triangle in this view, computed once per frame in one pass
// over the clip-space corners: which way it faces.
#pragma once

#include <cstdint>
#include <vector>

#include "raster/draw_data.hpp"

namespace facet::lines {

struct TriangleViews {
    // +1 counter-clockwise on screen (GL's front), −1 clockwise, 0 edge-on: the sign of the
    // homogeneous determinant of the clip-space (x, y, w), right even for corners behind the eye.
    std::vector<std::int8_t> facing;
};

void computeTriangleViews(const raster::DrawData& draw, TriangleViews& out);

}  // namespace facet::lines
