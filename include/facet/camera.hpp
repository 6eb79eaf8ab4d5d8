// The camera, in gluLookAt / gluPerspective (or glOrtho) terms.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace facet {

struct BoundingSphere;

enum class Projection { perspective, orthographic };

struct Camera {
    glm::vec3 eye{0.0f, 0.0f, 5.0f};
    glm::vec3 target{0.0f, 0.0f, 0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    Projection projection = Projection::perspective;
    float fovY = 30.0f;        // degrees, vertical (perspective)
    float orthoHeight = 2.0f;  // world units from bottom to top of the view (orthographic)
    float near = 0.1f;
    float far = 100.0f;

    glm::mat4 viewMatrix() const;                    // gluLookAt(eye, target, up)
    glm::mat4 projectionMatrix(float aspect) const;  // gluPerspective or glOrtho
};

// Where the camera looks from when the user gives no eye: the direction from the target to the
// eye, for an azimuth about the up axis (0 = from +Z, 90 = from +X) and an elevation above the
// horizon, both in degrees.
glm::vec3 orbitDirection(float azimuthDeg, float elevationDeg);

// Frames a bounding sphere: aims at its center and backs off along `direction` until the
// sphere (enlarged by 5%) fits the narrower of the two fields of view; near and far hug it. For
// orthographic cameras the view height is set to fit the sphere the same way.
void frameSphere(Camera& camera, const BoundingSphere& sphere, glm::vec3 direction, float aspect);

}  // namespace facet
