#include "pipeline/passes.hpp"

namespace facet::pipeline {

std::vector<Pass> planFrame(const RenderOptions& options) {
    std::vector<Pass> passes;

    // The surfaces: shaded where they are seen; depth only, with the item buffer, where only
    // the lines judged against them are; cleared only, for a wire frame over nothing.
    Pass surfaces;
    surfaces.kind = PassKind::surfaces;
    surfaces.target.color = true;  // the background, at least
    surfaces.target.ids = options.decidesVisibility();
    surfaces.drawsTriangles = options.shading != Shading::none || options.decidesVisibility();
    surfaces.state.shading = options.shading;
    surfaces.state.flatLighting = options.flatLighting;
    surfaces.state.cullBackFaces = options.cullBackFaces;
    surfaces.state.clearColor = options.background;
    passes.push_back(surfaces);

    if (options.drawsLines()) {
        Pass lines;
        lines.kind = PassKind::lines;
        lines.target.color = options.lines.drawInImage;
        lines.lines.style = options.lines;
        lines.lines.decidesVisibility = options.decidesVisibility();
        lines.lines.surfacesUnseen = options.shading == Shading::none;
        lines.lines.cullBackFaces = options.cullBackFaces;
        passes.push_back(lines);
    }
    return passes;
}

}  // namespace facet::pipeline
