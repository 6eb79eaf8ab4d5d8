// Where a shadow ray leaves a surface: a point moved off the triangle far enough that the ray
// cannot hit the triangle it starts on, nor, near the terminator of a coarsely tessellated
// curved surface, its neighbors (the flat facets lie inside the smooth surface the normals
// describe, so a point lit by its shading normal can sit below its neighbors' planes: the
// blocky "shadow terminator").
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace facet::shadow {

// The point moved out of the facets toward the smooth surface (Hanika, "Hacking the shadow
// terminator", Ray Tracing Gems II, ch. 4): by each corner's weight, as far as the point lies
// below that corner's tangent plane, along the corner's normal. A point above every tangent
// plane (a saddle, a concave part) is left where it is.
inline glm::vec3 liftToSmoothSurface(const glm::vec3 corner[3], const glm::vec3 normal[3],
                                     glm::vec3 weights, glm::vec3 point) {
    glm::vec3 lifted = point;
    for (int k = 0; k < 3; ++k) {
        const float below = glm::dot(corner[k] - point, normal[k]);
        if (below > 0.0f) lifted += weights[k] * below * normal[k];
    }
    return lifted;
}

// The point pushed off its surface along the unit normal `n` by a distance that grows with the
// point's own magnitude, so that float's rounding cannot put it back behind the surface
// (Wächter and Binder, "A fast and robust method for avoiding self-intersection", Ray Tracing
// Gems, ch. 6): each coordinate moved by 256·n ulps, or near 0, where ulps vanish, by n/65536.
inline glm::vec3 pushOffSurface(glm::vec3 p, glm::vec3 n) {
    glm::vec3 out;
    for (int k = 0; k < 3; ++k) {
        if (std::fabs(p[k]) < 1.0f / 32.0f) {
            out[k] = p[k] + n[k] / 65536.0f;
            continue;
        }
        const auto ulps = std::int32_t(256.0f * n[k]);
        const auto bits = std::bit_cast<std::int32_t>(p[k]);
        out[k] = std::bit_cast<float>(bits + (p[k] < 0.0f ? -ulps : ulps));
    }
    return out;
}

}  // namespace facet::shadow
