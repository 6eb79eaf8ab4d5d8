// Clipping in homogeneous clip space (Sutherland–Hodgman, one plane at a time). Every polygon is
// clipped against the near and far planes, so a triangle crossing the eye plane renders right;
// against the sides only when it reaches past the guard band, which keeps fixed point in range
// while most triangles that stick out of the viewport are never cut.
#pragma once

#include <array>
#include <cstdint>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace facet::raster {

struct ClipVertex {
    glm::vec4 clip;
    glm::vec3 bary;  // barycentric coordinates in the original triangle
};

// A triangle cut by up to six planes has at most 3 + 6 vertices.
struct ClipPolygon {
    std::array<ClipVertex, 9> vertices;
    int count = 0;
};

enum class ClipResult { inside, outside, clipped };

// Outcodes: which planes a vertex lies beyond. Bits 0–5 are the planes that are clipped against
// (near, far, the guard band's four sides); bits 6–9 the viewport's own sides, only for
// rejecting triangles wholly outside it; bit 10 marks a vertex with no finite projection.
inline constexpr std::uint32_t kClipPlanes = 0x3F;
inline constexpr std::uint32_t kOutsideMask = 0x3FF;
inline constexpr std::uint32_t kNoProjection = 0x400;

std::uint32_t outcodeOf(const glm::vec4& v, float guardX, float guardY);

// guardX, guardY: the guard band's half-extent in NDC units (|x/w| ≤ guardX stays in range).
// Writes `polygon` only when the result is `clipped`.
ClipResult clipTriangle(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c, float guardX,
                        float guardY, ClipPolygon& polygon);

}  // namespace facet::raster
