#include "raster/multisample_raster.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "raster/fixed_point.hpp"
#include "raster/interpolation.hpp"
#include "raster/sample_pattern.hpp"
#include "raster/surface_ids.hpp"
#include "raster/unorm8.hpp"

namespace facet::raster {
namespace {

constexpr int kTileSize = TileGrid::kTileSize;

// The tile's buffers, in locals: a store through one of them may alias anything, and the
// compiler would fetch them again after every sample.
struct Buffers {
    std::uint8_t* sampleRgba;  // the tile's samples (RenderTarget::sampleRgba)
    float* sampleDepth;
    float* depth;                // at the centers, the image's
    std::uint32_t* triangleIds;  // null: no item buffer
    std::uint32_t* recordIds;
    std::size_t width;  // the image's
    int tileX, tileY;   // the tile's top-left pixel
    int samples;
    bool depthTest, depthWrite;
    // Where pixel (x, y)'s samples begin in the tile's.
    std::size_t samplesOf(int x, int y) const {
        return (std::size_t(y - tileY) * kTileSize + std::size_t(x - tileX)) * samples;
    }
};

Buffers buffersOf(const RenderTarget& target, const RasterState& state, int tile, int x0, int y0) {
    const std::size_t first = std::size_t(tile) * kTileSize * kTileSize * target.samples;
    return {target.sampleRgba + first * 4,
            target.sampleDepth + first,
            target.depth,
            target.ids ? target.ids->triangle.data() : nullptr,
            target.ids ? target.ids->record.data() : nullptr,
            std::size_t(target.width),
            x0,
            y0,
            target.samples,
            state.depthTest,
            state.depthWrite};
}

// The record's fragments in [x0, x1] × [y0, y1]: each pixel's samples (bit s for sample s, bit
// `samples` for its center) tested against the edges; the center's depth and ids written where
// it passes; the covered samples depth-tested, and those that pass given shadeAt(l1, l2), the
// color at the pixel's center (l1, l2: its screen-space weights there).
template <class ShadeAt>
void drawRecord(const SetupTriangle& t, std::uint32_t record, const SamplePattern& pattern, int x0,
                int y0, int x1, int y1, const Buffers& b, ShadeAt&& shadeAt) {
    const int minX = std::max(t.minX, x0), maxX = std::min(t.maxX, x1);
    const int minY = std::max(t.minY, y0), maxY = std::min(t.maxY, y1);
    if (minX > maxX || minY > maxY) return;
    const int n = b.samples;
    // Where the center and each sample lie from the pixel's top-left corner, in pixels.
    float offsetX[kMaxSamples + 1], offsetY[kMaxSamples + 1];
    std::int64_t fixedX[kMaxSamples + 1], fixedY[kMaxSamples + 1];
    for (int s = 0; s <= n; ++s) {
        fixedX[s] = s < n ? pattern.x[s] : kHalfPixel;
        fixedY[s] = s < n ? pattern.y[s] : kHalfPixel;
        offsetX[s] = float(fixedX[s]) / float(kSubpixelOne);  // exact: multiples of 1/16
        offsetY[s] = float(fixedY[s]) / float(kSubpixelOne);
    }
    std::int64_t step[3];
    for (int k = 0; k < 3; ++k) step[k] = std::int64_t(t.a[k]) * kSubpixelOne;
    for (int y = minY; y <= maxY; ++y) {
        // Each edge at the row's first pixel, for the center and every sample.
        std::int64_t e[3][kMaxSamples + 1];
        for (int k = 0; k < 3; ++k)
            for (int s = 0; s <= n; ++s)
                e[k][s] = t.c[k] + t.a[k] * (std::int64_t(minX) * kSubpixelOne + fixedX[s]) +
                          t.b[k] * (std::int64_t(y) * kSubpixelOne + fixedY[s]);
        for (int x = minX; x <= maxX; ++x) {
            const std::int64_t i = x - minX;
            std::uint32_t covered = 0;
            for (int s = 0; s <= n; ++s) {
                // (the sign bit of the three ORed: set when any edge is negative)
                const std::int64_t inside =
                    (e[0][s] + i * step[0]) | (e[1][s] + i * step[1]) | (e[2][s] + i * step[2]);
                covered |= std::uint32_t(inside >= 0) << s;
            }
            if (covered == 0) continue;
            const std::size_t pixel = std::size_t(y) * b.width + std::size_t(x);
            const std::size_t first = b.samplesOf(x, y);
            // The planes at a point (dx, dy) pixels from vertex 0: its weights and depth.
            auto weightsAt = [&](int s, float& l1, float& l2) {
                const float dx = float(x) + offsetX[s] - t.originX;
                const float dy = float(y) + offsetY[s] - t.originY;
                screenWeights(t, dx, dy, l1, l2);
            };
            auto passes = [&](float z, float& stored) {
                if (b.depthTest && !(z < stored)) return false;  // GL_LESS
                if (b.depthWrite) stored = z;
                return true;
            };
            float centerL1, centerL2;
            weightsAt(n, centerL1, centerL2);
            if (covered >> n & 1u) {
                const float z = t.z0 + centerL1 * t.dz1 + centerL2 * t.dz2;
                if (passes(z, b.depth[pixel]) && b.triangleIds) {
                    b.triangleIds[pixel] = t.source;
                    b.recordIds[pixel] = record;
                }
            }
            std::uint32_t passed = 0;
            for (std::uint32_t bits = covered & ((1u << n) - 1); bits != 0; bits &= bits - 1) {
                const int s = std::countr_zero(bits);
                float l1, l2;
                weightsAt(s, l1, l2);
                const float z = t.z0 + l1 * t.dz1 + l2 * t.dz2;
                if (passes(z, b.sampleDepth[first + s])) passed |= 1u << s;
            }
            if (passed == 0) continue;
            const std::array<std::uint8_t, 4> rgba = shadeAt(centerL1, centerL2);
            for (; passed != 0; passed &= passed - 1) {
                const int s = std::countr_zero(passed);
                std::memcpy(&b.sampleRgba[(first + s) * 4], rgba.data(), 4);
            }
        }
    }
}

std::array<std::uint8_t, 4> opaque(const glm::vec4& color) {
    return {toUnorm8(color.r), toUnorm8(color.g), toUnorm8(color.b), 255};
}

// Each record binned in the tile, in submission order, drawn with the color shadeOf(chunk,
// record) gives at a pair of weights.
template <class ShadeOf>
void drawBins(std::span<const SetupChunk> chunks, int tile, const SamplePattern& pattern, int x0,
              int y0, int x1, int y1, const Buffers& b, ShadeOf&& shadeOf) {
    for (std::size_t c = 0; c < chunks.size(); ++c) {
        const SetupChunk& chunk = chunks[c];
        for (const std::uint32_t index : chunk.bins[tile]) {
            const SetupTriangle& t = chunk.triangles[index];
            drawRecord(t, SurfaceIds::recordOf(c, index), pattern, x0, y0, x1, y1, b,
                       shadeOf(chunk, t));
        }
    }
}

// A shader of interpolated attributes, asked at a record's weights.
template <class Shader>
auto shadedBy(const DrawData& draw, const Shader& shader) {
    return [&draw, shader](const SetupChunk& chunk, const SetupTriangle& t) {
        return [&draw, &shader, &chunk, &t](float l1, float l2) {
            return opaque(shader.shade(fragmentOf(draw, t, chunk, 1.0f - l1 - l2, l1, l2)));
        };
    };
}

}  // namespace

void rasterTileMultisampled(const DrawData& draw, std::span<const SetupChunk> chunks, int tile,
                            const RasterState& state, int x0, int y0, int x1, int y1,
                            const RenderTarget& target) {
    // A tile's samples are made when a triangle first reaches it: most of a small model's image
    // is background, whose pixels are the tiles' clear color and are never resolved.
    if (state.clear) target.sampledTiles[tile] = 0;
    if (std::all_of(chunks.begin(), chunks.end(),
                    [&](const SetupChunk& c) { return c.bins[tile].empty(); }))
        return;
    const SamplePattern pattern = samplePattern(target.samples);
    const Buffers b = buffersOf(target, state, tile, x0, y0);
    if (!target.sampledTiles[tile]) {
        // Each pixel's color and depth as it is, in all its samples.
        const int n = b.samples;
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const std::size_t pixel = std::size_t(y) * b.width + std::size_t(x);
                const std::size_t first = b.samplesOf(x, y);
                for (int s = 0; s < n; ++s)
                    std::memcpy(&b.sampleRgba[(first + s) * 4], &target.rgba[pixel * 4], 4);
                std::fill_n(&b.sampleDepth[first], n, target.depth[pixel]);
            }
        target.sampledTiles[tile] = 1;
    }
    switch (state.shading) {
        case Shading::none:
            break;  // a depth-only pass has no samples: rasterTile draws it
        case Shading::flat:
            drawBins(chunks, tile, pattern, x0, y0, x1, y1, b,
                     [&](const SetupChunk& chunk, const SetupTriangle& t) {
                         const auto face =
                             opaque(chunk.flatColors[std::size_t(&t - chunk.triangles.data())]);
                         return [face](float, float) { return face; };
                     });
            break;
        case Shading::gouraud:
            drawBins(chunks, tile, pattern, x0, y0, x1, y1, b,
                     shadedBy(draw, gouraudShaderOf(draw)));
            break;
        case Shading::phong:
            drawBins(chunks, tile, pattern, x0, y0, x1, y1, b, shadedBy(draw, phongShaderOf(draw)));
            break;
    }
}

