// The line stage of a frame: choose the edges (and intersection lines), decide their visibility
// against the surfaces just drawn, chain them into polylines, and draw those over the frame.
#pragma once

#include <vector>

#include <facet/render.hpp>

#include "lines/chain.hpp"
#include "lines/edge_cache.hpp"
#include "lines/line_items.hpp"
#include "lines/line_raster.hpp"
#include "lines/line_state.hpp"
#include "lines/triangle_views.hpp"
#include "lines/visibility.hpp"
#include "raster/draw_data.hpp"
#include "raster/line_layer.hpp"
#include "raster/surface_ids.hpp"

namespace facet::lines {

// Throws facet::Error for line options no drawing can honor (a width that is not a number or
// outside (0, 256] pixels, a crease angle outside [0, 180], a color that is not finite).
void validateLineOptions(const LineOptions& options);

// How many pixels beyond a band's edge its lines may depend on: a line that far out still
// reaches into the band by half its width, and is judged against the surfaces around it.
int reachBeyondBand(const LineOptions& options);

// Keeps each mesh's edges and the frame's work areas from one frame to the next.
class LineStage {
  public:
    // Before the surfaces are drawn: each mesh's edges and which way each triangle faces; for
    // line drawings (whose surfaces are not seen), marks the back faces of closed pieces seen
    // from outside in draw.dropFaces, so that setup skips them.
    void prepare(const Scene& scene, const LinePassState& pass, raster::DrawData& draw);
    // After: `ids` holds the surfaces when visibility is decided (null for the wire frame).
    // With `layer` (the frame has translucent surfaces), the lines are drawn there, for the
    // blend pass to composite among them, rather than over the image.
    void draw(const raster::DrawData& draw, const LinePassState& pass,
              const raster::SurfaceIds* ids, Frame& frame, raster::LineLayer* layer = nullptr);

  private:
    EdgeCache cache_;
    LineItems items_;
    TriangleViews views_;
    VisibilityWork visibility_;
    std::vector<std::uint8_t> seenWhole_;  // per piece of the mesh at hand
    ChainScratch chain_;
    std::vector<Segment> segments_;
    LineScratch lineScratch_;
};

}  // namespace facet::lines
