#include <facet/camera.hpp>

#include <algorithm>
#include <cmath>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <facet/error.hpp>
#include <facet/mesh.hpp>

namespace facet {

void validateCamera(const Camera& c) {
    const std::pair<glm::vec3, const char*> points[] = {
        {c.eye, "camera.eye"}, {c.target, "camera.target"}, {c.up, "camera.up"}};
    for (const auto& [v, subject] : points)
        if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)))
            throw Error(subject, "holds a value that is not finite");
    if (c.projection == Projection::perspective && !(c.fovY >= 0.1f && c.fovY <= 179.0f))
        throw Error("camera.fovY", "must lie in [0.1, 179] degrees");
    if (!(c.near > 0.0f && std::isfinite(c.near))) throw Error("camera.near", "must be above 0");
    if (!(c.far > c.near && std::isfinite(c.far)))
        throw Error("camera.far", "must be beyond the near plane");
    if (c.projection == Projection::orthographic &&
        !(c.orthoHeight > 0.0f && std::isfinite(c.orthoHeight)))
        throw Error("camera.orthoHeight", "must be above 0");
}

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

glm::vec3 orbit(glm::vec3 direction, glm::vec3 up, float azimuthDeg, float elevationDeg) {
    // Azimuth about up, then elevation about the side axis (up × direction), toward up.
    direction = glm::vec3(glm::rotate(glm::mat4(1.0f), glm::radians(azimuthDeg), up) *
                          glm::vec4(direction, 0));
    const glm::vec3 side = glm::cross(up, direction);
    if (elevationDeg != 0.0f) {
        if (glm::length(side) < 1e-6f)
            throw Error("camera.elevation", "the view already looks along the up axis");
        direction = glm::vec3(
            glm::rotate(glm::mat4(1.0f), glm::radians(-elevationDeg), glm::normalize(side)) *
            glm::vec4(direction, 0));
    }
    return direction;
}

glm::vec3 frontFor(glm::vec3 up) {
    glm::vec3 front = glm::vec3(0, 0, 1) - up * glm::dot(glm::vec3(0, 0, 1), up);
    if (glm::length(front) < 1e-3f)
        front = glm::vec3(0, -1, 0) - up * glm::dot(glm::vec3(0, -1, 0), up);
    return glm::normalize(front);
}

glm::vec3 orbitDirection(float azimuthDeg, float elevationDeg) {
    return orbit({0, 0, 1}, {0, 1, 0}, azimuthDeg, elevationDeg);
}

namespace {

// The sphere's radius with the 5% margin every framing leaves.
float framedRadius(const BoundingSphere& sphere) {
    return std::max(sphere.radius, 1e-6f) * 1.05f;
}

// fitDepthRange for an eye at `distance` from the center of a sphere of `radius` (framed).
void hugSphere(Camera& camera, float radius, float distance, float aspect) {
    camera.near = std::max(distance - radius, (distance + radius) * 1e-4f);
    camera.far = distance + radius;
    camera.orthoHeight = 2.0f * radius * std::max(1.0f, 1.0f / aspect);
}

}  // namespace

void fitDepthRange(Camera& camera, const BoundingSphere& sphere, float aspect) {
    hugSphere(camera, framedRadius(sphere), glm::length(camera.eye - sphere.center), aspect);
}

void frameSphere(Camera& camera, const BoundingSphere& sphere, glm::vec3 direction, float aspect) {
    const float radius = framedRadius(sphere);
    const glm::vec3 center = sphere.center;
    float distance;
    if (camera.projection == Projection::orthographic) {
        distance = 3.0f * radius;
    } else {
        // The sphere fits when the distance is radius / sin(half the narrower field of view).
        const float halfY = 0.5f * glm::radians(camera.fovY);
        const float halfX = std::atan(std::tan(halfY) * aspect);
        distance = radius / std::sin(std::min(halfX, halfY));
    }
    camera.target = center;
    camera.eye = center + glm::normalize(direction) * distance;
    hugSphere(camera, radius, distance, aspect);
}

void dolly(Camera& camera, float factor) {
    camera.eye = camera.target + (camera.eye - camera.target) * factor;
}

void avoidEdgeOnView(ViewRequest& request, const Bounds& bounds) {
    if (request.eye || request.azimuthDeg != 0.0f || request.elevationDeg != 0.0f) return;
    if (!(glm::length(request.up) > 0.0f)) return;  // (aimCamera says why)
    const glm::vec3 up = glm::normalize(request.up), front = frontFor(up);
    const glm::vec3 right = glm::cross(up, front);
    const glm::dvec3 extent = glm::dvec3(bounds.max) - glm::dvec3(bounds.min);
    // The box's extent along a unit axis.
    auto along = [&](const glm::vec3& axis) {
        return std::abs(axis.x) * extent.x + std::abs(axis.y) * extent.y +
               std::abs(axis.z) * extent.z;
    };
    const double largest = std::max({extent.x, extent.y, extent.z});
    if (!(largest > 0.0)) return;
    if (along(up) < 1e-3 * largest)
        request.elevationDeg = kEdgeOnElevationDeg;
    else if (along(right) < 1e-3 * largest)
        request.azimuthDeg = kEdgeOnAzimuthDeg;
}

void aimCamera(Camera& camera, const BoundingSphere& sphere, const ViewRequest& request,
               float aspect) {
    if (glm::length(request.up) == 0.0f) throw Error("camera.up", "must not be the zero vector");
    camera.up = glm::normalize(request.up);
    const glm::vec3 target = sphere.center;
    glm::vec3 direction = frontFor(camera.up);
    float distance = 0.0f;
    if (request.eye) {
        direction = *request.eye - target;
        distance = glm::length(direction);
        if (distance == 0.0f) throw Error("camera.eye", "must differ from the target");
        direction /= distance;
    }
    direction = orbit(direction, camera.up, request.azimuthDeg, request.elevationDeg);
    if (glm::length(glm::cross(camera.up, direction)) < 1e-6f)
        throw Error("camera.up", "is parallel to the direction of view");
    if (!request.eye) {
        frameSphere(camera, sphere, direction, aspect);
        return;
    }
    camera.target = target;
    camera.eye = target + direction * distance;
    hugSphere(camera, framedRadius(sphere), distance, aspect);
}

}  // namespace facet
