#include "lines/line_items.hpp"

#include <algorithm>

#include <tbb/parallel_for.h>

namespace facet::lines {

void collectEdges(const raster::DrawData& draw, const std::vector<InstanceEdges>& instances,
                  EdgeSelection selection, ClosedBacks closedBacks, const TriangleViews& views,
                  std::vector<std::uint8_t>& choice, LineItems& out) {
    constexpr std::uint8_t kFeature =
        kEdgeBorder | kEdgeCrease | kEdgeMaterialBoundary | kEdgeNonManifold;
    constexpr std::size_t kEdgesPerBlock = 16384;
    for (std::size_t n = 0; n < instances.size(); ++n) {
        if (!instances[n].cached) continue;
        const CachedEdges& cached = *instances[n].cached;
        const MeshEdges& edges = cached.edges;
        const std::uint32_t firstVertex = draw.firstVertex[n];
        const std::uint32_t firstTriangle = draw.firstTriangle[n];
        const bool cull = draw.options.cullBackFaces;

        // 0: not drawn; 1: drawn; 2: drawn, known hidden.
        auto choose = [&](std::size_t i) -> std::uint8_t {
            const MeshEdges::Edge& e = edges.edges[i];
            const std::uint32_t* faces = &edges.faces[e.firstFace];
            // Or together what the faces are, and together what they all are.
            std::uint8_t any = 0, all = 0xFF;
            for (std::uint32_t k = 0; k < e.faceCount; ++k) {
                const std::uint8_t f = views.flags[firstTriangle + faces[k]];
                any |= f, all &= f;
            }
            const bool toward = any & TriangleViews::kTowardViewer;
            const bool away = !(all & TriangleViews::kTowardViewer);
            const bool drawnFace = !cull || (any & TriangleViews::kWoundFront);
            const bool hiddenBacks =
                closedBacks != ClosedBacks::seen && (all & TriangleViews::kUnseenBack);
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

        // Two passes over blocks of edges in parallel: choose and count, then write at the
        // block's place.
        const std::size_t blocks = (edges.edges.size() + kEdgesPerBlock - 1) / kEdgesPerBlock;
        choice.resize(edges.edges.size());
        std::vector<std::size_t> itemStart(blocks + 1, 0), ownerStart(blocks + 1, 0);
        tbb::parallel_for(std::size_t(0), blocks, [&](std::size_t b) {
            const std::size_t end = std::min(edges.edges.size(), (b + 1) * kEdgesPerBlock);
            for (std::size_t i = b * kEdgesPerBlock; i < end; ++i) {
                choice[i] = choose(i);
                if (!choice[i]) continue;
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
                if (!choice[i]) continue;
                const MeshEdges::Edge& e = edges.edges[i];
                LineItem& line = out.items[item++];
                line.a = firstVertex + e.v0;
                line.b = firstVertex + e.v1;
                line.ownerBegin = std::uint32_t(owner);
                line.ownerCount = std::uint16_t(std::min<std::uint32_t>(e.faceCount, UINT16_MAX));
                line.knownHidden = choice[i] == 2;
                for (std::uint32_t k = 0; k < line.ownerCount; ++k)
                    out.owners[owner++] = firstTriangle + edges.faces[e.firstFace + k];
            }
        });
    }
}

}  // namespace facet::lines
