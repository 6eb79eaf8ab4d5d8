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

}  // namespace facet
