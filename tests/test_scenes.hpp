// What the rendering tests build alike: a mesh framed from a point on an orbit around it, and
// the options of a line drawing (black lines, one pixel wide, on white).
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <facet/facet.hpp>

namespace facet::testing {

// The mesh alone, seen along −Z by an orthographic camera from z = 5 (eye space is world space
// shifted by −5 in z), the view `height` units high, near 1 and far 10.
inline Scene headOnScene(std::shared_ptr<const Mesh> mesh, float height) {
    Scene s;
    s.instances.push_back({std::move(mesh), glm::mat4(1.0f), std::nullopt});
    s.camera.projection = Projection::orthographic;
    s.camera.eye = {0, 0, 5};
    s.camera.target = {0, 0, 0};
    s.camera.up = {0, 1, 0};
    s.camera.orthoHeight = height;
    s.camera.near = 1;
    s.camera.far = 10;
    return s;
}

// One instance of the mesh (with `material` over all of its own, when set), the camera framing
// it from (azimuth about +Y from +Z, elevation) for an image of the given aspect. The framing is
// the tests' own arithmetic, not facet's (scene_test checks facet's against geometry): the sphere
// about the bounding box's center through the farthest vertex, enlarged by 5%, fitted to the
// narrower field of view; near and far at its front and back.
// A UV sphere as simple generators write it (bench/uv_sphere): `rows` parallels from pole to
// pole, each pole a row of `columns` vertices, the last parallel at polar angle `lastTheta` (pi:
// the south pole, its row at sin(pi) = 1.2e-16 from the axis, apart by rounding alone); two
// triangles a quad, counter-clockwise seen from outside (at each pole one of them a segment).
inline Mesh uvSphere(int columns, int rows, double lastTheta = M_PI) {
    Mesh m;
    for (int i = 0; i < rows; ++i) {
        const double theta = lastTheta * i / (rows - 1);
        for (int j = 0; j < columns; ++j) {
            const double phi = 2.0 * M_PI * j / columns;
            m.positions.push_back(
                glm::vec3(glm::dvec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                     std::sin(theta) * std::sin(phi))));
        }
    }
    auto at = [&](int i, int j) { return std::uint32_t(i * columns + j % columns); };
    for (int i = 0; i + 1 < rows; ++i)
        for (int j = 0; j < columns; ++j) {
            m.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j)});
            m.triangles.push_back({at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
        }
    m.materials.resize(1);
    m.triangleMaterials.assign(m.triangles.size(), 0);
    return m;
}

inline Scene framedScene(std::shared_ptr<const Mesh> mesh, float azimuth, float elevation,
                         float aspect, Projection projection = Projection::perspective,
                         std::optional<Material> material = std::nullopt) {
    glm::dvec3 lo(mesh->positions.front()), hi(lo);
    for (const glm::vec3& p : mesh->positions)
        lo = glm::min(lo, glm::dvec3(p)), hi = glm::max(hi, glm::dvec3(p));
    const glm::dvec3 center = 0.5 * (lo + hi);
    double radius = 1e-6;
    for (const glm::vec3& p : mesh->positions)
        radius = std::max(radius, glm::length(glm::dvec3(p) - center));
    radius *= 1.05;
    const double az = azimuth * M_PI / 180.0, el = elevation * M_PI / 180.0;
    const glm::dvec3 toEye(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
    Scene scene;
    Instance instance;
    instance.mesh = std::move(mesh);
    instance.material = std::move(material);
    scene.instances.push_back(instance);
    Camera& camera = scene.camera;
    camera.projection = projection;
    double distance = 3.0 * radius;
    if (projection == Projection::perspective) {
        const double halfY = 0.5 * camera.fovY * M_PI / 180.0;
        const double halfX = std::atan(std::tan(halfY) * aspect);
        distance = radius / std::sin(std::min(halfX, halfY));
    }
    camera.orthoHeight = float(2.0 * radius * std::max(1.0, 1.0 / aspect));
    camera.target = glm::vec3(center);
    camera.eye = glm::vec3(center + toEye * distance);
    camera.near = float(distance - radius);
    camera.far = float(distance + radius);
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
