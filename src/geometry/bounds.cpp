#include <facet/error.hpp>
#include <facet/mesh.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <glm/geometric.hpp>

namespace facet {

Bounds computeBounds(const Mesh& mesh) {
    Bounds b;
    if (mesh.positions.empty()) return b;
    b.min = b.max = mesh.positions.front();
    for (const glm::vec3& p : mesh.positions) {
        b.min = glm::min(b.min, p);
        b.max = glm::max(b.max, p);
    }
    return b;
}

BoundingSphere computeBoundingSphere(const Mesh& mesh) {
    BoundingSphere s;
    s.center = computeBounds(mesh).center();
    for (const glm::vec3& p : mesh.positions)
        s.radius = std::max(s.radius, glm::length(p - s.center));
    return s;
}

void validateMesh(const Mesh& mesh) {
    const std::size_t vertices = mesh.positions.size(), triangles = mesh.triangles.size();
    if (!mesh.normals.empty() && mesh.normals.size() != vertices)
        throw Error("mesh", std::to_string(mesh.normals.size()) + " normals for " +
                                std::to_string(vertices) + " vertices");
    if (!mesh.colors.empty() && mesh.colors.size() != vertices)
        throw Error("mesh", std::to_string(mesh.colors.size()) + " vertex colors for " +
                                std::to_string(vertices) + " vertices");
    if (!mesh.uvs.empty() && mesh.uvs.size() != vertices)
        throw Error("mesh", std::to_string(mesh.uvs.size()) + " texture coordinates for " +
                                std::to_string(vertices) + " vertices");
    for (const glm::vec2& uv : mesh.uvs)
        if (!(std::isfinite(uv.x) && std::isfinite(uv.y)))
            throw Error("mesh", "a texture coordinate is not a finite number");
    for (const glm::vec4& c : mesh.colors)
        if (!(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a)))
            throw Error("mesh", "a vertex color is not a finite number");
    if (!mesh.triangleMaterials.empty() && mesh.triangleMaterials.size() != triangles)
        throw Error("mesh", std::to_string(mesh.triangleMaterials.size()) +
                                " triangle materials for " + std::to_string(triangles) +
                                " triangles");
    // Checked in parallel: every frame validates every mesh it draws. 0: all is well, else
    // which check failed first in index order (1: a vertex index, 2: a material index).
    const std::size_t materials = mesh.materials.size();
    const bool perTriangle = !mesh.triangleMaterials.empty();
    const int failed = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, triangles, 65536), 0,
        [&](const tbb::blocked_range<std::size_t>& range, int found) {
            if (found) return found;
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                const glm::uvec3 t = mesh.triangles[i];
                if (t.x >= vertices || t.y >= vertices || t.z >= vertices) return 1;
                if (perTriangle && mesh.triangleMaterials[i] >= materials) return 2;
            }
            return 0;
        },
        [](int a, int b) { return a ? a : b; });
    if (failed == 1)
        throw Error("mesh", "a triangle refers to a vertex past the " + std::to_string(vertices) +
                                " there are");
    if (failed == 2)
        for (std::uint32_t m : mesh.triangleMaterials)
            if (m >= materials)
                throw Error("mesh", "a triangle refers to material " + std::to_string(m) + " of " +
                                        std::to_string(materials));
}

}  // namespace facet
