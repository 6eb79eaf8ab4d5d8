#include "lines/edge_cache.hpp"

#include "lines/edge_order.hpp"

namespace facet::lines {

const CachedEdges& EdgeCache::get(const std::shared_ptr<const Mesh>& mesh, float creaseAngleDeg) {
    CachedEdges& entry = cache_.get(mesh, [](const Mesh& m, CachedEdges& e) {
        e.edges = buildEdges(m);
        orderEdgesByPlace(m, e.edges);
        e.creaseAngleDeg = -1.0f;
    });
    if (entry.creaseAngleDeg != creaseAngleDeg) {
        entry.classes = classifyEdges(*mesh, entry.edges, creaseAngleDeg);
        entry.creaseAngleDeg = creaseAngleDeg;
    }
    return entry;
}

}  // namespace facet::lines
