// The lines of one frame before visibility: mesh edges chosen by class (and intersection lines),
// each with its clip-space ends and the triangles it lies on.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

#include <facet/scene.hpp>

#include "lines/edge_cache.hpp"
#include "lines/triangle_views.hpp"
#include "raster/draw_data.hpp"

namespace facet::lines {

// An end is a DrawData vertex (a welded mesh vertex, shared by the lines that meet there, which
// are chained into polylines through it), or with kPointEnd set, one of LineItems::points that
// no other line shares.
inline constexpr std::uint32_t kPointEnd = 1u << 31;

struct LineItem {
    std::uint32_t a, b;
    std::uint32_t ownerBegin;  // into LineItems::owners: the DrawData triangles it lies on
    std::uint16_t ownerCount;
    bool knownHidden;  // lies only on back faces of closed pieces, so is hidden without a test
};

struct LineItems {
    std::vector<LineItem> items;
    std::vector<std::uint32_t> owners;
    std::vector<glm::vec4> points;  // clip-space ends of lines that do not end at a vertex
    void clear() { items.clear(), owners.clear(), points.clear(); }

    const glm::vec4& clipOf(const raster::DrawData& draw, std::uint32_t end) const {
        return end & kPointEnd ? points[end & ~kPointEnd] : draw.clip[end];
    }
};

enum class EdgeSelection { all, feature };

// Edges whose faces are all back faces of closed pieces wholly in front of the near plane (the
// views' kUnseenBack, set unless closed backs are `seen`): no eye outside can see them.
enum class ClosedBacks {
    seen,     // drawn like any other (the wire frame)
    hidden,   // drawn as known hidden (a hidden style draws them)
    dropped,  // not drawn
};

// What collectEdges knows of each instance: its mesh's edges (null for an empty mesh).
struct InstanceEdges {
    const CachedEdges* cached = nullptr;
};

// Appends the chosen edges of every instance, in each mesh's edge order. `choice` is a work area.
void collectEdges(const raster::DrawData& draw, const std::vector<InstanceEdges>& instances,
                  EdgeSelection selection, ClosedBacks closedBacks, const TriangleViews& views,
                  std::vector<std::uint8_t>& choice, LineItems& out);

}  // namespace facet::lines
