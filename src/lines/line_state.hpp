// What a line pass is asked to do: the frame's line options, and what it must know of how the
// surfaces were drawn (pipeline/passes.hpp fills it in).
#pragma once

#include <facet/render.hpp>

namespace facet::lines {

struct LinePassState {
    LineOptions style;
    bool decidesVisibility = false;  // judge lines against the item buffer
    bool surfacesUnseen = false;     // a line drawing: no surface is shaded
    bool cullBackFaces = false;      // the edges of culled faces are not drawn either
};

}  // namespace facet::lines
