// Vertex stage: every instance's vertices to clip and eye space, normals by the inverse transpose
// of the modelview, and — for gouraud — the lighting equation at each vertex.
#pragma once

#include <facet/render.hpp>
#include <facet/scene.hpp>

#include "raster/draw_data.hpp"

namespace facet::raster {

void runVertexStage(const Scene& scene, const RenderOptions& options, DrawData& draw);

}  // namespace facet::raster
