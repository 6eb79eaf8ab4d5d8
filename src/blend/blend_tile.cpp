#include "blend/blend_tile.hpp"

#include <algorithm>
#include <optional>
#include <type_traits>

#include "raster/coverage.hpp"
#include "raster/interpolation.hpp"
#include "raster/texel_lookup.hpp"
#include "shade/fragment.hpp"

namespace facet::blend {
namespace {

// Flat shading's color: the record's, lit at setup.
struct FaceColor {};

// How far behind its own depth a fragment is taken to be when asked whether it lies over a line:
// as far as its plane's depth changes over the line's reach (a line drawn on a face covers
// pixels up to its half width plus half a pixel from the edge, where the face is nearer or
// farther than the edge by its slope), and a little more for rounding. As glPolygonOffset
// pushes faces behind the lines drawn on them.
float lineOffsetOf(const raster::SetupTriangle& t, float lineReach) {
    const float dzdx = t.dz1 * t.l1dx + t.dz2 * t.l2dx;
    const float dzdy = t.dz1 * t.l1dy + t.dz2 * t.l2dy;
    return lineReach * (std::abs(dzdx) + std::abs(dzdy)) + 0x1p-20f;
}

template <class Shader>
void gather(const raster::DrawData& draw, const std::vector<raster::SetupChunk>& chunks, int tile,
            const Shader& shader, int x0, int y0, int x1, int y1,
            const raster::RenderTarget& target, const TileLines& lines, ABuffer& fragments) {
    const int tileWidth = x1 - x0 + 1;
    for (const raster::SetupChunk& chunk : chunks)
        for (const std::uint32_t index : chunk.bins[tile]) {
            const raster::SetupTriangle& t = chunk.triangles[index];
            const float offset = lines.layer ? lineOffsetOf(t, lines.reach) : 0.0f;
            std::optional<raster::TexelLookup> texels;  // its texels multiply its colors
            if (const raster::DrawData::MaterialTexture* texture = draw.textureOf(t.source))
                texels.emplace(draw, chunk, t, *texture, draw.bottomRow);
            raster::forEachSpan(t, x0, y0, x1, y1, [&](const raster::Span& s) {
                const std::size_t at = std::size_t(s.y) * target.width + s.x;
                const float* depth = &target.depth[at];
                const float* lineDepth = lines.layer ? &lines.layer->depth[at] : nullptr;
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
                    if (texels) color = texels->modulate(color, s.x + int(i), s.y);
                    const bool overLine = !lineDepth || z + offset < lineDepth[i];
                    fragments.add(row + std::size_t(i), z, t.source, color, overLine);
                }
            });
        }
}

}  // namespace

std::size_t blendTile(const raster::DrawData& draw, const std::vector<raster::SetupChunk>& chunks,
                      const raster::TileGrid& grid, int tile, const raster::RasterState& state,
                      AlphaChannel alpha, const raster::RenderTarget& target,
                      const TileLines& lines, ABuffer& fragments) {
    const int x0 = (tile % grid.columns) * raster::TileGrid::kTileSize;
    const int y0 = (tile / grid.columns) * raster::TileGrid::kTileSize;
    const int x1 = std::min(x0 + raster::TileGrid::kTileSize, grid.width) - 1;
    const int y1 = std::min(y0 + raster::TileGrid::kTileSize, grid.height) - 1;
    const int tileWidth = x1 - x0 + 1;
    const bool triangles =
        std::any_of(chunks.begin(), chunks.end(),
                    [&](const raster::SetupChunk& c) { return !c.bins[tile].empty(); });
    if (!triangles && !(lines.layer && std::any_of(&lines.layer->rows[std::size_t(y0)],
                                                   &lines.layer->rows[std::size_t(y1)] + 1,
                                                   [](std::uint8_t r) { return r != 0; })))
        return 0;  // nothing translucent here, and no line
    fragments.begin(std::size_t(tileWidth) * (y1 - y0 + 1));
    switch (triangles ? state.shading : Shading::none) {
        case Shading::none:  // (only lines to composite)
            break;
        case Shading::flat:
            gather(draw, chunks, tile, FaceColor{}, x0, y0, x1, y1, target, lines, fragments);
            break;
        case Shading::gouraud:
            gather(draw, chunks, tile, raster::gouraudShaderOf(draw), x0, y0, x1, y1, target, lines,
                   fragments);
            break;
        case Shading::phong:
            gather(draw, chunks, tile, raster::phongShaderOf(draw), x0, y0, x1, y1, target, lines,
                   fragments);
            break;
    }
    std::size_t merged = 0;
    for (int y = y0; y <= y1; ++y) {
        const bool lined = lines.layer && lines.layer->rows[std::size_t(y)];
        if (!lined && !triangles) continue;
        for (int x = x0; x <= x1; ++x) {
            const std::size_t p = std::size_t(y - y0) * tileWidth + (x - x0);
            const std::size_t at = std::size_t(y) * target.width + x;
            const glm::vec4 line = lined ? lines.layer->take(at) : glm::vec4(0.0f);
            if (!fragments.composite(p, alpha, &target.rgba[at * 4], line)) continue;
            if (fragments.merged(p)) ++merged;
        }
    }
    return merged;
}

}  // namespace facet::blend
