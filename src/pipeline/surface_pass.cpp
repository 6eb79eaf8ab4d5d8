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
    chunks.resize(chunkCount);
    tbb::parallel_for(std::size_t(0), chunkCount, [&](std::size_t c) {
        chunks[c].reset(grid.count());
        const std::size_t begin = c * kTrianglesPerChunk;
        raster::setupTriangles(draw, state, grid, begin,
                               std::min(triangles, begin + kTrianglesPerChunk), chunks[c]);
    });
    if (target.ids) target.ids->chunks = &chunks;
    tbb::parallel_for(0, grid.count(), [&](int tile) {
        raster::rasterTile(draw, chunks, grid, tile, state, target);
    });
}

}  // namespace facet::pipeline
