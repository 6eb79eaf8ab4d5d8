// Back faces of closed pieces seen from outside. Every sight line that reaches such a face has
// entered the piece through one of its front faces first, so no eye can see the face: its edges
// are hidden without a test, and a line drawing's surfaces need not draw it.
#pragma once

#include <cstdint>
#include <vector>

#include <facet/edges.hpp>
#include <facet/mesh.hpp>

#include "lines/triangle_views.hpp"

namespace facet::lines {

// For each piece of the instance's mesh: 1 when it is closed, every vertex lies in front of the
// near plane and no face is translucent (DrawData::translucent, empty when none is), so that the
// eye is outside it, nothing has cut it open and nothing shows what is behind its front faces.
// (Into `whole`, whose array is reused.)
void closedPiecesSeenWhole(const MeshEdges& edges, const TriangleViews& views,
                           const std::vector<std::uint8_t>& translucent,
                           std::uint32_t firstTriangle, std::vector<std::uint8_t>& whole);

// Sets kUnseenBack for each face of the instance that lies on a piece seen whole and whose
// outside (by the piece's volume, MeshEdges::insideOut) is not toward the viewer; with `hidden`
// (the frame's DrawData::dropFaces), drops it there too.
void markUnseenBackFaces(const Mesh& mesh, const MeshEdges& edges,
                         const std::vector<std::uint8_t>& seenWhole, std::uint32_t firstTriangle,
                         TriangleViews& views, std::vector<std::uint8_t>* hidden);

}  // namespace facet::lines
