// The test that decides a line's piece is hidden: is a surface, by the setup record that drew
// it (its depth and weight planes), nearer than the line at the piece's midpoint p, and does its
// projection hold p? (visibility.hpp says when it is asked.)
#pragma once

#include "raster/setup.hpp"

namespace facet::lines {

constexpr double kDepthEpsilon = 1.0 / (1 << 20);
// Pixels: a point on a side two surfaces share is inside both, whatever the rounding of their
// planes (stored in float: their sides are placed to ~1e-7 px).
constexpr double kInsideSlack = 1e-5;

// Whether surface r is nearer at p than the line (depth z there) and its projection holds p.
// `standsForFan`: r was seen at p's own cell, and may stand for the other fan pieces of a
// triangle cut by the clipping planes. Branch-free: it is asked of four surfaces at a time.
// (Out of line, as it was when the line modes' speed was measured; inlined into the judge's
// loops it measured no faster.)
bool hides(const raster::SetupTriangle& r, double px, double py, double z, bool standsForFan);

}  // namespace facet::lines
