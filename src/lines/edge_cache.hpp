// Edges are a property of a mesh, not of a frame: built once and kept while the mesh is drawn.
// A mesh is known by its identity (the shared object, watched so that a new mesh at a freed
// address is never taken for it) and its version (Mesh::version, bumped by whoever changes it
// in place), so a frame of a mesh already seen costs nothing here.
#pragma once

#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include <facet/edges.hpp>

namespace facet::lines {

struct CachedEdges {
    std::weak_ptr<const Mesh> mesh;  // expired once the mesh is gone
    std::uint64_t version = 0;
    std::size_t vertexCount = 0, triangleCount = 0;  // as built
    MeshEdges edges;
    float creaseAngleDeg = -1.0f;
    std::vector<std::uint8_t> classes;  // classifyEdges at creaseAngleDeg
    bool used = false;
};

class EdgeCache {
  public:
    // The edges and classes of `mesh`, building them when the mesh is new or has changed.
    const CachedEdges& get(const std::shared_ptr<const Mesh>& mesh, float creaseAngleDeg);
    // Forgets meshes not asked for since the last call.
    void dropUnused();

  private:
    std::unordered_map<const Mesh*, CachedEdges> entries_;
};

}  // namespace facet::lines
