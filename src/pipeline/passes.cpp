#include "pipeline/passes.hpp"

namespace facet::pipeline {

FramePlan planFrame(const RenderOptions& options) {
    FramePlan passes;

    // The surfaces: shaded where they are seen; depth only, with the item buffer, where only
    // the lines judged against them are; cleared only, for a wire frame over nothing.
    Pass surfaces;
    surfaces.kind = PassKind::surfaces;
    surfaces.target.color = true;  // the background, at least
    // The shadow pass finds each pixel's surface point through the item buffer, and so do the
    // surface buffers.
    surfaces.target.ids =
        options.decidesVisibility() || options.drawsShadows() || options.buffers.any();
    surfaces.drawsTriangles = options.shading != Shading::none || options.decidesVisibility();
    surfaces.state.shading = options.shading;
    surfaces.state.flatLighting = options.flatLighting;
    surfaces.state.cullBackFaces = options.cullBackFaces;
    surfaces.state.clearColor = options.background;
    surfaces.state.subset = raster::TriangleSubset::opaque;  // the translucent: the blend pass
    passes.add(surfaces);

    if (options.drawsShadows()) {
        Pass shadows;
        shadows.kind = PassKind::shadows;
        shadows.target.color = true;
        shadows.state = surfaces.state;  // shades again as the surfaces were shaded
        passes.add(shadows);
    }

    // Lines before the translucent surfaces: with any in the frame, they are drawn into a layer
    // the blend pass composites among them (raster/line_layer.hpp), else over the image.
    if (options.drawsLines()) {
        Pass lines;
        lines.kind = PassKind::lines;
        lines.target.color = options.lines.drawInImage;
        lines.lines.style = options.lines;
        lines.lines.decidesVisibility = options.decidesVisibility();
        lines.lines.surfacesUnseen = options.shading == Shading::none;
        lines.lines.cullBackFaces = options.cullBackFaces;
        passes.add(lines);
    }
    if (options.blending.enabled && options.shading != Shading::none) {
        Pass blend;
        blend.kind = PassKind::blend;
        blend.target.color = true;
        blend.state = surfaces.state;
        blend.state.depthWrite = false;
        passes.add(blend);
    }

    return passes;
}

}  // namespace facet::pipeline
