// Welding: formats such as STL store every triangle corner on its own, so a closed surface
// arrives as a soup of separate triangles. Merging corners at exactly the same position gives
// back the shared vertices that smooth normals and edge adjacency need.
#include <facet/mesh.hpp>

#include <algorithm>
#include <bit>
#include <cstring>
#include <memory>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "geometry/snapped_positions.hpp"

namespace facet {
namespace {

struct PositionHash {
    std::size_t operator()(const glm::vec3& p) const {
        std::uint32_t bits[3];
        std::memcpy(bits, &p, sizeof bits);
        std::size_t h = bits[0];
        h = h * 0x9E3779B97F4A7C15ull ^ bits[1];
        h = h * 0x9E3779B97F4A7C15ull ^ bits[2];
        return h;
    }
};

// For each of n items, the lowest index of one with the same key: open addressing with linear
// probing over a power-of-two table at most half full (the standard map's node per entry made
// welding a tenth of a second for half a million vertices). hashOf(i) hashes item i's key,
// same(i, j) compares two keys.
// The table is split into parts by its slots' top bits, a task each: a key decides its slot, so
// the items of one key meet in one part, and each part takes its items in index order — the
// same firsts for any number of parts. Every task hashes every item (cheaper than keeping the
// hashes: here fresh memory costs more than hashing), and fills its own part of the table.
template <class HashOf, class Same>
std::vector<std::uint32_t> firstWithSameKey(std::size_t n, const HashOf& hashOf, const Same& same) {
    std::size_t capacity = 16;
    while (capacity < 2 * n) capacity *= 2;
    constexpr std::size_t kItemsForParts = std::size_t(1) << 16;
    const std::size_t parts =
        n < kItemsForParts
            ? 1
            : std::bit_floor(std::size_t(std::max(1, tbb::this_task_arena::max_concurrency())));
    const std::size_t partSize = capacity / parts;
    constexpr std::uint32_t kEmpty = UINT32_MAX;
    const std::unique_ptr<std::uint32_t[]> table(new std::uint32_t[capacity]);
    std::vector<std::uint32_t> first(n);
    tbb::parallel_for(std::size_t(0), parts, [&](std::size_t part) {
        std::uint32_t* const mine = table.get() + part * partSize;
        std::fill_n(mine, partSize, kEmpty);
        // The part's items and their slots first, without a branch on whose an item is.
        std::vector<std::uint32_t> items(n / parts + n / (4 * parts) + 16), slots(items.size());
        std::size_t count = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t slot = (hashOf(i) * 0x9E3779B97F4A7C15ull >> 20) & (capacity - 1);
            if (count == items.size()) items.resize(2 * count), slots.resize(2 * count);
            items[count] = std::uint32_t(i), slots[count] = std::uint32_t(slot % partSize);
            count += slot / partSize == part;
        }
        for (std::size_t k = 0; k < count; ++k) {
            const std::size_t i = items[k];
            for (std::size_t at = slots[k];; at = (at + 1) & (partSize - 1)) {
                const std::uint32_t held = mine[at];
                if (held == kEmpty) {
                    mine[at] = first[i] = std::uint32_t(i);
                    break;
                }
                if (same(held, i)) {
                    first[i] = held;
                    break;
                }
            }
        }
    });
    return first;
}

}  // namespace

std::vector<std::uint32_t> firstAtSamePosition(const std::vector<glm::vec3>& positions) {
    const PositionHash hash;
    // +0 turns -0 into 0, so the two zeros weld (their bits differ).
    return firstWithSameKey(
        positions.size(), [&](std::size_t i) { return hash(positions[i] + glm::vec3(0.0f)); },
        [&](std::size_t a, std::size_t b) {
            return positions[a] + glm::vec3(0.0f) == positions[b] + glm::vec3(0.0f);
        });
}

