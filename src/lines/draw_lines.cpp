#include "lines/draw_lines.hpp"

#include <cmath>

#include <facet/error.hpp>

#include "lines/chain.hpp"
#include "lines/intersections.hpp"
#include "lines/line_raster.hpp"

namespace facet::lines {

void validateLineOptions(const LineOptions& o) {
    if (!(o.width > 0.0f && o.width <= 256.0f))
        throw Error("lines", "the line width must lie in (0, 256] pixels");
    if (!(o.creaseAngleDeg >= 0.0f && o.creaseAngleDeg <= 180.0f))
        throw Error("lines", "the crease angle must lie in [0, 180] degrees");
    for (int k = 0; k < 4; ++k)
        if (!std::isfinite(o.color[k])) throw Error("lines", "the line color must be finite");
}

bool drawsLines(const RenderOptions& options) {
    return isLineMode(options.mode) || options.lines.edges != EdgeSet::none;
}

bool decidesVisibility(const RenderOptions& options) {
    return drawsLines(options) && options.mode != RenderMode::wireframe;
}

void LineStage::draw(const Scene& scene, const raster::DrawData& draw,
                     const raster::SurfaceIds* ids, Frame& frame) {
    const RenderOptions& options = draw.options;
    const LineOptions& style = options.lines;
    const bool visibility = ids != nullptr;
    const bool keepHidden = visibility && style.hidden != HiddenStyle::off;
    const bool allEdges = options.mode == RenderMode::wireframe ||
                          options.mode == RenderMode::hiddenLine ||
                          (!isLineMode(options.mode) && style.edges == EdgeSet::all);

    items_.clear();
    computeTriangleViews(draw, views_);
    collectEdges(scene, draw, cache_, allEdges ? EdgeSelection::all : EdgeSelection::feature,
                 style.creaseAngleDeg, visibility, views_, items_);
    cache_.dropUnused();
    if (style.intersections && visibility) collectIntersections(draw, items_);

    // Lines just outside the image still reach in by half their width.
    const float margin = 0.5f * style.width + 2.0f;
    cutIntoRuns(items_, draw, frame, ids, keepHidden, margin, runs_);
    chainRuns(runs_, true, std::uint32_t(draw.clip.size()), chain_, frame.visibleLines);
    if (keepHidden)
        chainRuns(runs_, false, std::uint32_t(draw.clip.size()), chain_, frame.hiddenLines);
    else
        frame.hiddenLines.clear();

    if (!style.drawInImage) return;
    if (keepHidden) {
        const Stroke hidden =
            style.hidden == HiddenStyle::dashed ? dashedStroke(style) : faintStroke(style);
        lineCoverage(frame.hiddenLines, hidden, frame.width, frame.height, lineScratch_, coverage_);
        compositeCoverage(coverage_, hidden.color, frame);
    }
    const Stroke visible{style.width, style.color, 0.0f, 0.0f};
    lineCoverage(frame.visibleLines, visible, frame.width, frame.height, lineScratch_, coverage_);
    compositeCoverage(coverage_, visible.color, frame);
}

}  // namespace facet::lines
