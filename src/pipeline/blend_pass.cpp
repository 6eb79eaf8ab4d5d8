#include "pipeline/blend_pass.hpp"

#include <algorithm>
#include <atomic>

#include <tbb/parallel_for.h>

#include "blend/blend_tile.hpp"
#include "pipeline/surface_pass.hpp"

namespace facet::pipeline {

std::size_t runBlendPass(const raster::DrawData& draw, const raster::RasterState& state,
                         AlphaChannel alpha, const raster::RenderTarget& target,
                         raster::LineLayer* lines, float lineWidth,
                         std::vector<raster::SetupChunk>& chunks, ABuffers& buffers) {
    if (draw.translucent.empty()) return 0;
    const raster::TileGrid grid = tileGridFor(target.width, target.height);
    raster::RasterState translucent = state;
    translucent.subset = raster::TriangleSubset::translucent;
    chunks.resize(chunkCountFor(draw.triangles.size()));
    setUpChunks(draw, 0, draw.triangles.size(), translucent, grid, {}, chunks);
    const blend::TileLines tileLines{lines && lines->drawn ? lines : nullptr,
                                     0.5f * lineWidth + 1.0f};
    std::atomic<std::size_t> merged{0};
    tbb::parallel_for(0, grid.count(), [&](int tile) {
        merged += blend::blendTile(draw, chunks, grid, tile, translucent, alpha, target, tileLines,
                                   buffers.local());
    });
    if (tileLines.layer) {  // every pixel taken
        std::fill(tileLines.layer->rows.begin(), tileLines.layer->rows.end(), 0);
        tileLines.layer->drawn = false;
    }
    return merged;
}

}  // namespace facet::pipeline
