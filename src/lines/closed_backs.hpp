// Back faces of closed pieces seen from outside. Every sight line that reaches such a face has
// entered the piece through one of its front faces first, so no eye can see the face: its edges
// are hidden without a test, and a line drawing's surfaces need not draw it.
#pragma once

#include <cstdint>
#include <vector>

#include <facet/edges.hpp>
#include <facet/mesh.hpp>

#include "lines/triangle_views.hpp"
#include "raster/draw_data.hpp"

namespace facet::lines {

// For each piece of the instance's mesh: 1 when it is closed and every vertex lies in front of
// the near plane, so that the eye is outside it and nothing has cut it open.
std::vector<std::uint8_t> closedPiecesSeenWhole(const Mesh& mesh, const MeshEdges& edges,
                                                const raster::DrawData& draw,
                                                std::uint32_t firstVertex);

// Whether the triangle faces the viewer: counter-clockwise on screen, or clockwise under a
// mirroring transform (the object's outside toward the eye).
inline bool towardViewer(const TriangleViews& views, const raster::DrawData& draw,
                         std::uint32_t triangle) {
    const std::int8_t f = views.facing[triangle];
    return !draw.mirrored.empty() && draw.mirrored[triangle] ? f < 0 : f > 0;
}

// Sets hidden[firstTriangle + f] for each face f of the instance that is not toward the viewer
// and lies on a piece seen whole (`hidden` holds every DrawData triangle).
void markHiddenBackFaces(const Mesh& mesh, const MeshEdges& edges,
                         const std::vector<std::uint8_t>& seenWhole, const TriangleViews& views,
                         const raster::DrawData& draw, std::uint32_t firstTriangle,
                         std::vector<std::uint8_t>& hidden);

}  // namespace facet::lines
