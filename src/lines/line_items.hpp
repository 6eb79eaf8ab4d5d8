// The lines of one frame before visibility: mesh edges chosen by class (and intersection lines),
// each with its clip-space ends and the triangles it lies on.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include <facet/scene.hpp>

#include "lines/edge_cache.hpp"
#include "raster/draw_data.hpp"

namespace facet::lines {

// An end shared by other lines (a welded vertex) has a key below kUniqueEnd; lines are chained
// into polylines where their keys meet.
inline constexpr std::uint64_t kUniqueEnd = 1ull << 63;

struct LineItem {
    glm::vec4 a, b;                        // clip-space ends
    std::uint64_t keyA, keyB;
    std::uint32_t ownerBegin, ownerCount;  // into LineItems::owners: DrawData triangles it lies on
    bool knownHidden;  // lies only on back faces of closed pieces, so is hidden without a test
};

struct LineItems {
    std::vector<LineItem> items;
    std::vector<std::uint32_t> owners;
    void clear() { items.clear(), owners.clear(); }
};

enum class EdgeSelection { all, feature };

// Per DrawData triangle: +1 counter-clockwise on screen (GL's front), −1 clockwise, 0 edge-on.
// From the homogeneous determinant of the clip-space (x, y, w), right even for triangles that
// reach behind the eye.
void computeFacing(const raster::DrawData& draw, std::vector<std::int8_t>& facing);

// Appends the chosen edges of every instance. With `cullClosedBacks`, edges whose faces are all
// back faces of closed pieces wholly in front of the near plane are marked knownHidden.
void collectEdges(const Scene& scene, const raster::DrawData& draw, EdgeCache& cache,
                  EdgeSelection selection, float creaseAngleDeg, bool cullClosedBacks,
                  const std::vector<std::int8_t>& facing, LineItems& out);

}  // namespace facet::lines
