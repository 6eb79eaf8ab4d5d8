// Runs into polylines: runs that meet at a shared end (a mesh vertex) are joined, so a drawing
// is a few long strokes rather than one segment per edge. Each run is used exactly once.
#pragma once

#include <vector>

#include <facet/render.hpp>

#include "lines/visibility.hpp"

namespace facet::lines {

// Chains the runs whose `visible` equals `visible`; the same runs always give the same polylines.
void chainRuns(const std::vector<Run>& runs, bool visible, Polylines& out);

}  // namespace facet::lines
