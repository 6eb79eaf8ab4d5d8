#include "lines/edge_cache.hpp"

#include <algorithm>
#include <cstring>

#include <tbb/parallel_for.h>

#include "lines/edge_order.hpp"

namespace facet::lines {
namespace {

constexpr std::uint64_t kPrime = 0x100000001B3ull;

// FNV-1a over 64-bit words, in four interleaved lanes (four independent multiply chains go four
// times as fast): a fingerprint, not a defence against crafted collisions.
std::uint64_t hashBytes(const unsigned char* data, std::size_t bytes) {
    std::uint64_t h[4] = {0xCBF29CE484222325ull, 0x84222325CBF29CE4ull, 0x9CE484222325CBF2ull,
                          0x2325CBF29CE48422ull};
    std::size_t i = 0;
    for (; i + 32 <= bytes; i += 32)
        for (int k = 0; k < 4; ++k) {
            std::uint64_t word;
            std::memcpy(&word, data + i + 8 * k, 8);
            h[k] = (h[k] ^ word) * kPrime;
        }
    for (; i < bytes; ++i) h[0] = (h[0] ^ data[i]) * kPrime;
    std::uint64_t all = bytes;
    for (std::uint64_t lane : h) all = (all ^ lane) * kPrime;
    return all;
}

// The array's blocks hashed in parallel (a mesh is fingerprinted every frame), then combined.
template <class T>
std::uint64_t hashWords(const std::vector<T>& values, std::uint64_t h) {
    constexpr std::size_t kBlock = std::size_t(1) << 20;
    const std::size_t bytes = values.size() * sizeof(T);
    const auto* data = reinterpret_cast<const unsigned char*>(values.data());
    std::vector<std::uint64_t> blocks((bytes + kBlock - 1) / kBlock);
    tbb::parallel_for(std::size_t(0), blocks.size(), [&](std::size_t b) {
        blocks[b] = hashBytes(data + b * kBlock, std::min(kBlock, bytes - b * kBlock));
    });
    for (std::uint64_t block : blocks) h = (h ^ block) * kPrime;
    return (h ^ bytes) * kPrime;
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
        orderEdgesByPlace(mesh, entry.edges);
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
