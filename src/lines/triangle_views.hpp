// What the line stage asks of each triangle in this view, computed once per frame in one pass
// over the clip-space corners: which way it faces, and how steeply its window depth changes.
#pragma once

#include <cstdint>
#include <vector>

#include "raster/draw_data.hpp"

namespace facet::lines {

struct TriangleViews {
    // +1 counter-clockwise on screen (GL's front), −1 clockwise, 0 edge-on: the sign of the
    // homogeneous determinant of the clip-space (x, y, w), right even for corners behind the eye.
    std::vector<std::int8_t> facing;
    // |∇z| of window depth per pixel, from the plane q·c = 0 through the clip-space corners;
    // kSteep for a triangle seen edge-on.
    std::vector<float> depthSlope;
};

inline constexpr float kSteep = 1e30f;

void computeTriangleViews(const raster::DrawData& draw, int width, int height, TriangleViews& out);

}  // namespace facet::lines
