// Issue 14's UV sphere, as simple generators make one: `columns` meridians and `rows` parallels
// from pole to pole, each pole a row of `columns` vertices (the south one at sin(pi) = 1.2e-16
// from the axis, apart by rounding alone), two triangles per quad, counter-clockwise seen from
// outside. 1000 x 501: a million triangles.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace facet::bench {

struct UvSphere {
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;
};

inline UvSphere uvSphere(long columns, long rows) {
    UvSphere s;
    s.positions.reserve(std::size_t(columns * rows));
    for (long i = 0; i < rows; ++i) {
        const double theta = M_PI * double(i) / double(rows - 1);
        for (long j = 0; j < columns; ++j) {
            const double phi = 2.0 * M_PI * double(j) / double(columns);
            s.positions.push_back(
                glm::vec3(glm::dvec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                     std::sin(theta) * std::sin(phi))));
        }
    }
    auto at = [&](long i, long j) { return std::uint32_t(i * columns + j % columns); };
    s.triangles.reserve(std::size_t(2 * columns * (rows - 1)));
    for (long i = 0; i + 1 < rows; ++i)
        for (long j = 0; j < columns; ++j) {
            s.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j)});
            s.triangles.push_back({at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
        }
    return s;
}

}  // namespace facet::bench
