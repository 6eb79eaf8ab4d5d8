// A surface pass: the frame's triangles set up and binned in chunks of consecutive triangles (in
// parallel), then the tiles rasterized (in parallel, each by one thread, in submission order).
#pragma once

#include <span>
#include <vector>

#include "raster/draw_data.hpp"
#include "raster/raster_state.hpp"
#include "raster/setup.hpp"

namespace facet::pipeline {

// The 64×64 tiles of a width × height target.
raster::TileGrid tileGridFor(int width, int height);

// The chunks that hold the setup output of `triangles` consecutive triangles (at least one).
std::size_t chunkCountFor(std::size_t triangles);

// Sets up and bins triangles [begin, end) of `draw` into `chunks` (chunkCountFor(end − begin)
// of them), a chunk of consecutive ones in each, in parallel, as `state` says (`direct`: a
// depth-only pass's small triangles drawn instead).
void setUpChunks(const raster::DrawData& draw, std::size_t begin, std::size_t end,
                 const raster::RasterState& state, const raster::TileGrid& grid,
                 const raster::DirectDepth& direct, std::span<raster::SetupChunk> chunks);

// Draws the first `triangles` triangles of `draw` into `target` (0: clears it only), set up in
// batches into `chunks`, which keeps the setup output (all of it with an item buffer, whose
// records point into it; else the last batch's).
void runSurfacePass(const raster::DrawData& draw, std::size_t triangles,
                    const raster::RasterState& state, const raster::RenderTarget& target,
                    std::vector<raster::SetupChunk>& chunks);

}  // namespace facet::pipeline
