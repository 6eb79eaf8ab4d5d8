// The vertex stage's transform in SIMD lanes, a vector of vertices at a time: clip-space
// position, the clip planes' outcode and the window position. Each lane does the scalar
// arithmetic in its order (glm's mat4 · vec4, outcodeOf, toWindow), so the results are the same
// bits as the scalar path's (which vertex copies and clipped corners still take).
#pragma once

#include <cstddef>
#include <cstdint>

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

}  // namespace facet::raster
