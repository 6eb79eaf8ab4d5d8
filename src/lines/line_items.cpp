#include "lines/line_items.hpp"

#include <algorithm>

#include <tbb/parallel_for.h>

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
                  EdgeSelection selection, float creaseAngleDeg, ClosedBacks closedBacks,
                  const TriangleViews& views, LineItems& out) {
    constexpr std::uint8_t kFeature =
        kEdgeBorder | kEdgeCrease | kEdgeMaterialBoundary | kEdgeNonManifold;
    constexpr std::size_t kEdgesPerBlock = 16384;
    for (std::size_t n = 0; n < scene.instances.size(); ++n) {
        const Mesh& mesh = *scene.instances[n].mesh;
        if (mesh.triangles.empty()) continue;
        const CachedEdges& cached = cache.get(mesh, creaseAngleDeg);
        const MeshEdges& edges = cached.edges;
        const std::uint32_t firstVertex = draw.firstVertex[n];
        const std::uint32_t firstTriangle = draw.firstTriangle[n];
        const bool mirrored = !draw.mirrored.empty() && draw.mirrored[firstTriangle];
        const bool cull = draw.options.cullBackFaces;
        std::vector<std::uint8_t> whole;
        if (closedBacks != ClosedBacks::seen)
            whole = piecesSeenWhole(mesh, edges, draw, firstVertex);

        // 0: not drawn; 1: drawn; 2: drawn, known hidden.
        auto choose = [&](std::size_t i) -> int {
            const MeshEdges::Edge& e = edges.edges[i];
            const std::uint32_t* faces = &edges.faces[e.firstFace];
            bool toward = false, away = false, hiddenBacks = closedBacks != ClosedBacks::seen;
            bool drawnFace = !cull;
            for (std::uint32_t k = 0; k < e.faceCount; ++k) {
                const std::int8_t f = views.facing[firstTriangle + faces[k]];
                drawnFace |= f > 0;  // GL culls by the winding on screen
                // The object's outside faces the viewer where the screen winding (flipped by a
                // mirroring transform) is counter-clockwise.
                const bool towardViewer = mirrored ? f < 0 : f > 0;
                toward |= towardViewer, away |= !towardViewer;
                if (hiddenBacks && (towardViewer || !whole[edges.piece[faces[k]]]))
                    hiddenBacks = false;
            }
            // Where the faces toward the viewer end: next to a back face, or one seen edge-on
            // (a sphere seen along an axis has a ring of them on its outline).
            const bool silhouette = toward && away;
            if (!drawnFace) return 0;  // every face culled, as glPolygonMode(GL_LINE) culls
            if (selection == EdgeSelection::feature && !silhouette &&
                !(cached.classes[i] & kFeature))
                return 0;
            if (hiddenBacks) return closedBacks == ClosedBacks::dropped ? 0 : 2;
            return 1;
        };

        // Two passes over blocks of edges in parallel: count, then write at the block's place.
        const std::size_t blocks = (edges.edges.size() + kEdgesPerBlock - 1) / kEdgesPerBlock;
        std::vector<std::size_t> itemStart(blocks + 1, 0), ownerStart(blocks + 1, 0);
        tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
            const std::size_t end = std::min(edges.edges.size(), (b + 1) * kEdgesPerBlock);
            for (std::size_t i = b * kEdgesPerBlock; i < end; ++i) {
                if (!choose(i)) continue;
                ++itemStart[b + 1];
                ownerStart[b + 1] += std::min<std::uint32_t>(edges.edges[i].faceCount, UINT16_MAX);
            }
        });
        itemStart[0] = out.items.size(), ownerStart[0] = out.owners.size();
        for (std::size_t b = 0; b < blocks; ++b) {
            itemStart[b + 1] += itemStart[b];
            ownerStart[b + 1] += ownerStart[b];
        }
        out.items.resize(itemStart[blocks]);
        out.owners.resize(ownerStart[blocks]);
        tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
            std::size_t item = itemStart[b], owner = ownerStart[b];
            const std::size_t end = std::min(edges.edges.size(), (b + 1) * kEdgesPerBlock);
            for (std::size_t i = b * kEdgesPerBlock; i < end; ++i) {
                const int chosen = choose(i);
                if (!chosen) continue;
                const MeshEdges::Edge& e = edges.edges[i];
                LineItem& line = out.items[item++];
                line.a = firstVertex + e.v0;
                line.b = firstVertex + e.v1;
                line.ownerBegin = std::uint32_t(owner);
                line.ownerCount = std::uint16_t(std::min<std::uint32_t>(e.faceCount, UINT16_MAX));
                line.knownHidden = chosen == 2;
                for (std::uint32_t k = 0; k < line.ownerCount; ++k)
                    out.owners[owner++] = firstTriangle + edges.faces[e.firstFace + k];
            }
        });
    }
}

}  // namespace facet::lines
