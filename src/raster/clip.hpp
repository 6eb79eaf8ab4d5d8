// Clipping in homogeneous clip space (Sutherland–Hodgman, one plane at a time). Every polygon is
// clipped against the near and far planes, so a triangle crossing the eye plane renders right;
// against the sides only when it reaches past the guard band, which keeps fixed point in range
// while most triangles that stick out of the viewport are never cut.
#pragma once

#include <algorithm>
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

// The planes of clip.cpp's planesOf, written out here and inline: this is asked of every vertex
// of every frame, and a dot product with a plane's zeros is work the compiler may not drop.
// Bits: 0 near, 1 far, 2–5 the guard band (left, right, bottom, top), 6–9 the viewport's sides.
// NaN counts as beyond.
inline std::uint32_t outcodeOf(const glm::vec4& v, float guardX, float guardY) {
    auto beyond = [](float d, int bit) { return std::uint32_t(!(d >= 0.0f)) << bit; };
    return beyond(v.z + v.w, 0) | beyond(v.w - v.z, 1) | beyond(v.x + guardX * v.w, 2) |
           beyond(guardX * v.w - v.x, 3) | beyond(v.y + guardY * v.w, 4) |
           beyond(guardY * v.w - v.y, 5) | beyond(v.x + v.w, 6) | beyond(v.w - v.x, 7) |
           beyond(v.y + v.w, 8) | beyond(v.w - v.y, 9);
}

// guardX, guardY: the guard band's half-extent in NDC units (|x/w| ≤ guardX stays in range).
// Writes `polygon` only when the result is `clipped`.
ClipResult clipTriangle(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c, float guardX,
                        float guardY, ClipPolygon& polygon);

// A segment, for lines: Liang–Barsky in homogeneous clip space, in double (a line's pieces are
// placed along it to a fraction of a pixel). [t0, t1] is the part of a→b inside near, far and
// the sides widened by guard (NDC units); false when nothing is left.
inline bool clipSegment(const glm::dvec4& a, const glm::dvec4& b, double guardX, double guardY,
                        double& t0, double& t1) {
    t0 = 0.0, t1 = 1.0;
    const double da[6] = {a.z + a.w,          a.w - a.z,          guardX * a.w + a.x,
                          guardX * a.w - a.x, guardY * a.w + a.y, guardY * a.w - a.y};
    const double db[6] = {b.z + b.w,          b.w - b.z,          guardX * b.w + b.x,
                          guardX * b.w - b.x, guardY * b.w + b.y, guardY * b.w - b.y};
    for (int k = 0; k < 6; ++k) {
        if (da[k] < 0.0 && db[k] < 0.0) return false;
        if (da[k] < 0.0)
            t0 = std::max(t0, da[k] / (da[k] - db[k]));
        else if (db[k] < 0.0)
            t1 = std::min(t1, da[k] / (da[k] - db[k]));
    }
    return t0 < t1;
}

}  // namespace facet::raster