namespace {

// As firstAtSamePosition, for vertices the same in position, color and texture coordinates
// (either array may be empty).
std::vector<std::uint32_t> firstOfSameVertex(const std::vector<glm::vec3>& positions,
                                             const std::vector<glm::vec4>& colors,
                                             const std::vector<glm::vec2>& uvs) {
    const PositionHash hash;
    return firstWithSameKey(
        positions.size(),
        [&](std::size_t i) {
            std::uint32_t bits[6] = {0, 0, 0, 0, 0, 0};
            if (!colors.empty()) std::memcpy(bits, &colors[i], 16);
            if (!uvs.empty()) std::memcpy(bits + 4, &uvs[i], 8);
            std::size_t h = hash(positions[i] + glm::vec3(0.0f));
            for (std::uint32_t b : bits) h = h * 0x9E3779B97F4A7C15ull ^ b;
            return h;
        },
        [&](std::size_t a, std::size_t b) {
            return positions[a] + glm::vec3(0.0f) == positions[b] + glm::vec3(0.0f) &&
                   (colors.empty() || colors[a] == colors[b]) && (uvs.empty() || uvs[a] == uvs[b]);
        });
}

}  // namespace

PositionSnap PositionSnap::of(const VolumeFrame& frame) {
    const double extent = std::max({frame.half.x, frame.half.y, frame.half.z});
    if (!frame.finite() || !(extent > 0)) return {};
    return {frame.center, double(1 << 19) / extent};
}

std::vector<std::uint32_t> firstInSameCell(const std::vector<glm::vec3>& positions,
                                           const PositionSnap& snap) {
    if (snap.scale == 0) return firstAtSamePosition(positions);
    std::vector<std::uint64_t> cells(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
        cells[i] = snap.cellOf(positions[i]);
        if (cells[i] == PositionSnap::kOffGrid) cells[i] |= i;  // alone
    }
    return firstWithSameKey(
        cells.size(), [&](std::size_t i) { return splitMix64(cells[i]); },
        [&](std::size_t a, std::size_t b) { return cells[a] == cells[b]; });
}

void weldPositions(Mesh& mesh) {
    // Each vertex's first at its position, turned in place into its index among the kept ones,
    // and the kept positions moved down in place (a kept vertex moves to an index no higher than
    // its own): no second array of either. A first frame pays for every fresh page it touches,
    // and here the 1M-triangle UV sphere would have touched 8 MB more. Vertices of one position
    // and different colors or texture coordinates stay apart: they are the file's, not to be
    // averaged away (a texture's seam).
    std::vector<std::uint32_t> remap =
        mesh.colors.empty() && mesh.uvs.empty()
            ? firstAtSamePosition(mesh.positions)
            : firstOfSameVertex(mesh.positions, mesh.colors, mesh.uvs);
    mesh.normals.clear();
    const bool colored = !mesh.colors.empty(), textured = !mesh.uvs.empty();
    std::uint32_t kept = 0;
    for (std::size_t i = 0; i < remap.size(); ++i) {
        if (remap[i] == i) {
            mesh.positions[kept] = mesh.positions[i] + glm::vec3(0.0f);  // −0 as 0
            if (colored) mesh.colors[kept] = mesh.colors[i];
            if (textured) mesh.uvs[kept] = mesh.uvs[i];
            remap[i] = kept++;
        } else {
            remap[i] = remap[remap[i]];  // its first is lower, so already renumbered
        }
    }
    // No two vertices at one position (most indexed files): the triangles stay as they are.
    if (kept == mesh.positions.size()) return;
    mesh.positions.resize(kept);
    if (colored) mesh.colors.resize(kept);
    if (textured) mesh.uvs.resize(kept);
    // (an index past the vertices stays past them, for validateMesh to tell)
    auto renumbered = [&](std::uint32_t v) { return v < remap.size() ? remap[v] : v; };
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 65536),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t t = range.begin(); t != range.end(); ++t) {
                              glm::uvec3& tri = mesh.triangles[t];
                              tri = {renumbered(tri.x), renumbered(tri.y), renumbered(tri.z)};
                          }
                      });
}

}  // namespace facet
