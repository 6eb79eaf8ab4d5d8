#include <facet/scene.hpp>

#include <algorithm>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

namespace facet {

Bounds Scene::bounds() const {
    Bounds b;
    bool first = true;
    for (const Instance& instance : instances) {
        for (const glm::vec3& p : instance.mesh->positions) {
            const glm::vec3 w = glm::vec3(instance.model * glm::vec4(p, 1.0f));
            b.min = first ? w : glm::min(b.min, w);
            b.max = first ? w : glm::max(b.max, w);
            first = false;
        }
    }
    return b;
}

BoundingSphere Scene::boundingSphere(std::optional<glm::vec3> center) const {
    BoundingSphere s;
    s.center = center ? *center : bounds().center();
    for (const Instance& instance : instances)
        for (const glm::vec3& p : instance.mesh->positions)
            s.radius = std::max(
                s.radius, glm::length(glm::vec3(instance.model * glm::vec4(p, 1.0f)) - s.center));
    return s;
}

}  // namespace facet
