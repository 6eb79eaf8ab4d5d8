#include "lines/triangle_views.hpp"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>
#include <glm/vec4.hpp>

namespace facet::lines {
namespace {

double det3(double a0, double a1, double a2, double b0, double b1, double b2, double c0, double c1,
            double c2) {
    return a0 * (b1 * c2 - b2 * c1) - a1 * (b0 * c2 - b2 * c0) + a2 * (b0 * c1 - b1 * c0);
}

}  // namespace

void computeTriangleViews(const raster::DrawData& draw, int width, int height, TriangleViews& out) {
    const std::size_t count = draw.triangles.size();
    out.facing.resize(count);
    out.depthSlope.resize(count);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 16384), [&](const auto& range) {
        for (std::size_t t = range.begin(); t != range.end(); ++t) {
            const glm::uvec3 v = draw.triangles[t];
            const glm::dvec4 a(draw.clip[v.x]), b(draw.clip[v.y]), c(draw.clip[v.z]);
            // The plane q with q·a = q·b = q·c = 0: its components are the 3×3 minors.
            const double qx = det3(a.y, a.z, a.w, b.y, b.z, b.w, c.y, c.z, c.w);
            const double qy = -det3(a.x, a.z, a.w, b.x, b.z, b.w, c.x, c.z, c.w);
            const double qz = det3(a.x, a.y, a.w, b.x, b.y, b.w, c.x, c.y, c.w);
            // qz is the (x, y, w) determinant: w₀w₁w₂ times twice the signed NDC area.
            const double facing = qz;
            out.facing[t] = facing > 0.0 ? 1 : facing < 0.0 ? -1 : 0;
            // z_ndc = −(qx·x_ndc + qy·y_ndc + qw)/qz with x_ndc = 2x/W − 1, y_ndc = 1 − 2y/H and
            // window z = (z_ndc + 1)/2.
            if (qz == 0.0) {
                out.depthSlope[t] = kSteep;
                continue;
            }
            const double dzdx = -qx / (qz * width), dzdy = qy / (qz * height);
            out.depthSlope[t] =
                float(std::min(double(kSteep), std::sqrt(dzdx * dzdx + dzdy * dzdy)));
        }
    });
}

}  // namespace facet::lines
