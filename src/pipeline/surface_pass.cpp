#include "pipeline/surface_pass.hpp"

#include <algorithm>
#include <string>

#include <tbb/parallel_for.h>

#include <facet/error.hpp>

#include "raster/surface_ids.hpp"
#include "raster/tile_raster.hpp"

namespace facet::pipeline {

using raster::kTrianglesPerChunk;

raster::TileGrid tileGridFor(int width, int height) {
    raster::TileGrid grid;
    grid.width = width;
    grid.height = height;
    grid.columns = (width + raster::TileGrid::kTileSize - 1) / raster::TileGrid::kTileSize;
    grid.rows = (height + raster::TileGrid::kTileSize - 1) / raster::TileGrid::kTileSize;
    return grid;
}

void setUpChunks(const raster::DrawData& draw, std::size_t triangles,
                 const raster::RasterState& state, const raster::TileGrid& grid, bool named,
                 const raster::DirectDepth& direct, std::vector<raster::SetupChunk>& chunks) {
    const std::size_t chunkCount =
        std::max<std::size_t>(1, (triangles + kTrianglesPerChunk - 1) / kTrianglesPerChunk);
    if (named && chunkCount > raster::SurfaceIds::kMaxChunks)
        throw Error("scene",
                    "too many triangles for a line drawing or shadows (at most " +
                        std::to_string(raster::SurfaceIds::kMaxChunks * kTrianglesPerChunk) + ")");
    chunks.resize(chunkCount);
    tbb::parallel_for(std::size_t(0), chunkCount, [&](std::size_t c) {
        chunks[c].reset(grid.count());
        const std::size_t begin = c * kTrianglesPerChunk;
        raster::setupTriangles(draw, state, grid, begin,
                               std::min(triangles, begin + kTrianglesPerChunk), chunks[c], direct);
    });
}

void runSurfacePass(const raster::DrawData& draw, std::size_t triangles,
                    const raster::RasterState& state, const raster::RenderTarget& target,
                    std::vector<raster::SetupChunk>& chunks) {
    const raster::TileGrid grid = tileGridFor(target.width, target.height);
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
    setUpChunks(draw, triangles, state, grid, target.ids != nullptr, direct, chunks);
    if (target.ids) target.ids->chunks = &chunks;
    tbb::parallel_for(0, grid.count(), [&](int tile) {
        raster::rasterTile(draw, chunks, grid, tile, tiles, target);
    });
}

}  // namespace facet::pipeline
