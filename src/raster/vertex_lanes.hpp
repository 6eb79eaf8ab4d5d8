// The vertex stage's transform in SIMD lanes, a vector of vertices at a time: clip-space
// position, the clip planes' outcode and the window position. Each lane does the scalar
// arithmetic in its order (glm's mat4 · vec4, outcodeOf, toWindow), so the results are the same
// bits as the scalar path's (which vertex copies and clipped corners still take).
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "raster/viewport.hpp"

namespace facet::raster {

// For i in [0, count): clip[i] = mvp · (positions[i], 1) (unless clip is null), outcode[i] as
// projectVertex classifies it (guard band of guardX, guardY in NDC units), and window[i] in a
// width × height window where no clip plane cuts the vertex (elsewhere window[i] is written but
// means nothing: readers look at the outcode first).
void transformVertices(const glm::vec3* positions, std::size_t count, const glm::mat4& mvp,
                       float guardX, float guardY, int width, int height, glm::vec4* clip,
                       std::uint32_t* outcode, WindowVertex* window);

// Where eyeVertices writes: any of the two interleaved arrays (a vec3 a vertex, from vertex 0)
// and the six rows of a block of lanes (x, y and z of the position, then of the normal: each
// `count` floats from vertex 0); null pointers are not written.
struct EyeOutputs {
    glm::vec3* positions = nullptr;
    glm::vec3* normals = nullptr;
    float* rows[6] = {};
};

// For i in [0, count): the eye-space position modelView · (positions[i], 1) divided by its w,
// and the unit eye-space normal normalMatrix · normals[i] normalized (zero where its length is
// not above 0, and everywhere when normals is null), the scalar vertex stage's arithmetic.
void eyeVertices(const glm::vec3* positions, const glm::vec3* normals, std::size_t count,
                 const glm::mat4& modelView, const glm::mat3& normalMatrix, const EyeOutputs& out);

}  // namespace facet::raster
