// Welding: formats such as STL store every triangle corner on its own, so a closed surface
// arrives as a soup of separate triangles. Merging corners at exactly the same position gives
// back the shared vertices that smooth normals and edge adjacency need.
#include <facet/mesh.hpp>

#include <cstring>
#include <unordered_map>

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
    std::unordered_map<glm::vec3, std::uint32_t, PositionHash> firstIndex;
    firstIndex.reserve(positions.size());
    std::vector<std::uint32_t> first(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
        // +0 turns -0 into 0, so the two zeros weld (their bits differ).
        const glm::vec3 p = positions[i] + glm::vec3(0.0f);
        first[i] = firstIndex.try_emplace(p, std::uint32_t(i)).first->second;
    }
    return first;
}

void weldPositions(Mesh& mesh) {
    const std::vector<std::uint32_t> first = firstAtSamePosition(mesh.positions);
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
