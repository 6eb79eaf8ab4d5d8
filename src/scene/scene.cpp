#include <facet/scene.hpp>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

namespace facet {

namespace {

bool isIdentity(const glm::mat4& m) {
    return m == glm::mat4(1.0f);
}

}  // namespace

Bounds Scene::bounds() const {
    Bounds b;
    bool first = true;
    for (const Instance& instance : instances) {
        if (instance.mesh->positions.empty()) continue;
        Bounds own;
        if (isIdentity(instance.model)) {
            own = computeBounds(*instance.mesh);  // (most scenes: one mesh as it is)
        } else {
            own.min = own.max =
                glm::vec3(instance.model * glm::vec4(instance.mesh->positions[0], 1.0f));
            for (const glm::vec3& p : instance.mesh->positions) {
                const glm::vec3 w = glm::vec3(instance.model * glm::vec4(p, 1.0f));
                own.min = glm::min(own.min, w);
                own.max = glm::max(own.max, w);
            }
        }
        b.min = first ? own.min : glm::min(b.min, own.min);
        b.max = first ? own.max : glm::max(b.max, own.max);
        first = false;
    }
    return b;
}

BoundingSphere Scene::boundingSphere(std::optional<glm::vec3> center) const {
    BoundingSphere s;
    s.center = center ? *center : bounds().center();
    // The farthest point's squared distance, then its root (the root of the largest is the
    // largest root: the same radius as the largest length, for a root per instance).
    for (const Instance& instance : instances) {
        float farthest = 0.0f;
        const bool identity = isIdentity(instance.model);
        for (const glm::vec3& p : instance.mesh->positions) {
            const glm::vec3 d =
                (identity ? p : glm::vec3(instance.model * glm::vec4(p, 1.0f))) - s.center;
            farthest = std::max(farthest, glm::dot(d, d));
        }
        s.radius = std::max(s.radius, std::sqrt(farthest));
    }
    return s;
}

}  // namespace facet
