// A surface pass: the frame's triangles set up and binned in chunks of consecutive triangles (in
// parallel), then the tiles rasterized (in parallel, each by one thread, in submission order).
#pragma once

#include <vector>

#include "raster/draw_data.hpp"
#include "raster/raster_state.hpp"
#include "raster/setup.hpp"

namespace facet::pipeline {

// Draws the first `triangles` triangles of `draw` into `target` (0: clears it only). `chunks`
// keeps the setup output, which the item buffer's records point into.
void runSurfacePass(const raster::DrawData& draw, std::size_t triangles,
                    const raster::RasterState& state, const raster::RenderTarget& target,
                    std::vector<raster::SetupChunk>& chunks);

}  // namespace facet::pipeline
