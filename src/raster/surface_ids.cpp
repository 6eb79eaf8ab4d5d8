#include "raster/surface_ids.hpp"

namespace facet::raster {

bool SurfaceIds::hidesPoint(std::uint32_t record, double px, double py, double z,
                            bool standsForFan) const {
    const SetupTriangle& r = recordAt(record);
    const double dx = px - r.originX, dy = py - r.originY;
    const double l1 = r.l1dx * dx + r.l1dy * dy, l2 = r.l2dx * dx + r.l2dy * dy;
    // Inside each side to within kInsideSlack pixels: a weight is the distance from the
    // opposite side over the height, and its gradient is one over the height.
    auto inside = [](double l, double gx, double gy) {
        return (l >= 0.0) | (l * l <= kInsideSlack * kInsideSlack * (gx * gx + gy * gy));
    };
    const bool holds =
        inside(l1, r.l1dx, r.l1dy) & inside(l2, r.l2dx, r.l2dy) &
        inside(1.0 - l1 - l2, -(double(r.l1dx) + r.l2dx), -(double(r.l1dy) + r.l2dy));
    // A triangle cut by the clipping planes is drawn as a fan of records: p may lie in a piece
    // no center saw, and the one seen at p's own cell is taken to reach it.
    const bool reaches = holds | (standsForFan & (r.baryIndex >= 0));
    // Nearer than the point all over the kInsideSlack disk around it, so that the slack cannot
    // let a steep surface (one seen edge-on) hide a line running past it.
    const double nearer = z - kDepthEpsilon - (r.z0 + l1 * r.dz1 + l2 * r.dz2);
    const double gx = double(r.dz1) * r.l1dx + double(r.dz2) * r.l2dx;
    const double gy = double(r.dz1) * r.l1dy + double(r.dz2) * r.l2dy;
    return reaches & (nearer > 0.0) &
           (nearer * nearer > kInsideSlack * kInsideSlack * (gx * gx + gy * gy));
}

}  // namespace facet::raster
