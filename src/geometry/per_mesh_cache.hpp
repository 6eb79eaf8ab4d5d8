// What a renderer derives from a mesh and keeps while the mesh is drawn (its edges, whether it
// is closed). A mesh is known by its identity — the shared object, watched so that a new mesh at
// a freed address is never taken for it — and its version (Mesh::version, bumped by whoever
// changes it in place), so a frame of a mesh already seen costs nothing. The counts are checked
// too: a mesh changed in place without its version bumped can get a stale value, but never one
// that indexes past its arrays.
#pragma once

#include <cstdint>
#include <memory>
#include <unordered_map>

#include <facet/mesh.hpp>

namespace facet {

template <class Value>
class PerMeshCache {
  public:
    // The value kept for `mesh`, made again by `make(mesh, value)` when the mesh is new or has
    // changed (the old value handed back to be refilled, so its memory is reused).
    template <class Make>
    Value& get(const std::shared_ptr<const Mesh>& mesh, Make make) {
        Entry& entry = entries_[mesh.get()];
        const bool same = !entry.mesh.expired() && entry.version == mesh->version &&
                          entry.vertexCount == mesh->positions.size() &&
                          entry.triangleCount == mesh->triangles.size();
        if (!same) {
            make(*mesh, entry.value);
            entry.mesh = mesh;
            entry.version = mesh->version;
            entry.vertexCount = mesh->positions.size();
            entry.triangleCount = mesh->triangles.size();
        }
        entry.used = true;
        return entry.value;
    }

    // Forgets the meshes not asked for since the last call.
    void dropUnused() {
        for (auto it = entries_.begin(); it != entries_.end();) {
            if (!it->second.used) {
                it = entries_.erase(it);
            } else {
                it->second.used = false;
                ++it;
            }
        }
    }

  private:
    struct Entry {
        std::weak_ptr<const Mesh> mesh;  // expired once the mesh is gone
        std::uint64_t version = 0;
        std::size_t vertexCount = 0, triangleCount = 0;  // as made
        Value value;
        bool used = false;
    };
    std::unordered_map<const Mesh*, Entry> entries_;
};

}  // namespace facet
