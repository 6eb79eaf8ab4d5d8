// The shading of a fragment from what the rasterizer interpolated: which triangle's vertices,
// their perspective-correct weights, and which side of the triangle faces the eye. Shaders read
// the frame's per-vertex attributes and never the rasterizer's records, so a new rasterizing
// pass (a shadow map, blending) reuses them as they are.
#pragma once

#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "shade/lighting.hpp"

namespace facet::shade {

struct Fragment {
    glm::uvec3 vertices;  // the triangle's corners in the frame's vertex arrays
    glm::vec3 weights;    // their perspective-correct weights (GL spec eq. 3.6)
    std::uint32_t triangle;
    bool backFacing;
};

// GL_SMOOTH: the colors lit at the vertices, interpolated.
struct GouraudShader {
    const glm::vec4* front;  // per vertex
    const glm::vec4* back;   // two-sided lighting: lit with −normal; otherwise `front`
    glm::vec4 shade(const Fragment& f) const {
        const glm::vec4* colors = f.backFacing ? back : front;
        const glm::vec3 w = f.weights;
        const glm::uvec3 v = f.vertices;
        return w.x * colors[v.x] + w.y * colors[v.y] + w.z * colors[v.z];
    }
};

// Phong shading: eye-space position and normal interpolated, the normal renormalized, and the
// lighting equation evaluated at the fragment.
struct PhongShader {
    const glm::vec3* eyePosition;     // per vertex
    const glm::vec3* eyeNormal;       // per vertex, unit
    const std::uint32_t* materialOf;  // per triangle
    const SurfaceMaterial* materials;
    const Lighting* lighting;
    bool twoSided;                           // back faces lit with the normal reversed
    const glm::vec4* vertexColor = nullptr;  // per vertex, or null (DrawData::vertexColor)
    // The fragment's eye-space position and the normal it is lit with.
    void surfaceAt(const Fragment& f, glm::vec3& p, glm::vec3& n) const {
        const glm::vec3 w = f.weights;
        const glm::uvec3 v = f.vertices;
        p = w.x * eyePosition[v.x] + w.y * eyePosition[v.y] + w.z * eyePosition[v.z];
        n = w.x * eyeNormal[v.x] + w.y * eyeNormal[v.y] + w.z * eyeNormal[v.z];
        const float len = glm::length(n);
        n = len > 0.0f ? n / len : n;
        if (f.backFacing && twoSided) n = -n;
    }
    // And its vertex color, interpolated (kNoVertexColor where its corners have none).
    void surfaceAt(const Fragment& f, glm::vec3& p, glm::vec3& n, glm::vec4& color) const {
        surfaceAt(f, p, n);
        const glm::vec4* c = vertexColor;
        const glm::uvec3 v = f.vertices;
        const glm::vec3 w = f.weights;
        color = !c || c[v.x].a < 0.0f ? kNoVertexColor : w.x * c[v.x] + w.y * c[v.y] + w.z * c[v.z];
    }
    // The material the fragment is lit with (materialAt).
    SurfaceMaterial materialAt(const Fragment& f) const {
        return shade::materialAt(materials[materialOf[f.triangle]], vertexColor, f.vertices,
                                 f.weights, *lighting);
    }
    glm::vec4 shade(const Fragment& f) const {
        glm::vec3 p, n;
        surfaceAt(f, p, n);
        return evaluateLighting(*lighting, materialAt(f), p, n);
    }
};

}  // namespace facet::shade
