#include "shade/gl_shading.hpp"

#include <glm/geometric.hpp>

namespace facet::shade {

glm::vec4 lightFace(const Lighting& lighting, const SurfaceMaterial& material, glm::vec3 p0,
                    glm::vec3 p1, glm::vec3 p2, bool mirrored, bool litFromBehind,
                    FlatLighting at) {
    glm::vec3 n = glm::cross(p1 - p0, p2 - p0);
    const float len = glm::length(n);
    n = len > 0.0f ? n / len : glm::vec3(0.0f);
    if (mirrored) n = -n;
    if (litFromBehind) n = -n;
    const glm::vec3 point = at == FlatLighting::centroid ? (p0 + p1 + p2) / 3.0f : p2;
    return evaluateLighting(lighting, material, point, n);
}

}  // namespace facet::shade
