// Edges are a property of a mesh, not of a frame: built once and kept while the mesh is drawn
// (geometry/per_mesh_cache.hpp says how a mesh is known again).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <facet/edges.hpp>

#include "geometry/per_mesh_cache.hpp"

namespace facet::lines {

struct CachedEdges {
    MeshEdges edges;
    float creaseAngleDeg = -1.0f;
    std::vector<std::uint8_t> classes;  // classifyEdges at creaseAngleDeg
};

class EdgeCache {
  public:
    // The edges and classes of `mesh`, building them when the mesh is new or has changed.
    const CachedEdges& get(const std::shared_ptr<const Mesh>& mesh, float creaseAngleDeg);
    // Forgets meshes not asked for since the last call.
    void dropUnused() { cache_.dropUnused(); }

  private:
    PerMeshCache<CachedEdges> cache_;
};

}  // namespace facet::lines
