// The camera, in gluLookAt / gluPerspective (or glOrtho) terms.
#pragma once

#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace facet {

struct Bounds;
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

// Throws facet::Error for a camera that cannot project: coordinates not finite, a perspective
// field of view outside [0.1, 179] degrees, a near plane not beyond the eye, a far plane not
// beyond the near, an orthographic height not above 0 (subjects "camera.eye", "camera.fovY",
// "camera.near", ...).
void validateCamera(const Camera& camera);

// A unit direction (from the target to the eye) turned about the unit `up` axis by an azimuth,
// then toward `up` by an elevation, both in degrees: a turntable's orbit. Throws facet::Error
// (subject "camera.elevation") for an elevation of a direction along the up axis.
glm::vec3 orbit(glm::vec3 direction, glm::vec3 up, float azimuthDeg, float elevationDeg);

// The direction a viewer looks from before any orbit: the front (+Z) made perpendicular to the
// unit `up` (from −Y where up is ±Z).
glm::vec3 frontFor(glm::vec3 up);

// The direction from the target to the eye for an azimuth about +Y (0 = from +Z, 90 = from +X)
// and an elevation above the horizon: orbit(+Z, +Y, azimuthDeg, elevationDeg).
glm::vec3 orbitDirection(float azimuthDeg, float elevationDeg);

// Near and far planes that hug the sphere (enlarged by 5%) as seen from camera.eye: near at its
// front (from inside it, at 1/10000 of the far distance), far at its back; an orthographic
// camera's view height fits the sphere in the narrower side of the image.
void fitDepthRange(Camera& camera, const BoundingSphere& sphere, float aspect);

// Frames a bounding sphere: aims at its center and backs off along `direction` until the
// sphere (enlarged by 5%) fits the narrower of the two fields of view, then fitDepthRange.
void frameSphere(Camera& camera, const BoundingSphere& sphere, glm::vec3 direction, float aspect);

// Moves the eye along its line to the target, to `factor` times its distance (a dolly).
void dolly(Camera& camera, float factor);

// A view as a front end asks for it: from where, which way is up, orbited how.
struct ViewRequest {
    std::optional<glm::vec3> eye;  // none: from frontFor(up), backed off until the sphere fits
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float azimuthDeg = 0.0f, elevationDeg = 0.0f;  // the orbit (see orbit) of the eye's direction
};

// The default view (no eye, azimuth and elevation 0) of a model flat across it would see the
// model exactly edge-on: a blank image. For bounds with no extent along `up` (a plan lying in
// the ground plane, seen from the horizon) the view is raised to kEdgeOnElevationDeg; with none
// along the view's right (a plane facing sideways) it is turned by kEdgeOnAzimuthDeg. "No
// extent": under 10^-3 of the largest. Other requests are left as they are.
inline constexpr float kEdgeOnElevationDeg = 30.0f, kEdgeOnAzimuthDeg = 30.0f;
void avoidEdgeOnView(ViewRequest& request, const Bounds& bounds);

// Aims the camera (its projection and fovY as they are) at the sphere's center as asked: up
// normalized, the eye's direction orbited, then framed (frameSphere) or, from a given eye,
// fitDepthRange. Throws facet::Error naming the field ("camera.up": zero, or along the view;
// "camera.eye": at the target; "camera.elevation": see orbit) for a view that cannot be aimed.
void aimCamera(Camera& camera, const BoundingSphere& sphere, const ViewRequest& request,
               float aspect);

}  // namespace facet
