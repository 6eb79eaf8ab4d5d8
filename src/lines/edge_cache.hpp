// Edges are a property of a mesh, not of a frame: built once and kept while the mesh is drawn.
// A mesh is known by its address and a hash of its contents, so a mesh changed in place (or a
// new one at a freed address) is never served stale edges.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include <facet/edges.hpp>

namespace facet::lines {

struct CachedEdges {
    std::uint64_t fingerprint = 0;
    MeshEdges edges;
    float creaseAngleDeg = -1.0f;
    std::vector<std::uint8_t> classes;  // classifyEdges at creaseAngleDeg
    bool used = false;
};

class EdgeCache {
  public:
    // The edges and classes of `mesh`, building them when the mesh is new or has changed.
    const CachedEdges& get(const Mesh& mesh, float creaseAngleDeg);
    // Forgets meshes not asked for since the last call.
    void dropUnused();

  private:
    std::unordered_map<const Mesh*, CachedEdges> entries_;
};

}  // namespace facet::lines
