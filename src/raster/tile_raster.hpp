// Tile rasterizer: one thread owns one 64×64 tile at a time and draws every triangle binned there
// in submission order, so no pixel needs a lock and the bytes never depend on the thread count.
#pragma once

#include <vector>

#include <facet/render.hpp>

#include "raster/draw_data.hpp"
#include "raster/setup.hpp"

namespace facet::raster {

// Clears the tile to the background, then draws into it what the chunks binned there.
void rasterTile(const DrawData& draw, const std::vector<SetupChunk>& chunks, const TileGrid& grid,
                int tile, Frame& frame);

}  // namespace facet::raster
