// Welding: formats such as STL store every triangle corner on its own, so a closed surface
// arrives as a soup of separate triangles. Merging corners at exactly the same position gives
// back the shared vertices that smooth normals and edge adjacency need.
#include <facet/mesh.hpp>

#include <cstring>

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

}  // namespace

std::vector<std::uint32_t> firstAtSamePosition(const std::vector<glm::vec3>& positions) {
    // Open addressing with linear probing over a power-of-two table at most half full: the
    // standard map's node per entry made this a tenth of a second for half a million vertices.
    std::size_t capacity = 16;
    while (capacity < 2 * positions.size()) capacity *= 2;
    constexpr std::uint32_t kEmpty = UINT32_MAX;
    std::vector<std::uint32_t> table(capacity, kEmpty);
    std::vector<std::uint32_t> first(positions.size());
    const PositionHash hash;
    for (std::size_t i = 0; i < positions.size(); ++i) {
        // +0 turns -0 into 0, so the two zeros weld (their bits differ).
        const glm::vec3 p = positions[i] + glm::vec3(0.0f);
        std::size_t slot = (hash(p) * 0x9E3779B97F4A7C15ull >> 20) & (capacity - 1);
        while (true) {
            const std::uint32_t held = table[slot];
            if (held == kEmpty) {
                table[slot] = first[i] = std::uint32_t(i);
                break;
            }
            if (positions[held] + glm::vec3(0.0f) == p) {
                first[i] = held;
                break;
            }
            slot = (slot + 1) & (capacity - 1);
        }
    }
    return first;
}

void weldPositions(Mesh& mesh) {
    const std::vector<std::uint32_t> first = firstAtSamePosition(mesh.positions);
    mesh.normals.clear();
    // No two vertices at one position (most indexed files): nothing to merge.
    bool shared = false;
    for (std::size_t i = 0; i < first.size() && !shared; ++i) shared = first[i] != i;
    if (!shared) {
        for (glm::vec3& p : mesh.positions) p += glm::vec3(0.0f);  // −0 as 0, as merged below
        return;
    }
    std::vector<std::uint32_t> remap(mesh.positions.size());
    std::vector<glm::vec3> welded;
    welded.reserve(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        if (first[i] == i) {
            remap[i] = std::uint32_t(welded.size());
            welded.push_back(mesh.positions[i] + glm::vec3(0.0f));
        } else {
            remap[i] = remap[first[i]];
        }
    }
    for (glm::uvec3& t : mesh.triangles) t = {remap[t.x], remap[t.y], remap[t.z]};
    mesh.positions = std::move(welded);
    mesh.normals.clear();
}

}  // namespace facet
