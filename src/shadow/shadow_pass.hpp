// The shadow pass: after the surfaces are drawn, every pixel's surface point (from the item
// buffer: its triangle and setup record) is asked, per shadow-casting light, how much of the
// light reaches it — through the shadow maps or by an exact ray — and a pixel some light does
// not fully reach is shaded again without it. Pixels every light reaches keep the color the
// surface pass gave them, so a lit pixel is the unshadowed image's (GL's) to the bit, in every
// mode: flat and gouraud are shaded again from the same vertex or face lighting with the
// shadowed lights' direct terms scaled down, at this pixel (never per vertex, which would bleed
// a shadow across a large triangle).
#pragma once

#include <facet/render.hpp>

#include "raster/draw_data.hpp"
#include "raster/raster_state.hpp"
#include "raster/surface_ids.hpp"
#include "shadow/occluders.hpp"
#include "shadow/shadow_maps.hpp"

namespace facet::shadow {

class ShadowPass {
  public:
    // Exact shadows: the frame's opaque triangles, in eye space, as the rays' occluders.
    void buildOccluders(const raster::DrawData& draw);
    ShadowMaps& maps() { return maps_; }
    ClosedCasters& closedCasters() { return closed_; }

    // Shades again the pixels of `target` (its rgba, drawn by a surface pass with `state` that
    // also wrote `ids`) that a shadow-casting light does not fully reach.
    void resolve(const raster::DrawData& draw, const raster::SurfaceIds& ids,
                 const raster::RasterState& state, const ShadowOptions& options,
                 const raster::RenderTarget& target);

  private:
    Occluders occluders_;
    std::vector<glm::uvec3> opaque_;  // with translucent surfaces, the others
    ShadowMaps maps_;
    ClosedCasters closed_;
};

}  // namespace facet::shadow
