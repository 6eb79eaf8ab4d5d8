// A surface pass: the frame's triangles set up and binned in chunks of consecutive triangles (in
// parallel), then the tiles rasterized (in parallel, each by one thread, in submission order).
#pragma once

#include <vector>

#include "raster/draw_data.hpp"
#include "raster/raster_state.hpp"
#include "raster/setup.hpp"

namespace facet::pipeline {

// The 64×64 tiles of a width × height target.
raster::TileGrid tileGridFor(int width, int height);

// Sets up and bins the first `triangles` triangles of `draw` in chunks of consecutive ones, in
// parallel, as `state` says (`named`: the item buffer will name their records, which bounds
// the chunks; `direct`: a depth-only pass's small triangles drawn instead).
void setUpChunks(const raster::DrawData& draw, std::size_t triangles,
                 const raster::RasterState& state, const raster::TileGrid& grid, bool named,
                 const raster::DirectDepth& direct, std::vector<raster::SetupChunk>& chunks);

// Draws the first `triangles` triangles of `draw` into `target` (0: clears it only). `chunks`
// keeps the setup output, which the item buffer's records point into.
void runSurfacePass(const raster::DrawData& draw, std::size_t triangles,
                    const raster::RasterState& state, const raster::RenderTarget& target,
                    std::vector<raster::SetupChunk>& chunks);

}  // namespace facet::pipeline
