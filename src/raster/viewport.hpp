// The viewport transform and snapping: clip space to window coordinates, once per vertex for
// triangles that need no clipping and once per clipped corner for those that do.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "raster/fixed_point.hpp"

namespace facet::raster {

struct WindowVertex {
    std::int32_t x, y;  // snapped to fixed point, y down (row 0 at the top): below 2^23
    float fx, fy;       // the same, unsnapped, in pixels
    float z;            // window depth in [0, 1]
    float invW;
};

// False when the position has no finite projection.
inline bool toWindow(const glm::vec4& clip, int width, int height, WindowVertex& out) {
    const float invW = 1.0f / clip.w;
    const glm::vec3 ndc = glm::vec3(clip) * invW;
    if (!std::isfinite(ndc.x) || !std::isfinite(ndc.y) || !std::isfinite(ndc.z)) return false;
    // The viewport transform as GL states it, x_w = x_ndc·(w/2) + w/2, and snapped in GL's
    // y-up window; the frame's rows go down, so y is mirrored after snapping, in integers.
    const float halfWidth = 0.5f * float(width), halfHeight = 0.5f * float(height);
    const float x = ndc.x * halfWidth + halfWidth;
    const float yUp = ndc.y * halfHeight + halfHeight;
    out.x = std::int32_t(std::llrint(x * float(kSubpixelOne)));
    out.y =
        std::int32_t(std::int64_t(height) * kSubpixelOne - std::llrint(yUp * float(kSubpixelOne)));
    out.fx = x;
    out.fy = float(height) - yUp;
    // (Finite here: clamped by comparisons, which compile inline, where fmin and fmax are calls.)
    out.z = std::clamp((ndc.z + 1.0f) * 0.5f, 0.0f, 1.0f);
    out.invW = invW;
    return true;
}

// A point's window position unsnapped and in double, for lines judged along their length:
// pixels with y down (row 0 at the top), and window depth in [0, 1] for points inside the
// depth range.
struct WindowPoint {
    double x, y, z;
};

inline WindowPoint windowPointOf(const glm::dvec4& c, int width, int height) {
    return {(c.x / c.w + 1.0) * 0.5 * width, (1.0 - c.y / c.w) * 0.5 * height,
            (c.z / c.w + 1.0) * 0.5};
}

}  // namespace facet::raster
