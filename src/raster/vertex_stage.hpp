// Vertex stage: every instance's vertices to clip and eye space, normals by the inverse transpose
// of the modelview, and — for gouraud — the lighting equation at each vertex.
#pragma once

#include <facet/render.hpp>
#include <facet/scene.hpp>

#include "raster/draw_data.hpp"
#include "raster/raster_state.hpp"

namespace facet::raster {

// Transforms every instance of `scene` as seen from `view` (lights too: into its eye space).
void runVertexStage(const Scene& scene, const View& view, const RenderOptions& options,
                    DrawData& draw);

}  // namespace facet::raster
