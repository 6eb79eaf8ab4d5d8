#include "pipeline/surface_pass.hpp"

#include <algorithm>
#include <string>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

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

std::size_t chunkCountFor(std::size_t triangles) {
    return std::max<std::size_t>(1, (triangles + kTrianglesPerChunk - 1) / kTrianglesPerChunk);
}

void setUpChunks(const raster::DrawData& draw, std::size_t begin, std::size_t end,
                 const raster::RasterState& state, const raster::TileGrid& grid,
                 const raster::DirectDepth& direct, std::span<raster::SetupChunk> chunks) {
    tbb::parallel_for(std::size_t(0), chunks.size(), [&](std::size_t c) {
        chunks[c].reset(grid.count());
        const std::size_t first = begin + c * kTrianglesPerChunk;
        raster::setupTriangles(draw, state, grid, std::min(end, first),
                               std::min(end, first + kTrianglesPerChunk), chunks[c], direct);
    });
}

namespace {

// Triangles set up at a time when no item buffer names their records. A batch's records are
// spent once its tiles are drawn, and the next batch sets up into the same memory: a large
// mesh's first frame touches a few megabytes of fresh pages, not its whole setup output (128 MB
// for 1M triangles, which the kernel zeroes page by page: most of that frame), and the setup
// output stays bounded. Each batch more walks every tile once more, and threads wait at each
// phase's end for the slowest chunk or tile. Measured at 1920x1080, 2 threads, medians of 3
// alternated runs of 11 frames, chunks a thread 2, 4 and 8: the open 1M-triangle UV sphere
// (bench/uv_sphere) flat 45.2, 45.4 and 51.0 ms, gouraud 45.7, 44.4 and 47.5, phong 51.4, 50.9
// and 52.4; closed, gouraud 29.4, 28.8 and 28.9, phong 33.2, 32.0 and 31.8; peak memory of the
// command 124, 133 and 150 MB (256 with one batch for all). Two, because a first frame faults
// in each batch's records afresh (2 MB a chunk): against four at b7ddf90, 7-9 alternated runs
// in a slow hour of this VM (steady frames ~90 ms, alike), the first frame 130 -> 120 ms
// (gouraud), 151 -> 133 (phong), 141 -> 113 (flat); peak memory 114 -> 105 MB. Setting up the
// next batch while this one's tiles were drawn (parallel_invoke) balanced the phases but made
// phong's frames 60% slower on this Xeon, for reasons not found yet.
std::size_t trianglesPerBatch() {
    return 2 * std::size_t(tbb::this_task_arena::max_concurrency()) * kTrianglesPerChunk;
}

void drawTiles(const raster::DrawData& draw, std::span<const raster::SetupChunk> chunks,
               const raster::TileGrid& grid, const raster::RasterState& state,
               const raster::RenderTarget& target) {
    tbb::parallel_for(0, grid.count(), [&](int tile) {
        raster::rasterTile(draw, chunks, grid, tile, state, target);
    });
}

}  // namespace

void runSurfacePass(const raster::DrawData& draw, std::size_t triangles,
                    const raster::RasterState& state, const raster::RenderTarget& target,
                    std::vector<raster::SetupChunk>& chunks) {
    raster::TileGrid grid = tileGridFor(target.width, target.height);
    if (target.samples > 1) grid.samples = raster::samplePattern(target.samples).box;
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
    if (target.ids) {  // the item buffer names records of every chunk: all set up at once, kept
        const std::size_t count = chunkCountFor(triangles);
        if (count > raster::SurfaceIds::kMaxChunks)
            throw Error("scene",
                        "too many triangles for a line drawing or shadows (at most " +
                            std::to_string(raster::SurfaceIds::kMaxChunks * kTrianglesPerChunk) +
                            ")");
        chunks.resize(count);
        setUpChunks(draw, 0, triangles, state, grid, direct, chunks);
        target.ids->chunks = &chunks;
        drawTiles(draw, chunks, grid, tiles, target);
        return;
    }
    const std::size_t perBatch = trianglesPerBatch();
    chunks.resize(chunkCountFor(std::min(triangles, perBatch)));
    for (std::size_t begin = 0;; begin += perBatch) {
        const std::size_t end = std::min(triangles, begin + perBatch);
        const std::span batch(chunks.data(), chunkCountFor(end - begin));
        setUpChunks(draw, begin, end, state, grid, direct, batch);
        drawTiles(draw, batch, grid, tiles, target);
        if (end == triangles) break;
        tiles.clear = false;  // the first batch's tiles cleared the target
    }
}

}  // namespace facet::pipeline
