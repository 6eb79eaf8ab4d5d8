// render(): the frame's stages in order — vertex stage, setup and binning in chunks of
// consecutive triangles, then the tiles — each stage parallel, none sharing a pixel.
#include <facet/error.hpp>
#include <facet/render.hpp>

#include <algorithm>
#include <string>
#include <thread>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "lines/draw_lines.hpp"
#include "raster/draw_data.hpp"
#include "raster/setup.hpp"
#include "raster/tile_raster.hpp"
#include "raster/vertex_stage.hpp"

namespace facet {

void validateImageSize(int width, int height, const char* flag) {
    if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
        throw Error(flag, std::to_string(width) + "x" + std::to_string(height) +
                              " is not a usable image size (each side must be 1 to " +
                              std::to_string(kMaxImageSide) + " pixels)");
}

struct Renderer::State {
    raster::DrawData draw;
    std::vector<raster::SetupChunk> chunks;
    Frame frame;
    raster::SurfaceIds ids;
    lines::LineStage lines;
    std::unique_ptr<tbb::task_arena> arena;
    int arenaThreads = 0;
};

Renderer::Renderer() : state_(std::make_unique<State>()) {}
Renderer::~Renderer() = default;

namespace {

using raster::kTrianglesPerChunk;

int threadCount(int requested) {
    if (requested > 0) return requested;
    return int(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace

const Frame& Renderer::render(const Scene& scene, const RenderOptions& options) {
    validateImageSize(options.width, options.height, "--size");
    State& s = *state_;
    const int threads = threadCount(options.threads);
    if (!s.arena || s.arenaThreads != threads) {
        s.arena = std::make_unique<tbb::task_arena>(threads);
        s.arenaThreads = threads;
    }
    Frame& frame = s.frame;
    frame.width = options.width;
    frame.height = options.height;
    frame.rgba.resize(std::size_t(options.width) * options.height * 4);
    frame.depth.resize(std::size_t(options.width) * options.height);

    raster::TileGrid grid;
    grid.width = options.width;
    grid.height = options.height;
    grid.columns = (options.width + raster::TileGrid::kTileSize - 1) / raster::TileGrid::kTileSize;
    grid.rows = (options.height + raster::TileGrid::kTileSize - 1) / raster::TileGrid::kTileSize;

    const bool drawsLines = lines::drawsLines(options);
    if (drawsLines) lines::validateLineOptions(options.lines);
    const bool visibility = lines::decidesVisibility(options);
    if (visibility) {
        s.ids.triangle.resize(frame.depth.size());
        s.ids.record.resize(frame.depth.size());
        s.ids.chunks = &s.chunks;
    }
    raster::SurfaceIds* ids = visibility ? &s.ids : nullptr;

    s.arena->execute([&] {
        raster::runVertexStage(scene, options, s.draw);
        if (drawsLines) s.lines.prepare(scene, s.draw);
        // The wire frame draws no surface: every edge shows.
        const std::size_t triangles =
            options.mode == RenderMode::wireframe ? 0 : s.draw.triangles.size();
        const std::size_t chunkCount =
            std::max<std::size_t>(1, (triangles + kTrianglesPerChunk - 1) / kTrianglesPerChunk);
        if (visibility && chunkCount > raster::SurfaceIds::kMaxChunks)
            throw Error("lines",
                        "too many triangles for a line drawing (at most " +
                            std::to_string(raster::SurfaceIds::kMaxChunks * kTrianglesPerChunk) +
                            ")");
        s.chunks.resize(chunkCount);
        tbb::parallel_for(std::size_t(0), chunkCount, [&](std::size_t c) {
            s.chunks[c].reset(grid.count());
            const std::size_t begin = c * kTrianglesPerChunk;
            raster::setupTriangles(s.draw, grid, begin,
                                   std::min(triangles, begin + kTrianglesPerChunk), s.chunks[c]);
        });
        tbb::parallel_for(0, grid.count(), [&](int tile) {
            raster::rasterTile(s.draw, s.chunks, grid, tile, frame, ids);
        });
        if (drawsLines) s.lines.draw(s.draw, ids, frame);
    });
    if (!drawsLines) {
        frame.visibleLines.clear();
        frame.hiddenLines.clear();
    }
    return frame;
}

Frame render(const Scene& scene, const RenderOptions& options) {
    Renderer renderer;
    return renderer.render(scene, options);
}

}  // namespace facet
