#include "lines/line_items.hpp"

#include <tbb/parallel_for.h>

namespace facet::lines {

void chooseEdges(bool cullBackFaces, EdgeSelection selection, ClosedBacks closedBacks,
                 const TriangleViews& views, LineItems& lines) {
    constexpr std::uint8_t kFeature =
        kEdgeBorder | kEdgeCrease | kEdgeMaterialBoundary | kEdgeNonManifold;
    for (MeshLines& mesh : lines.meshes) {
        if (!mesh.cached) continue;
        const CachedEdges& cached = *mesh.cached;
        const MeshEdges& edges = cached.edges;
        const std::uint8_t* flags = &views.flags[mesh.firstTriangle];
        mesh.choice.resize(edges.edges.size());
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, edges.edges.size(), 16384), [&](const auto& range) {
                for (std::size_t i = range.begin(); i != range.end(); ++i) {
                    const MeshEdges::Edge& e = edges.edges[i];
                    const std::uint32_t* faces = &edges.faces[e.firstFace];
                    // Or together what the faces are, and together what they all are.
                    std::uint8_t any = 0, all = 0xFF;
                    for (std::uint32_t k = 0; k < e.faceCount; ++k) {
                        const std::uint8_t f = flags[faces[k]];
                        any |= f, all &= f;
                    }
                    // Where the faces toward the viewer end: next to a back face, or one seen
                    // edge-on (a sphere seen along an axis has a ring of them on its outline).
                    const bool silhouette = (any & TriangleViews::kTowardViewer) &&
                                            !(all & TriangleViews::kTowardViewer);
                    std::uint8_t choice = kDrawn;
                    if (cullBackFaces && !(any & TriangleViews::kWoundFront))
                        choice = kNotDrawn;  // every face culled, as glPolygonMode(GL_LINE) culls
                    else if (selection == EdgeSelection::feature && !silhouette &&
                             !(cached.classes[i] & kFeature))
                        choice = kNotDrawn;
                    else if (closedBacks != ClosedBacks::seen && (all & TriangleViews::kUnseenBack))
                        choice = closedBacks == ClosedBacks::dropped ? kNotDrawn : kKnownHidden;
                    mesh.choice[i] = choice;
                }
            });
    }
}

void drawEveryEdge(LineItems& lines) {
    for (MeshLines& mesh : lines.meshes)
        if (mesh.cached) mesh.choice.assign(mesh.cached->edges.edges.size(), kDrawn);
}

}  // namespace facet::lines
