#include "raster/tile_raster.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "raster/coverage.hpp"
#include "shade/fragment.hpp"

namespace facet::raster {
namespace {

// Float to 8-bit unorm as llvmpipe converts it: scale by 255, round half to even.
std::uint8_t toUnorm8(float c) {
    return std::uint8_t(std::lrint(std::clamp(c, 0.0f, 1.0f) * 255.0f));
}

// Fills depth (and ids) only: the surfaces of a line drawing are not seen.
struct NoColor {
    const DrawData& draw;
    const SetupChunk& chunk;
};

// Every covered pixel of the triangle inside [x0, x1] × [y0, y1] is depth-tested and shaded.
template <class Shader, bool kIds>
void rasterTriangle(const SetupTriangle& t, std::uint32_t record, const Shader& shader, int x0,
                    int y0, int x1, int y1, Frame& frame, SurfaceIds* ids) {
    forEachSpan(t, x0, y0, x1, y1, [&](const Span& s) {
        const std::size_t row = std::size_t(s.y) * frame.width + s.x;
        std::uint8_t* rgba = &frame.rgba[row * 4];
        float* depth = &frame.depth[row];
        const float dy = float(s.y) + 0.5f - t.originY;
        for (std::int64_t i = s.first; i <= s.last; ++i) {
            const float dx = float(s.x + i) + 0.5f - t.originX;  // from vertex 0 to the center
            const float l1 = t.l1dx * dx + t.l1dy * dy;
            const float l2 = t.l2dx * dx + t.l2dy * dy;
            const float z = t.z0 + l1 * t.dz1 + l2 * t.dz2;  // window z is linear on screen
            if (!(z < depth[i])) continue;                   // GL_LESS
            depth[i] = z;
            if constexpr (kIds) {
                ids->triangle[row + i] = t.source;
                ids->record[row + i] = record;
            }
            if constexpr (!std::is_same_v<Shader, NoColor>) {
                const glm::vec4 color = shader.shade(t, 1.0f - l1 - l2, l1, l2);
                std::uint8_t* out = rgba + i * 4;
                out[0] = toUnorm8(color.r);
                out[1] = toUnorm8(color.g);
                out[2] = toUnorm8(color.b);
                out[3] = 255;  // surfaces are opaque until blending is asked for
            }
        }
    });
}

template <class Shader>
void rasterBins(const DrawData& draw, const std::vector<SetupChunk>& chunks, int tile, int x0,
                int y0, int x1, int y1, Frame& frame, SurfaceIds* ids) {
    for (std::size_t c = 0; c < chunks.size(); ++c) {
        const SetupChunk& chunk = chunks[c];
        const Shader shader{draw, chunk};
        for (std::uint32_t index : chunk.bins[tile]) {
            const std::uint32_t record = SurfaceIds::recordOf(c, index);
            if (ids)
                rasterTriangle<Shader, true>(chunk.triangles[index], record, shader, x0, y0, x1, y1,
                                             frame, ids);
            else
                rasterTriangle<Shader, false>(chunk.triangles[index], record, shader, x0, y0, x1,
                                              y1, frame, ids);
        }
    }
}

}  // namespace

void rasterTile(const DrawData& draw, const std::vector<SetupChunk>& chunks, const TileGrid& grid,
                int tile, Frame& frame, SurfaceIds* ids) {
    const int x0 = (tile % grid.columns) * TileGrid::kTileSize;
    const int y0 = (tile / grid.columns) * TileGrid::kTileSize;
    const int x1 = std::min(x0 + TileGrid::kTileSize, grid.width) - 1;
    const int y1 = std::min(y0 + TileGrid::kTileSize, grid.height) - 1;

    const glm::vec4& bg = draw.options.background;
    const std::uint8_t clear[4] = {toUnorm8(bg.r), toUnorm8(bg.g), toUnorm8(bg.b), toUnorm8(bg.a)};
    for (int y = y0; y <= y1; ++y) {
        std::uint8_t* row = &frame.rgba[(std::size_t(y) * frame.width + x0) * 4];
        for (int x = 0; x <= x1 - x0; ++x) std::copy(clear, clear + 4, row + 4 * x);
        std::fill_n(&frame.depth[std::size_t(y) * frame.width + x0], x1 - x0 + 1, 1.0f);
        if (ids)
            std::fill_n(&ids->triangle[std::size_t(y) * frame.width + x0], x1 - x0 + 1,
                        SurfaceIds::kNoSurface);
    }

    switch (draw.options.mode) {
        case RenderMode::wireframe:  // every edge is drawn: no surface to test against
            break;
        case RenderMode::hiddenLine:
        case RenderMode::outline:
            rasterBins<NoColor>(draw, chunks, tile, x0, y0, x1, y1, frame, ids);
            break;
        case RenderMode::flat:
            rasterBins<shade::FlatShader>(draw, chunks, tile, x0, y0, x1, y1, frame, ids);
            break;
        case RenderMode::gouraud:
            rasterBins<shade::GouraudShader>(draw, chunks, tile, x0, y0, x1, y1, frame, ids);
            break;
        case RenderMode::phong:
            rasterBins<shade::PhongShader>(draw, chunks, tile, x0, y0, x1, y1, frame, ids);
            break;
    }
}

}  // namespace facet::raster
