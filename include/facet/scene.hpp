// A scene: meshes placed by instances (transform and material), lights, camera.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>

#include <facet/camera.hpp>
#include <facet/light.hpp>
#include <facet/mesh.hpp>

namespace facet {

struct Instance {
    std::shared_ptr<const Mesh> mesh;
    glm::mat4 model{1.0f};
    std::optional<Material> material;  // overrides every material of the mesh when set
};

struct Scene {
    std::vector<Instance> instances;
    std::vector<Light> lights;  // empty: GL's default LIGHT0, a white headlight
    LightModel lightModel;
    Camera camera;

    Bounds bounds() const;  // of every instance, in world space
    // Around `center` (default: the center of the bounds), reaching the farthest vertex.
    BoundingSphere boundingSphere(std::optional<glm::vec3> center = std::nullopt) const;
};

// A floor for the scene to stand on (for its shadows to fall on): a square perpendicular to
// `up`, through the lowest vertex along it, centered under the bounding sphere and 4 of its radii
// across, facing up, with GL's default material. Throws facet::Error (subject "floor") for a zero
// up vector or a scene without vertices.
Instance floorUnder(const Scene& scene, glm::vec3 up = {0.0f, 1.0f, 0.0f});

}  // namespace facet
