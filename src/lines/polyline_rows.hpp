// A band's polylines in the image: moved down to the band's place and cut to its rows, so that
// the bands of an image together hold each line once.
#pragma once

#include <facet/render.hpp>

namespace facet::lines {

// Moves every point down by `shift` pixels, then keeps only the parts of the polylines with
// top ≤ y ≤ bottom (a polyline that leaves the rows and comes back becomes two).
void cutToRows(Polylines& lines, float shift, float top, float bottom);

}  // namespace facet::lines
