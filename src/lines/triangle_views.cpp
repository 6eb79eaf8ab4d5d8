#include "lines/triangle_views.hpp"

#include <tbb/parallel_for.h>
#include <glm/vec4.hpp>

namespace facet::lines {

void computeTriangleViews(const raster::DrawData& draw, TriangleViews& out) {
    const std::size_t count = draw.triangles.size();
    out.facing.resize(count);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 16384), [&](const auto& range) {
        for (std::size_t t = range.begin(); t != range.end(); ++t) {
            const glm::uvec3 v = draw.triangles[t];
            const glm::dvec4 a(draw.clip[v.x]), b(draw.clip[v.y]), c(draw.clip[v.z]);
            // The determinant of the rows (x, y, w): w₀w₁w₂ times twice the signed NDC area.
            const double det = a.x * (b.y * c.w - b.w * c.y) - a.y * (b.x * c.w - b.w * c.x) +
                               a.w * (b.x * c.y - b.y * c.x);
            out.facing[t] = det > 0.0 ? 1 : det < 0.0 ? -1 : 0;
        }
    });
}

}  // namespace facet::lines
