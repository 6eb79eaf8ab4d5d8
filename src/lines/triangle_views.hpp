// What the line stage asks of each triangle in this view, in one byte per triangle: which way it
// faces, and whether any eye could see it at all.
#pragma once

#include <cstdint>
#include <vector>

#include "raster/draw_data.hpp"

namespace facet::lines {

struct TriangleViews {
    // Counter-clockwise on screen (GL's front face, what culling keeps): the sign of the
    // homogeneous determinant of the clip-space (x, y, w), right even for corners behind the eye.
    static constexpr std::uint8_t kWoundFront = 1;
    // The object's outside faces the eye: wound front, or wound back under a mirroring transform.
    static constexpr std::uint8_t kTowardViewer = 2;
    // A back face of a closed piece seen from outside (closed_backs.hpp): no eye can see it.
    static constexpr std::uint8_t kUnseenBack = 4;
    // Every corner lies in front of the near plane.
    static constexpr std::uint8_t kBeforeNear = 8;
    std::vector<std::uint8_t> flags;
};

// Sets kWoundFront, kTowardViewer (a triangle seen edge-on has neither) and kBeforeNear.
void computeTriangleViews(const raster::DrawData& draw, TriangleViews& out);

}  // namespace facet::lines
