// Tile rasterizer: one thread owns one 64×64 tile at a time and draws every triangle binned there
// in submission order, so no pixel needs a lock and the bytes never depend on the thread count.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include <facet/render.hpp>

#include "raster/draw_data.hpp"
#include "raster/setup.hpp"

namespace facet::raster {

// What line drawing needs to know about the nearest surface at each pixel center: which
// triangle it is (a DrawData triangle index, kNoSurface where none) and how fast its window depth
// changes per pixel, in x and in y (down), so that its depth can be carried to nearby points.
struct SurfaceIds {
    static constexpr std::uint32_t kNoSurface = UINT32_MAX;
    std::vector<std::uint32_t> triangle;
    std::vector<glm::vec2> depthSlope;
};

// Clears the tile to the background, then draws into it what the chunks binned there. With
// `ids`, also records the nearest triangle at each pixel; line modes only fill depth and ids.
void rasterTile(const DrawData& draw, const std::vector<SetupChunk>& chunks, const TileGrid& grid,
                int tile, Frame& frame, SurfaceIds* ids);

}  // namespace facet::raster
