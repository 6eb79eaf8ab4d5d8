// Where GL's fixed function evaluates the lighting equation (shade/lighting.hpp) for GL_FLAT:
// once per face, at a point of its own. (GL_SMOOTH lights vertices, a block at a time in lanes:
// raster/vertex_stage.cpp; phong lights fragments: shade/fragment.hpp.)
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <facet/render.hpp>

#include "shade/lighting.hpp"

namespace facet::shade {

// Where GL_FLAT lights the triangle p0 p1 p2 (eye space, wound counter-clockwise toward its
// outside unless `mirrored`: a mirroring transform turns the eye-space winding around, the
// object's normal does not): at the last (provoking) vertex, or at the centroid; with its unit
// normal, reversed when `litFromBehind` (two-sided lighting of a back face).
struct FacePoint {
    glm::vec3 point, normal;
};

inline FacePoint facePoint(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, bool mirrored,
                           bool litFromBehind, FlatLighting at) {
    glm::vec3 n = glm::cross(p1 - p0, p2 - p0);
    const float len = glm::length(n);
    n = len > 0.0f ? n / len : glm::vec3(0.0f);
    if (mirrored) n = -n;
    if (litFromBehind) n = -n;
    return {at == FlatLighting::centroid ? (p0 + p1 + p2) / 3.0f : p2, n};
}

// The lit color of that triangle, with as much of each light as `reach` says
// (evaluateLighting).
inline glm::vec4 lightFace(const Lighting& lighting, const SurfaceMaterial& material, glm::vec3 p0,
                           glm::vec3 p1, glm::vec3 p2, bool mirrored, bool litFromBehind,
                           FlatLighting at, const LightReach* reach = nullptr) {
    const FacePoint f = facePoint(p0, p1, p2, mirrored, litFromBehind, at);
    return evaluateLighting(lighting, material, f.point, f.normal, reach);
}

}  // namespace facet::shade
