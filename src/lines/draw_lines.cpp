#include "lines/draw_lines.hpp"

#include <cmath>

#include <facet/error.hpp>

#include "lines/chain.hpp"
#include "lines/closed_backs.hpp"
#include "lines/intersections.hpp"
#include "lines/line_raster.hpp"

namespace facet::lines {

void validateLineOptions(const LineOptions& o) {
    if (!(o.width > 0.0f && o.width <= 256.0f))
        throw Error("lines.width", "the line width must lie in (0, 256] pixels");
    if (!(o.creaseAngleDeg >= 0.0f && o.creaseAngleDeg <= 180.0f))
        throw Error("lines.creaseAngleDeg", "the crease angle must lie in [0, 180] degrees");
    for (int k = 0; k < 4; ++k)
        if (!std::isfinite(o.color[k])) throw Error("lines.color", "the line color must be finite");
}

namespace {

// Lines just outside the image still reach in by half their width.
float marginOf(const LineOptions& style) {
    return 0.5f * style.width + 2.0f;
}

// Every edge, whichever way its faces look: a wire frame of faces none of which is culled.
bool drawsEveryEdge(const LinePassState& pass) {
    return pass.style.edges == EdgeSet::all && !pass.cullBackFaces;
}

}  // namespace

int reachBeyondBand(const LineOptions& options) {
    // The margin, and the pixel beside a sample that the judge reads.
    return int(std::ceil(marginOf(options))) + 2;
}

void LineStage::prepare(const Scene& scene, const LinePassState& pass, raster::DrawData& draw) {
    const bool visibility = pass.decidesVisibility;
    const bool surfacesUnseen = visibility && pass.surfacesUnseen;
    // Which way each face looks: for silhouettes, culling and hiding, not for a whole wire frame.
    if (visibility || !drawsEveryEdge(pass)) computeTriangleViews(draw, views_);
    if (surfacesUnseen) draw.dropFaces.assign(draw.triangles.size(), raster::kKeepFaces);
    items_.meshes.resize(scene.instances.size());
    for (std::size_t n = 0; n < scene.instances.size(); ++n) {
        const Mesh& mesh = *scene.instances[n].mesh;
        MeshLines& lines = items_.meshes[n];
        lines.cached = nullptr;
        lines.firstVertex = draw.firstVertex[n];
        lines.firstTriangle = draw.firstTriangle[n];
        if (mesh.triangles.empty()) continue;
        lines.cached = &cache_.get(scene.instances[n].mesh, pass.style.creaseAngleDeg);
        if (!visibility) continue;
        const MeshEdges& edges = lines.cached->edges;
        closedPiecesSeenWhole(edges, views_, draw.translucent, draw.firstTriangle[n], seenWhole_);
        markUnseenBackFaces(mesh, edges, seenWhole_, draw.firstTriangle[n], views_,
                            surfacesUnseen ? &draw.dropFaces : nullptr);
    }
    cache_.dropUnused();
}

void LineStage::draw(const raster::DrawData& draw, const LinePassState& pass,
                     const raster::SurfaceIds* ids, Frame& frame, raster::LineLayer* layer) {
    const LineOptions& style = pass.style;
    const bool visibility = ids != nullptr;
    const bool keepHidden = visibility && style.hidden != HiddenStyle::off;
    const bool allEdges = style.edges == EdgeSet::all;

    items_.clearItems();
    if (!visibility && drawsEveryEdge(pass))
        drawEveryEdge(items_);
    else
        chooseEdges(pass.cullBackFaces, allEdges ? EdgeSelection::all : EdgeSelection::feature,
                    !visibility  ? ClosedBacks::seen
                    : keepHidden ? ClosedBacks::hidden
                                 : ClosedBacks::dropped,
                    views_, items_);
    if (style.intersections && visibility) collectIntersections(draw, items_);

    decideVisibility(items_, draw, frame, ids, keepHidden, marginOf(style), visibility_);
    // Chained only for those who take the vectors, and for dashes, whose pattern runs along
    // whole polylines; solid lines are drawn from the runs as they are.
    const bool dashed = style.drawInImage && keepHidden && style.hidden == HiddenStyle::dashed;
    const std::uint32_t keys = std::uint32_t(draw.clip.size());
    frame.visibleLines.clear();
    frame.hiddenLines.clear();
    if (style.polylines) chainRuns(visibility_.runs, true, keys, chain_, frame.visibleLines);
    // Dashes drawn into a layer take the depth of their points.
    std::vector<float>& hiddenDepth = lineScratch_.polylineDepth;
    hiddenDepth.clear();
    if (keepHidden && (style.polylines || dashed))
        chainRuns(visibility_.runs, false, keys, chain_, frame.hiddenLines,
                  dashed && layer ? &hiddenDepth : nullptr);

    if (style.drawInImage) {
        const LineTarget target{frame, layer};
        if (layer) layer->begin(frame.width, frame.height);
        if (keepHidden) {
            const Stroke hidden = dashed ? dashedStroke(style) : faintStroke(style);
            if (dashed) {
                strokeSegments(frame.hiddenLines, hiddenDepth, hidden, segments_);
                drawSegments(segments_, style.width, hidden.color, target, lineScratch_);
            } else {
                drawRuns(visibility_.runs, false, style.width, hidden.color, target, lineScratch_);
            }
        }
        drawRuns(visibility_.runs, true, style.width, style.color, target, lineScratch_);
    }
    if (!style.polylines) frame.hiddenLines.clear();  // chained for the dashes only
}

}  // namespace facet::lines
