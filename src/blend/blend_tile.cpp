#include "blend/blend_tile.hpp"

#include <algorithm>
#include <type_traits>

#include "raster/coverage.hpp"
#include "raster/interpolation.hpp"
#include "shade/fragment.hpp"

namespace facet::blend {
namespace {

// Flat shading's color: the record's, lit at setup.
struct FaceColor {};

template <class Shader>
void gather(const raster::DrawData& draw, const std::vector<raster::SetupChunk>& chunks, int tile,
            const Shader& shader, int x0, int y0, int x1, int y1,
            const raster::RenderTarget& target, ABuffer& fragments) {
    const int tileWidth = x1 - x0 + 1;
    for (const raster::SetupChunk& chunk : chunks)
        for (const std::uint32_t index : chunk.bins[tile]) {
            const raster::SetupTriangle& t = chunk.triangles[index];
            raster::forEachSpan(t, x0, y0, x1, y1, [&](const raster::Span& s) {
                const float* depth = &target.depth[std::size_t(s.y) * target.width + s.x];
                const std::size_t row = std::size_t(s.y - y0) * tileWidth + (s.x - x0);
                const float dy = float(s.y) + 0.5f - t.originY;
                for (std::int64_t i = s.first; i <= s.last; ++i) {
                    // As the tile rasterizer computes a fragment's weights and depth.
                    const float dx = float(s.x + i) + 0.5f - t.originX;
                    float l1, l2;
                    raster::screenWeights(t, dx, dy, l1, l2);
                    const float z = t.z0 + l1 * t.dz1 + l2 * t.dz2;
                    if (!(z < depth[i])) continue;  // GL_LESS against the opaque surfaces
                    glm::vec4 color;
                    if constexpr (std::is_same_v<Shader, FaceColor>) {
                        color = chunk.flatColors[index];
                    } else {
                        color = shader.shade(
                            raster::fragmentOf(draw, t, chunk, 1.0f - l1 - l2, l1, l2));
                    }
                    fragments.add(row + std::size_t(i), z, t.source, color);
                }
            });
        }
}

}  // namespace

std::size_t blendTile(const raster::DrawData& draw, const std::vector<raster::SetupChunk>& chunks,
                      const raster::TileGrid& grid, int tile, const raster::RasterState& state,
                      AlphaChannel alpha, const raster::RenderTarget& target, ABuffer& fragments) {
    const int x0 = (tile % grid.columns) * raster::TileGrid::kTileSize;
    const int y0 = (tile / grid.columns) * raster::TileGrid::kTileSize;
    const int x1 = std::min(x0 + raster::TileGrid::kTileSize, grid.width) - 1;
    const int y1 = std::min(y0 + raster::TileGrid::kTileSize, grid.height) - 1;
    const int tileWidth = x1 - x0 + 1;
    if (std::all_of(chunks.begin(), chunks.end(),
                    [&](const raster::SetupChunk& c) { return c.bins[tile].empty(); }))
        return 0;  // no translucent triangle here
    fragments.begin(std::size_t(tileWidth) * (y1 - y0 + 1));
    switch (state.shading) {
        case Shading::none:
            return 0;
        case Shading::flat:
            gather(draw, chunks, tile, FaceColor{}, x0, y0, x1, y1, target, fragments);
            break;
        case Shading::gouraud:
            gather(draw, chunks, tile, raster::gouraudShaderOf(draw), x0, y0, x1, y1, target,
                   fragments);
            break;
        case Shading::phong:
            gather(draw, chunks, tile, raster::phongShaderOf(draw), x0, y0, x1, y1, target,
                   fragments);
            break;
    }
    std::size_t merged = 0;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const std::size_t p = std::size_t(y - y0) * tileWidth + (x - x0);
            if (!fragments.composite(p, alpha,
                                     &target.rgba[(std::size_t(y) * target.width + x) * 4]))
                continue;
            if (fragments.merged(p)) ++merged;
        }
    return merged;
}

}  // namespace facet::blend
