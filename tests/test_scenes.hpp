// What the rendering tests build alike: a mesh framed from a point on an orbit around it, and
// the options of a line drawing (black lines, one pixel wide, on white).
#pragma once

#include <memory>
#include <optional>
#include <utility>

#include <facet/facet.hpp>

namespace facet::testing {

// One instance of the mesh (with `material` over all of its own, when set), the camera framing
// its bounding sphere from (azimuth, elevation) for an image of the given aspect.
inline Scene framedScene(std::shared_ptr<const Mesh> mesh, float azimuth, float elevation,
                         float aspect, Projection projection = Projection::perspective,
                         std::optional<Material> material = std::nullopt) {
    Scene scene;
    Instance instance;
    instance.mesh = std::move(mesh);
    instance.material = std::move(material);
    scene.instances.push_back(instance);
    scene.camera.projection = projection;
    frameSphere(scene.camera, scene.boundingSphere(), orbitDirection(azimuth, elevation), aspect);
    return scene;
}

inline RenderOptions lineDrawingOptions(RenderMode mode, int width, int height) {
    RenderOptions options;
    options.width = width;
    options.height = height;
    applyMode(options, mode);
    options.background = {1, 1, 1, 1};
    options.lines.color = {0, 0, 0, 1};
    options.lines.width = 1.0f;
    return options;
}

}  // namespace facet::testing
