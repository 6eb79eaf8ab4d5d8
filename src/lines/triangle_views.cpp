#include "lines/triangle_views.hpp"

#include <tbb/parallel_for.h>
#include <glm/vec4.hpp>

namespace facet::lines {

void computeTriangleViews(const raster::DrawData& draw, TriangleViews& out) {
    constexpr std::size_t kAhead = 48;
    const std::size_t count = draw.triangles.size();
    out.flags.resize(count);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 16384), [&](const auto& range) {
        for (std::size_t t = range.begin(); t != range.end(); ++t) {
            // Corners asked for a few dozen triangles ahead, wherever the mesh put them (16
            // ahead was too close: 0.8 ms more for the 940k bunny).
            if (t + kAhead < range.end()) {
                const glm::uvec3 ahead = draw.triangles[t + kAhead];
                for (int k = 0; k < 3; ++k) __builtin_prefetch(&draw.clip[ahead[k]]);
            }
            const glm::uvec3 v = draw.triangles[t];
            const glm::dvec4 a(draw.clip[v.x]), b(draw.clip[v.y]), c(draw.clip[v.z]);
            // The determinant of the rows (x, y, w): w₀w₁w₂ times twice the signed NDC area.
            const double det = a.x * (b.y * c.w - b.w * c.y) - a.y * (b.x * c.w - b.w * c.x) +
                               a.w * (b.x * c.y - b.y * c.x);
            const bool mirrored = draw.mirrored[t] != 0;
            std::uint8_t flags = 0;
            if (det > 0.0) flags |= TriangleViews::kWoundFront;
            if (mirrored ? det < 0.0 : det > 0.0) flags |= TriangleViews::kTowardViewer;
            auto beforeNear = [](const glm::dvec4& p) { return p.z > -p.w && p.w > 0.0; };
            if (beforeNear(a) && beforeNear(b) && beforeNear(c))
                flags |= TriangleViews::kBeforeNear;
            out.flags[t] = flags;
        }
    });
}

}  // namespace facet::lines
