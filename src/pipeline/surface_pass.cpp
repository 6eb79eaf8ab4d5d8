#include "pipeline/surface_pass.hpp"

#include <algorithm>
#include <string>

#include <tbb/parallel_for.h>

#include <facet/error.hpp>

#include "raster/surface_ids.hpp"
#include "raster/tile_raster.hpp"

namespace facet::pipeline {

using raster::kTrianglesPerChunk;

void runSurfacePass(const raster::DrawData& draw, std::size_t triangles,
                    const raster::RasterState& state, const raster::RenderTarget& target,
                    std::vector<raster::SetupChunk>& chunks) {
    raster::TileGrid grid;
    grid.width = target.width;
    grid.height = target.height;
    grid.columns = (target.width + raster::TileGrid::kTileSize - 1) / raster::TileGrid::kTileSize;
    grid.rows = (target.height + raster::TileGrid::kTileSize - 1) / raster::TileGrid::kTileSize;

    const std::size_t chunkCount =
        std::max<std::size_t>(1, (triangles + kTrianglesPerChunk - 1) / kTrianglesPerChunk);
    if (target.ids && chunkCount > raster::SurfaceIds::kMaxChunks)
        throw Error("scene",
                    "too many triangles for a line drawing or shadows (at most " +
                        std::to_string(raster::SurfaceIds::kMaxChunks * kTrianglesPerChunk) + ")");
    // Depth alone (a shadow map): the small triangles are drawn at setup, into a buffer
    // cleared before it, and only the larger ones binned.
    raster::DirectDepth direct;
    raster::RasterState tiles = state;
    if (!target.rgba && !target.ids && state.depthTest && state.depthWrite) {
        direct = {target.depth, target.width};
        if (state.clear) {
            tbb::parallel_for(0, target.height, [&](int y) {
                std::fill_n(target.depth + std::size_t(y) * target.width, target.width, 1.0f);
            });
            tiles.clear = false;
        }
    }
    chunks.resize(chunkCount);
    tbb::parallel_for(std::size_t(0), chunkCount, [&](std::size_t c) {
        chunks[c].reset(grid.count());
        const std::size_t begin = c * kTrianglesPerChunk;
        raster::setupTriangles(draw, state, grid, begin,
                               std::min(triangles, begin + kTrianglesPerChunk), chunks[c], direct);
    });
    if (target.ids) target.ids->chunks = &chunks;
    tbb::parallel_for(0, grid.count(), [&](int tile) {
        raster::rasterTile(draw, chunks, grid, tile, tiles, target);
    });
}

}  // namespace facet::pipeline
