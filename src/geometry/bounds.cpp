#include <facet/mesh.hpp>

#include <glm/geometric.hpp>

namespace facet {

float Bounds::radius() const {
    return 0.5f * glm::length(max - min);
}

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

}  // namespace facet
