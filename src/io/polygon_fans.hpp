// Polygons of the readers of facet's own (PLY, OFF) as triangles: a fan from the first corner,
// as GL_POLYGON draws a convex polygon. Faces of fewer than 3 corners are counted and skipped,
// and said once, as a warning.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include <facet/io.hpp>

namespace facet::io {

class PolygonFans {
  public:
    void add(const std::vector<std::uint32_t>& polygon, std::vector<glm::uvec3>& triangles) {
        if (polygon.size() < 3) {
            ++degenerate_;
            return;
        }
        for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
            triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
    }
    void reportTo(LoadReport& report) const {
        if (degenerate_ > 0)
            report.warnings.push_back("skipped " + std::to_string(degenerate_) +
                                      " faces with fewer than 3 corners");
    }

  private:
    std::size_t degenerate_ = 0;
};

}  // namespace facet::io
