// Measures for line drawings, shared by the line tests: which pixels carry ink, how many of one
// set lie near another, and where a world point lands in the image (by the GL formulas, from the
// camera's fields, not through facet's pipeline).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <facet/facet.hpp>

namespace facet::testing {

// Pixels whose color has moved from the background by at least `fraction` of the way to the
// line color (the largest channel decides).
inline std::vector<bool> inkMask(const Frame& frame, const glm::vec4& background,
                                 const glm::vec4& line, double fraction) {
    std::vector<bool> ink(std::size_t(frame.width) * frame.height, false);
    for (std::size_t i = 0; i < ink.size(); ++i) {
        double moved = 0;
        for (int k = 0; k < 3; ++k) {
            const double bg = std::lround(background[k] * 255), fg = std::lround(line[k] * 255);
            if (bg == fg) continue;
            moved = std::max(moved, (frame.rgba[4 * i + k] - bg) / (fg - bg));
        }
        ink[i] = moved >= fraction;
    }
    return ink;
}

inline std::size_t countSet(const std::vector<bool>& mask) {
    return std::size_t(std::count(mask.begin(), mask.end(), true));
}

// Whether a set pixel lies within `radius` pixels (Chebyshev) of the pixel holding point p.
inline bool setNear(const std::vector<bool>& mask, int width, int height, glm::dvec2 p,
                    int radius = 1) {
    const int px = int(std::floor(p.x)), py = int(std::floor(p.y));
    for (int y = std::max(0, py - radius); y <= std::min(height - 1, py + radius); ++y)
        for (int x = std::max(0, px - radius); x <= std::min(width - 1, px + radius); ++x)
            if (mask[std::size_t(y) * width + x]) return true;
    return false;
}

// The fraction of `of`'s set pixels with a set pixel of `near` within `radius` (Chebyshev).
inline double fractionNear(const std::vector<bool>& of, const std::vector<bool>& near, int width,
                           int height, int radius = 1) {
    std::size_t total = 0, close = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            if (!of[std::size_t(y) * width + x]) continue;
            ++total;
            close += setNear(near, width, height, {x + 0.5, y + 0.5}, radius);
        }
    return total ? double(close) / double(total) : 1.0;
}

// Where a world point lands in a width×height image: x right, y down, pixels; z the window depth.
inline glm::vec3 projectToImage(const Camera& camera, const glm::vec3& world, int width,
                                int height) {
    const float aspect = float(width) / float(height);
    glm::mat4 projection;
    if (camera.projection == Projection::perspective) {
        projection = glm::perspective(glm::radians(camera.fovY), aspect, camera.near, camera.far);
    } else {
        const float h = 0.5f * camera.orthoHeight, w = h * aspect;
        projection = glm::ortho(-w, w, -h, h, camera.near, camera.far);
    }
    const glm::vec4 clip =
        projection * glm::lookAt(camera.eye, camera.target, camera.up) * glm::vec4(world, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return {(ndc.x + 1) * 0.5f * width, (1 - ndc.y) * 0.5f * height, (ndc.z + 1) * 0.5f};
}

inline double distanceToSegment(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
    const glm::dvec2 d = b - a;
    const double len2 = glm::dot(d, d);
    const double t = len2 > 0 ? std::clamp(glm::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
    return glm::distance(p, a + t * d);
}

}  // namespace facet::testing
