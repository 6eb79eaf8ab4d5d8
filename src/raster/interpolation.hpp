// From a fragment's screen-space weights in its set-up record to what shaders read: the
// perspective-correct weights of the original triangle's vertices.
#pragma once

#include <glm/vec3.hpp>

#include "raster/setup.hpp"
#include "shade/fragment.hpp"

namespace facet::raster {

// GL spec eq. 3.6: f = Σ lᵢ·fᵢ/wᵢ / Σ lᵢ/wᵢ, carried through the clipped corners' barycentrics
// when clipping cut the triangle.
inline glm::vec3 perspectiveWeights(const SetupTriangle& t, const SetupChunk& chunk, float l0,
                                    float l1, float l2) {
    glm::vec3 p(l0 * t.invW[0], l1 * t.invW[1], l2 * t.invW[2]);
    p /= p.x + p.y + p.z;
    if (t.baryIndex < 0) return p;
    const auto& corner = chunk.barycentrics[t.baryIndex];
    return p.x * corner[0] + p.y * corner[1] + p.z * corner[2];
}

// The frame's gouraud and phong shaders, over its per-vertex attributes.
inline shade::GouraudShader gouraudShaderOf(const DrawData& draw) {
    const glm::vec4* front = draw.frontColor.data();
    return {front, draw.twoSided ? draw.backColor.data() : front};
}

inline shade::PhongShader phongShaderOf(const DrawData& draw) {
    return {draw.eyePosition.data(),
            draw.eyeNormal.data(),
            draw.materialOf.data(),
            draw.materials.data(),
            &draw.lighting,
            draw.twoSided,
            draw.vertexColor.empty() ? nullptr : draw.vertexColor.data()};
}

inline shade::Fragment fragmentOf(const DrawData& draw, const SetupTriangle& t,
                                  const SetupChunk& chunk, float l0, float l1, float l2) {
    return {draw.triangles[t.source], perspectiveWeights(t, chunk, l0, l1, l2), t.source,
            t.backFacing};
}

}  // namespace facet::raster
