// The shading modes, as the per-fragment step of the tile rasterizer. Each takes a fragment's
// screen-space barycentric weights in its (possibly clipped) triangle and returns its color.
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "raster/draw_data.hpp"
#include "raster/setup.hpp"
#include "shade/lighting.hpp"

namespace facet::shade {

// Perspective-correct weights of the original triangle's vertices (GL spec eq. 3.6):
// f = Σ lᵢ·fᵢ/wᵢ / Σ lᵢ/wᵢ, carried through the clipped corners' barycentrics when cut.
inline glm::vec3 perspectiveWeights(const raster::SetupTriangle& t, const raster::SetupChunk& chunk,
                                    float l0, float l1, float l2) {
    glm::vec3 p(l0 * t.invW[0], l1 * t.invW[1], l2 * t.invW[2]);
    p /= p.x + p.y + p.z;
    if (t.baryIndex < 0) return p;
    const auto& corner = chunk.barycentrics[t.baryIndex];
    return p.x * corner[0] + p.y * corner[1] + p.z * corner[2];
}

struct FlatShader {
    const raster::DrawData& draw;
    const raster::SetupChunk& chunk;
    glm::vec4 shade(const raster::SetupTriangle& t, float, float, float) const {
        return chunk.flatColors[std::size_t(&t - chunk.triangles.data())];  // t is in chunk
    }
};

struct GouraudShader {
    const raster::DrawData& draw;
    const raster::SetupChunk& chunk;
    glm::vec4 shade(const raster::SetupTriangle& t, float l0, float l1, float l2) const {
        const glm::vec3 w = perspectiveWeights(t, chunk, l0, l1, l2);
        const glm::uvec3 v = draw.triangles[t.source];
        const auto& colors = t.backFacing && draw.twoSided ? draw.backColor : draw.frontColor;
        return w.x * colors[v.x] + w.y * colors[v.y] + w.z * colors[v.z];
    }
};

struct PhongShader {
    const raster::DrawData& draw;
    const raster::SetupChunk& chunk;
    glm::vec4 shade(const raster::SetupTriangle& t, float l0, float l1, float l2) const {
        const glm::vec3 w = perspectiveWeights(t, chunk, l0, l1, l2);
        const glm::uvec3 v = draw.triangles[t.source];
        const glm::vec3 p =
            w.x * draw.eyePosition[v.x] + w.y * draw.eyePosition[v.y] + w.z * draw.eyePosition[v.z];
        glm::vec3 n =
            w.x * draw.eyeNormal[v.x] + w.y * draw.eyeNormal[v.y] + w.z * draw.eyeNormal[v.z];
        const float len = glm::length(n);
        n = len > 0.0f ? n / len : n;
        if (t.backFacing && draw.twoSided) n = -n;
        return evaluateLighting(draw.lighting, draw.materials[draw.materialOf[t.source]], p, n);
    }
};

}  // namespace facet::shade
