#include "lines/edge_cache.hpp"

#include "lines/edge_order.hpp"

namespace facet::lines {

const CachedEdges& EdgeCache::get(const std::shared_ptr<const Mesh>& mesh, float creaseAngleDeg) {
    CachedEdges& entry = entries_[mesh.get()];
    // The same mesh: still alive at this address (so not a new one where a freed one was), at
    // the version it was built at. The counts are checked too, so that a mesh changed in place
    // without its version bumped can get lines drawn from its old edges, but never an index
    // past its arrays.
    const bool same = !entry.mesh.expired() && entry.version == mesh->version &&
                      entry.vertexCount == mesh->positions.size() &&
                      entry.triangleCount == mesh->triangles.size();
    if (!same) {
        entry.edges = buildEdges(*mesh);
        orderEdgesByPlace(*mesh, entry.edges);
        entry.mesh = mesh;
        entry.version = mesh->version;
        entry.vertexCount = mesh->positions.size();
        entry.triangleCount = mesh->triangles.size();
        entry.creaseAngleDeg = -1.0f;
    }
    if (entry.creaseAngleDeg != creaseAngleDeg) {
        entry.classes = classifyEdges(*mesh, entry.edges, creaseAngleDeg);
        entry.creaseAngleDeg = creaseAngleDeg;
    }
    entry.used = true;
    return entry;
}

void EdgeCache::dropUnused() {
    for (auto it = entries_.begin(); it != entries_.end();) {
        if (!it->second.used) {
            it = entries_.erase(it);
        } else {
            it->second.used = false;
            ++it;
        }
    }
}

}  // namespace facet::lines
