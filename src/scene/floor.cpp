#include <facet/scene.hpp>

#include <algorithm>
#include <limits>

#include <glm/geometric.hpp>

#include <facet/error.hpp>

namespace facet {

Instance floorUnder(const Scene& scene, glm::vec3 up) {
    const float length = glm::length(up);
    if (!(length > 0.0f) || !std::isfinite(length)) throw Error("floor", "the up vector is zero");
    up /= length;
    const BoundingSphere sphere = scene.boundingSphere();
    // The lowest point along `up` of every instance's vertices, in world space.
    float lowest = std::numeric_limits<float>::infinity();
    for (const Instance& instance : scene.instances) {
        if (!instance.mesh) continue;
        for (const glm::vec3& p : instance.mesh->positions)
            lowest = std::min(lowest, glm::dot(up, glm::vec3(instance.model * glm::vec4(p, 1.0f))));
    }
    if (!std::isfinite(lowest)) throw Error("floor", "the scene has no vertex to stand on it");
    // Two axes across the floor, u × v = up, so that counter-clockwise seen from above is
    // (u, v) order.
    const glm::vec3 helper = std::abs(up.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    const glm::vec3 u = glm::normalize(glm::cross(helper, up));
    const glm::vec3 v = glm::cross(up, u);
    const float half = 2.0f * std::max(sphere.radius, 1e-6f);
    const glm::vec3 center = sphere.center + (lowest - glm::dot(up, sphere.center)) * up;
    auto floor = std::make_shared<Mesh>();
    for (const glm::vec2 c :
         {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)})
        floor->positions.push_back(center + half * (c.x * u + c.y * v));
    floor->normals.assign(4, up);
    floor->triangles = {{0, 1, 2}, {0, 2, 3}};
    Instance instance;
    instance.mesh = std::move(floor);
    return instance;
}

}  // namespace facet
