// The lines of one frame before visibility: each instance's mesh edges, each marked drawn or not
// (by class, facing and culling), and the lines that are not mesh edges (intersection lines),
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

// What becomes of a mesh edge this frame.
enum EdgeChoice : std::uint8_t {
    kNotDrawn = 0,
    kDrawn = 1,
    kKnownHidden = 2,  // lies only on back faces of closed pieces: hidden without a test
};

// One instance's edges: its mesh's (null for an empty mesh), where its vertices and triangles
// start in DrawData, and the choice for each edge.
struct MeshLines {
    const CachedEdges* cached = nullptr;
    std::uint32_t firstVertex = 0, firstTriangle = 0;
    std::vector<std::uint8_t> choice;
};

// A line that is not a mesh edge.
struct LineItem {
    std::uint32_t a, b;
    std::uint32_t ownerBegin;  // into LineItems::owners: the DrawData triangles it lies on
    std::uint16_t ownerCount;
    bool knownHidden;
};

struct LineItems {
    std::vector<MeshLines> meshes;  // per instance
    std::vector<LineItem> items;
    std::vector<std::uint32_t> owners;
    std::vector<glm::vec4> points;  // clip-space ends of lines that do not end at a vertex
    // Forgets this frame's items (the meshes' choices are made anew by chooseEdges).
    void clearItems() { items.clear(), owners.clear(), points.clear(); }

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

// Makes the choice for every edge of every mesh in `lines.meshes`; with `cullBackFaces`, the
// edges of back faces only are not drawn.
void chooseEdges(bool cullBackFaces, EdgeSelection selection, ClosedBacks closedBacks,
                 const TriangleViews& views, LineItems& lines);

// Every edge of every mesh drawn (what chooseEdges decides for a wire frame of all edges with
// nothing culled, without the faces' views).
void drawEveryEdge(LineItems& lines);

}  // namespace facet::lines
