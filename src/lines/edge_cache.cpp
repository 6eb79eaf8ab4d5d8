#include "lines/edge_cache.hpp"

#include <cstring>

namespace facet::lines {
namespace {

// FNV-1a over 64-bit words: a fingerprint, not a defence against crafted collisions.
template <class T>
std::uint64_t hashWords(const std::vector<T>& values, std::uint64_t h) {
    const std::size_t bytes = values.size() * sizeof(T);
    const auto* data = reinterpret_cast<const unsigned char*>(values.data());
    std::size_t i = 0;
    for (; i + 8 <= bytes; i += 8) {
        std::uint64_t word;
        std::memcpy(&word, data + i, 8);
        h = (h ^ word) * 0x100000001B3ull;
    }
    for (; i < bytes; ++i) h = (h ^ data[i]) * 0x100000001B3ull;
    return (h ^ bytes) * 0x100000001B3ull;
}

std::uint64_t fingerprintOf(const Mesh& mesh) {
    std::uint64_t h = 0xCBF29CE484222325ull;
    h = hashWords(mesh.positions, h);
    h = hashWords(mesh.triangles, h);
    return hashWords(mesh.triangleMaterials, h);
}

}  // namespace

const CachedEdges& EdgeCache::get(const Mesh& mesh, float creaseAngleDeg) {
    CachedEdges& entry = entries_[&mesh];
    const std::uint64_t fingerprint = fingerprintOf(mesh);
    if (entry.fingerprint != fingerprint || entry.edges.welded.size() != mesh.positions.size()) {
        entry.edges = buildEdges(mesh);
        entry.fingerprint = fingerprint;
        entry.creaseAngleDeg = -1.0f;
    }
    if (entry.creaseAngleDeg != creaseAngleDeg) {
        entry.classes = classifyEdges(mesh, entry.edges, creaseAngleDeg);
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
