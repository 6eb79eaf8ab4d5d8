// The unit sphere as a subdivided icosahedron: even triangles everywhere, and normals that are
// the positions themselves.
#include <facet/mesh.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include <glm/geometric.hpp>

namespace facet {

Mesh makeSphere(int subdivisions) {
    const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;  // the golden ratio
    Mesh mesh;
    mesh.positions = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                      {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    for (glm::vec3& p : mesh.positions) p = glm::normalize(p);
    mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                      {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                      {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                      {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int level = 0; level < subdivisions; ++level) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
        auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::make_pair(std::min(a, b), std::max(a, b));
            auto [it, inserted] = midpoints.try_emplace(key, std::uint32_t(mesh.positions.size()));
            if (inserted)
                mesh.positions.push_back(glm::normalize(mesh.positions[a] + mesh.positions[b]));
            return it->second;
        };
        std::vector<glm::uvec3> finer;
        finer.reserve(mesh.triangles.size() * 4);
        for (const glm::uvec3& tri : mesh.triangles) {
            const std::uint32_t ab = midpoint(tri.x, tri.y);
            const std::uint32_t bc = midpoint(tri.y, tri.z);
            const std::uint32_t ca = midpoint(tri.z, tri.x);
            finer.push_back({tri.x, ab, ca});
            finer.push_back({tri.y, bc, ab});
            finer.push_back({tri.z, ca, bc});
            finer.push_back({ab, bc, ca});
        }
        mesh.triangles = std::move(finer);
    }
    mesh.normals = mesh.positions;
    mesh.triangleMaterials.assign(mesh.triangles.size(), 0);
    mesh.materials = {Material{}};
    return mesh;
}

}  // namespace facet
