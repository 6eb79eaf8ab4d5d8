#include <facet/camera.hpp>

#include <algorithm>
#include <cmath>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <facet/mesh.hpp>

namespace facet {

glm::mat4 Camera::viewMatrix() const {
    return glm::lookAtRH(eye, target, up);
}

glm::mat4 Camera::projectionMatrix(float aspect) const {
    if (projection == Projection::orthographic) {
        const float h = 0.5f * orthoHeight, w = h * aspect;
        return glm::orthoRH_NO(-w, w, -h, h, near, far);  // glOrtho
    }
    return glm::perspectiveRH_NO(glm::radians(fovY), aspect, near, far);  // gluPerspective
}

glm::vec3 orbitDirection(float azimuthDeg, float elevationDeg) {
    const float az = glm::radians(azimuthDeg), el = glm::radians(elevationDeg);
    return {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
}

void frameSphere(Camera& camera, const BoundingSphere& sphere, glm::vec3 direction, float aspect) {
    const float radius = std::max(sphere.radius, 1e-6f) * 1.05f;
    const glm::vec3 center = sphere.center;
    float distance;
    if (camera.projection == Projection::orthographic) {
        camera.orthoHeight = 2.0f * radius * std::max(1.0f, 1.0f / aspect);
        distance = 3.0f * radius;
    } else {
        // The sphere fits when the distance is radius / sin(half the narrower field of view).
        const float halfY = 0.5f * glm::radians(camera.fovY);
        const float halfX = std::atan(std::tan(halfY) * aspect);
        distance = radius / std::sin(std::min(halfX, halfY));
    }
    camera.target = center;
    camera.eye = center + glm::normalize(direction) * distance;
    camera.near = std::max(distance - radius, distance * 1e-3f);
    camera.far = distance + radius;
}

}  // namespace facet
