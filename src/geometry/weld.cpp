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

void weldPositions(Mesh& mesh) {
    std::unordered_map<glm::vec3, std::uint32_t, PositionHash> firstIndex;
    firstIndex.reserve(mesh.positions.size());
    std::vector<std::uint32_t> remap(mesh.positions.size());
    std::vector<glm::vec3> welded;
    welded.reserve(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        // +0 turns -0 into 0, so the two zeros weld (their bits differ).
        glm::vec3 p = mesh.positions[i] + glm::vec3(0.0f);
        auto [it, inserted] = firstIndex.try_emplace(p, std::uint32_t(welded.size()));
        if (inserted) welded.push_back(p);
        remap[i] = it->second;
    }
    for (glm::uvec3& t : mesh.triangles) t = {remap[t.x], remap[t.y], remap[t.z]};
    mesh.positions = std::move(welded);
    mesh.normals.clear();
}

}  // namespace facet
