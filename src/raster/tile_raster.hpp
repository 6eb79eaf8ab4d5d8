// Tile rasterizer: one thread owns one 64×64 tile at a time and draws every triangle binned there
// in submission order, so no pixel needs a lock and the bytes never depend on the thread count.
#pragma once

#include <span>

#include "raster/draw_data.hpp"
#include "raster/raster_state.hpp"
#include "raster/setup.hpp"
#include "raster/surface_ids.hpp"

namespace facet::raster {

// Clears the tile when the state says so, then draws into the target what the chunks binned
// there: depth always, color when the target has it (shaded as the state says), and the
// nearest triangle at each pixel when it has ids.
void rasterTile(const DrawData& draw, std::span<const SetupChunk> chunks, const TileGrid& grid,
                int tile, const RasterState& state, const RenderTarget& target);

}  // namespace facet::raster