namespace {

// Pixels [x0, x1] of row y: the mean of each one's n samples, rounded to nearest (as the
// resolve's float average is stored). n a constant, so that the sums unroll.
template <int n>
void resolveRow(const std::uint8_t* samples, std::uint8_t* rgba, int count) {
    for (int x = 0; x < count; ++x, samples += 4 * n, rgba += 4) {
        std::uint32_t sum[4] = {0, 0, 0, 0};
        for (int s = 0; s < n; ++s)
            for (int k = 0; k < 4; ++k) sum[k] += samples[4 * s + k];
        for (int k = 0; k < 4; ++k) rgba[k] = std::uint8_t((sum[k] + n / 2) / n);
    }
}

}  // namespace

void resolveSamples(const RenderTarget& target) {
    const int columns = (target.width + kTileSize - 1) / kTileSize;
    const int rows = (target.height + kTileSize - 1) / kTileSize;
    const int n = target.samples;
    auto resolve = n == 2   ? resolveRow<2>
                   : n == 4 ? resolveRow<4>
                   : n == 8 ? resolveRow<8>
                            : resolveRow<16>;
    tbb::parallel_for(0, columns * rows, [&](int tile) {
        if (!target.sampledTiles[tile]) return;  // its pixels are what the tile cleared to
        const int x0 = (tile % columns) * kTileSize, y0 = (tile / columns) * kTileSize;
        const int x1 = std::min(x0 + kTileSize, target.width) - 1;
        const int y1 = std::min(y0 + kTileSize, target.height) - 1;
        RasterState any;
        const Buffers b = buffersOf(target, any, tile, x0, y0);
        for (int y = y0; y <= y1; ++y)
            resolve(&b.sampleRgba[b.samplesOf(x0, y) * 4],
                    &target.rgba[(std::size_t(y) * b.width + x0) * 4], x1 - x0 + 1);
    });
}

}  // namespace facet::raster
