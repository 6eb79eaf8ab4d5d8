// The surface buffers a frame may hand back besides its image (RenderOptions::buffers): eye
// depth, world normals and ids of the surface at each pixel center, made from the item buffer
// after the opaque surfaces are drawn. Each pixel's surface point is where the ray through its
// center meets the triangle the item buffer names, found again in double precision from the
// mesh, so the depth and normals are the surface's own and not the rasterizer's interpolants.
#pragma once

#include <facet/render.hpp>
#include <facet/scene.hpp>

#include "raster/draw_data.hpp"
#include "raster/surface_ids.hpp"

namespace facet::pipeline {

// Fills the buffers options.buffers asks for, for the frame's rows (its first row is row
// frame.firstRow of the options.width × options.height image), and empties the others.
void fillSurfaceBuffers(const Scene& scene, const raster::DrawData& draw,
                        const raster::SurfaceIds& ids, const RenderOptions& options, Frame& frame);

}  // namespace facet::pipeline
