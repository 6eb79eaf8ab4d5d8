#include "lines/line_items.hpp"

#include <algorithm>

namespace facet::lines {
namespace {

// For each closed piece of the instance: 1 when every vertex is in front of the near plane, so
// that the eye is outside it and nothing has cut it open.
std::vector<std::uint8_t> piecesSeenWhole(const Mesh& mesh, const MeshEdges& edges,
                                          const raster::DrawData& draw, std::uint32_t firstVertex) {
    std::vector<std::uint8_t> whole(edges.closedPiece);
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        std::uint8_t& w = whole[edges.piece[f]];
        if (!w) continue;
        for (int k = 0; k < 3; ++k) {
            const glm::vec4& c = draw.clip[firstVertex + mesh.triangles[f][k]];
            if (!(c.z > -c.w && c.w > 0.0f)) w = 0;
        }
    }
    return whole;
}

}  // namespace

void collectEdges(const Scene& scene, const raster::DrawData& draw, EdgeCache& cache,
                  EdgeSelection selection, float creaseAngleDeg, bool cullClosedBacks,
                  const TriangleViews& views, LineItems& out) {
    constexpr std::uint8_t kFeature =
        kEdgeBorder | kEdgeCrease | kEdgeMaterialBoundary | kEdgeNonManifold;
    for (std::size_t n = 0; n < scene.instances.size(); ++n) {
        const Mesh& mesh = *scene.instances[n].mesh;
        if (mesh.triangles.empty()) continue;
        const CachedEdges& cached = cache.get(mesh, creaseAngleDeg);
        const MeshEdges& edges = cached.edges;
        out.items.reserve(out.items.size() + edges.edges.size());
        out.owners.reserve(out.owners.size() + edges.faces.size());
        const std::uint32_t firstVertex = draw.firstVertex[n];
        const std::uint32_t firstTriangle = draw.firstTriangle[n];
        const bool mirrored = !draw.mirrored.empty() && draw.mirrored[firstTriangle];
        std::vector<std::uint8_t> whole;
        if (cullClosedBacks) whole = piecesSeenWhole(mesh, edges, draw, firstVertex);

        for (std::size_t i = 0; i < edges.edges.size(); ++i) {
            const MeshEdges::Edge& e = edges.edges[i];
            const std::uint32_t* faces = &edges.faces[e.firstFace];
            bool toward = false, away = false, allHiddenBacks = cullClosedBacks;
            for (std::uint32_t k = 0; k < e.faceCount; ++k) {
                const std::int8_t f = views.facing[firstTriangle + faces[k]];
                // The object's outside faces the viewer where the screen winding (flipped by a
                // mirroring transform) is counter-clockwise.
                const bool towardViewer = mirrored ? f < 0 : f > 0;
                toward |= towardViewer, away |= !towardViewer;
                if (allHiddenBacks && (towardViewer || !whole[edges.piece[faces[k]]]))
                    allHiddenBacks = false;
            }
            // Where the faces toward the viewer end: next to a back face, or one seen edge-on
            // (a sphere seen along an axis has a ring of them on its outline).
            const bool silhouette = toward && away;
            if (selection == EdgeSelection::feature && !silhouette &&
                !(cached.classes[i] & kFeature))
                continue;
            LineItem item;
            item.a = firstVertex + e.v0;
            item.b = firstVertex + e.v1;
            item.ownerBegin = std::uint32_t(out.owners.size());
            item.ownerCount = std::uint16_t(std::min<std::uint32_t>(e.faceCount, UINT16_MAX));
            item.knownHidden = allHiddenBacks;
            for (std::uint32_t k = 0; k < item.ownerCount; ++k)
                out.owners.push_back(firstTriangle + faces[k]);
            out.items.push_back(item);
        }
    }
}

}  // namespace facet::lines
