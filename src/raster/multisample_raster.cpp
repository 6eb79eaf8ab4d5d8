#include "raster/multisample_raster.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <optional>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "raster/coverage.hpp"
#include "raster/fixed_point.hpp"
#include "raster/interpolation.hpp"
#include "raster/sample_pattern.hpp"
#include "raster/surface_ids.hpp"
#include "raster/texel_lookup.hpp"
#include "raster/unorm8.hpp"
#include "shade/light_fragments.hpp"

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
    std::uint64_t* sampled;    // the tile's rows of RenderTarget::sampledPixels
    const std::uint8_t* rgba;  // the image's
    std::size_t width;
    int tileX, tileY;  // the tile's top-left pixel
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
            target.sampledPixels + std::size_t(tile) * kTileSize,
            target.rgba,
            std::size_t(target.width),
            x0,
            y0,
            target.samples,
            state.depthTest,
            state.depthWrite};
}

// Writes `rgba` to the samples of `passed` (bit s: sample s) from sample `first` on.
void writeSamples(const Buffers& b, std::size_t first, std::uint32_t passed,
                  const std::array<std::uint8_t, 4>& rgba) {
    for (; passed != 0; passed &= passed - 1)
        std::memcpy(&b.sampleRgba[(first + std::countr_zero(passed)) * 4], rgba.data(), 4);
}

// The record's fragments in [x0, x1] × [y0, y1]: each pixel's samples (bit s for sample s, bit
// `samples` for its center) tested against the edges; the center's depth and ids written where
// it passes; the covered samples depth-tested, and those that pass handed to shaded(l1, l2,
// first, passed, x, y) for the color at the pixel's center (l1, l2: its screen-space weights
// there; first: where its samples begin; passed: a bit each; x, y: the pixel).
template <class Shaded>
void drawRecord(const SetupTriangle& t, std::uint32_t record, const SamplePattern& pattern, int x0,
                int y0, int x1, int y1, const Buffers& b, Shaded&& shaded) {
    const int minX = std::max(t.minX, x0), maxX = std::min(t.maxX, x1);
    const int minY = std::max(t.minY, y0), maxY = std::min(t.maxY, y1);
    if (minX > maxX || minY > maxY) return;
    const int n = b.samples;
    const std::uint32_t all = (2u << n) - 1;  // every sample and the center
    // Where the center (n) and each sample lie from the pixel's top-left corner, and the depth
    // plane's change from the center to each sample.
    std::int64_t fixedX[kMaxSamples + 1], fixedY[kMaxSamples + 1];
    float dz[kMaxSamples];
    const float dzdx = t.l1dx * t.dz1 + t.l2dx * t.dz2, dzdy = t.l1dy * t.dz1 + t.l2dy * t.dz2;
    for (int s = 0; s <= n; ++s) {
        fixedX[s] = s < n ? pattern.x[s] : kHalfPixel;
        fixedY[s] = s < n ? pattern.y[s] : kHalfPixel;
        if (s < n)  // (the offsets are multiples of 1/16 pixel: exact in float)
            dz[s] = float(fixedX[s] - kHalfPixel) / float(kSubpixelOne) * dzdx +
                    float(fixedY[s] - kHalfPixel) / float(kSubpixelOne) * dzdy;
    }
    // Pixel x of row y, its covered points given.
    auto drawPixel = [&](int x, int y, std::uint32_t covered) {
        const std::size_t pixel = std::size_t(y) * b.width + std::size_t(x);
        const std::size_t first = b.samplesOf(x, y);
        std::uint64_t& sampled = b.sampled[y - b.tileY];
        const std::uint64_t bit = std::uint64_t(1) << (x - b.tileX);
        if (!(sampled & bit)) {
            // The pixel's samples made: its color and depth as they are, in each.
            std::uint32_t color;  // (in a local: a store of the samples may alias rgba)
            std::memcpy(&color, &b.rgba[pixel * 4], 4);
            const float depth = b.depth[pixel];
            for (int s = 0; s < n; ++s) {
                std::memcpy(&b.sampleRgba[(first + s) * 4], &color, 4);
                b.sampleDepth[first + s] = depth;
            }
            sampled |= bit;
        }
        auto passes = [&](float z, float& stored) {
            if (b.depthTest && !(z < stored)) return false;  // GL_LESS
            if (b.depthWrite) stored = z;
            return true;
        };
        // (screenWeights at the center, as the single-sample rasterizer takes them)
        float l1, l2;
        screenWeights(t, float(x) + 0.5f - t.originX, float(y) + 0.5f - t.originY, l1, l2);
        const float z = t.z0 + l1 * t.dz1 + l2 * t.dz2;
        if ((covered >> n & 1u) && passes(z, b.depth[pixel]) && b.triangleIds) {
            b.triangleIds[pixel] = t.source;
            b.recordIds[pixel] = record;
        }
        std::uint32_t passed = 0;
        for (std::uint32_t bits = covered & (all >> 1); bits != 0; bits &= bits - 1) {
            const int s = std::countr_zero(bits);
            if (passes(z + dz[s], b.sampleDepth[first + s])) passed |= 1u << s;
        }
        if (passed != 0) shaded(l1, l2, first, passed, x, y);
    };
    const std::int64_t count = maxX - minX + 1;
    for (int y = minY; y <= maxY; ++y) {
        // Each point's run of covered pixels along the row, solved (a narrow box's points are
        // tested one by one instead: cheaper than the solve's divisions).
        std::int64_t first[kMaxSamples + 1], last[kMaxSamples + 1];
        std::int64_t anyFirst = count, anyLast = -1, allFirst = 0, allLast = count - 1;
        for (int s = 0; s <= n; ++s) {
            const std::int64_t sampleX = std::int64_t(minX) * kSubpixelOne + fixedX[s];
            const std::int64_t sampleY = std::int64_t(y) * kSubpixelOne + fixedY[s];
            first[s] = 0, last[s] = count - 1;
            if (count < kScanBelow) {
                std::int64_t i = 0;
                auto inside = [&](std::int64_t i) {
                    std::int64_t e = 0;
                    for (int k = 0; k < 3; ++k)
                        e |= t.c[k] + t.a[k] * (sampleX + i * kSubpixelOne) + t.b[k] * sampleY;
                    return e >= 0;  // (the sign bit of the three ORed: any edge negative)
                };
                while (i < count && !inside(i)) ++i;
                first[s] = i;
                while (i < count && inside(i)) ++i;
                last[s] = i - 1;  // the covered points of a convex shape's row are a run
            } else {
                solveRun(t, sampleX, sampleY, first[s], last[s]);
            }
            if (first[s] > last[s]) {
                allLast = -1;
                continue;
            }
            anyFirst = std::min(anyFirst, first[s]), anyLast = std::max(anyLast, last[s]);
            allFirst = std::max(allFirst, first[s]), allLast = std::min(allLast, last[s]);
        }
        for (std::int64_t i = anyFirst; i <= anyLast; ++i) {
            std::uint32_t covered = all;  // inside every point's run: an inner pixel
            if (i < allFirst || i > allLast) {
                covered = 0;
                for (int s = 0; s <= n; ++s)
                    covered |= std::uint32_t(first[s] <= i && i <= last[s]) << s;
            }
            drawPixel(minX + int(i), y, covered);
        }
    }
}

std::array<std::uint8_t, 4> opaque(const glm::vec4& color) {
    return {toUnorm8(color.r), toUnorm8(color.g), toUnorm8(color.b), 255};
}

// Each record binned in the tile, in submission order, its fragments handed to what
// shadeOf(chunk, record, texels) gives (drawRecord's `shaded`; texels: the record's
// TexelLookup, or null when it is untextured).
template <class ShadeOf>
void drawBins(const DrawData& draw, std::span<const SetupChunk> chunks, int tile,
              const SamplePattern& pattern, int x0, int y0, int x1, int y1, const Buffers& b,
              ShadeOf&& shadeOf) {
    for (std::size_t c = 0; c < chunks.size(); ++c) {
        const SetupChunk& chunk = chunks[c];
        for (const std::uint32_t index : chunk.bins[tile]) {
            const SetupTriangle& t = chunk.triangles[index];
            std::optional<TexelLookup> texels;
            if (const DrawData::MaterialTexture* texture = draw.textureOf(t.source))
                texels.emplace(draw, chunk, t, *texture, draw.bottomRow);
            drawRecord(t, SurfaceIds::recordOf(c, index), pattern, x0, y0, x1, y1, b,
                       shadeOf(chunk, t, texels ? &*texels : nullptr));
        }
    }
}

// Phong's fragments gathered across the tile's records, a block of one material at a time, and
// lit together in SIMD lanes (shade/light_fragments.hpp). Every phong color of the tile goes
// through here, written in the order the fragments came: each sample ends with the color of
// the last fragment that passed there.
class PhongSamples {
  public:
    PhongSamples(const shade::PhongShader& shader, const DrawData& draw, const Buffers& b)
        : shader_(shader),
          emissive_(draw.materialTextures.empty() ? nullptr : draw.materialTextures.data()),
          b_(b) {}

    // `color`: as PhongQueue's (tile_raster.cpp); `texels` are applied to the lit color
    // (applyTexels).
    void add(std::uint32_t material, const glm::vec3& p, const glm::vec3& n, const glm::vec4& color,
             const Texels& texels, std::size_t first, std::uint32_t passed) {
        const bool colored = color.a >= 0.0f;
        if (count_ == shade::PointBlock::kCapacity ||
            (count_ > 0 && (material != material_ || colored != colored_)))
            flush();
        material_ = material;
        colored_ = colored;
        block_.px[count_] = p.x, block_.py[count_] = p.y, block_.pz[count_] = p.z;
        block_.nx[count_] = n.x, block_.ny[count_] = n.y, block_.nz[count_] = n.z;
        block_.cr[count_] = color.r, block_.cg[count_] = color.g, block_.cb[count_] = color.b;
        texels_[count_] = texels;
        first_[count_] = first;
        passed_[count_++] = passed;
    }
    void flush() {
        if (count_ == 0) return;
        shade::lightPoints(*shader_.lighting, shader_.materials[material_], block_, count_,
                           colored_);
        // (a block is of one material: one emission, one emissive image or none)
        const glm::vec3 emission = shader_.materials[material_].emission;
        const bool emissive = emissive_ && emissive_[material_].emission;
        for (std::size_t k = 0; k < count_; ++k) {
            const glm::vec4 c = applyTexels({block_.r[k], block_.g[k], block_.b[k], 1.0f},
                                            texels_[k], emission, emissive);
            writeSamples(b_, first_[k], passed_[k], opaque(c));
        }
        count_ = 0;
    }

  private:
    const shade::PhongShader& shader_;
    const DrawData::MaterialTexture* emissive_;  // per material, or null
    const Buffers& b_;
    shade::PointBlock block_;
    Texels texels_[shade::PointBlock::kCapacity];
    std::size_t first_[shade::PointBlock::kCapacity];
    std::uint32_t passed_[shade::PointBlock::kCapacity];
    std::size_t count_ = 0;
    std::uint32_t material_ = 0;
    bool colored_ = false;
};

}  // namespace

void rasterTileMultisampled(const DrawData& draw, std::span<const SetupChunk> chunks, int tile,
                            const RasterState& state, int x0, int y0, int x1, int y1,
                            const RenderTarget& target) {
    // A pixel's samples are made when a triangle first reaches it: most of a small model's
    // image is background, whose pixels keep the color the tile cleared them to.
    if (state.clear)
        std::fill_n(target.sampledPixels + std::size_t(tile) * kTileSize, kTileSize, 0);
    const SamplePattern pattern = samplePattern(target.samples);
    const Buffers b = buffersOf(target, state, tile, x0, y0);
    switch (state.shading) {
        case Shading::none:
            break;  // a depth-only pass has no samples: rasterTile draws it
        case Shading::flat:
            drawBins(draw, chunks, tile, pattern, x0, y0, x1, y1, b,
                     [&](const SetupChunk& chunk, const SetupTriangle& t, TexelLookup* texels) {
                         const glm::vec4 color =
                             chunk.flatColors[std::size_t(&t - chunk.triangles.data())];
                         const auto face = opaque(color);
                         return [&b, face, color, texels](float, float, std::size_t first,
                                                          std::uint32_t passed, int x, int y) {
                             writeSamples(b, first, passed,
                                          texels ? opaque(texels->modulate(color, x, y)) : face);
                         };
                     });
            break;
        case Shading::gouraud: {
            const shade::GouraudShader shader = gouraudShaderOf(draw);
            drawBins(draw, chunks, tile, pattern, x0, y0, x1, y1, b,
                     [&](const SetupChunk& chunk, const SetupTriangle& t, TexelLookup* texels) {
                         return [&, texels](float l1, float l2, std::size_t first,
                                            std::uint32_t passed, int x, int y) {
                             const float l0 = 1.0f - l1 - l2;
                             glm::vec4 c = shader.shade(fragmentOf(draw, t, chunk, l0, l1, l2));
                             if (texels) c = texels->modulate(c, x, y);
                             writeSamples(b, first, passed, opaque(c));
                         };
                     });
            break;
        }
        case Shading::phong: {
            const shade::PhongShader shader = phongShaderOf(draw);
            PhongSamples queue(shader, draw, b);
            drawBins(draw, chunks, tile, pattern, x0, y0, x1, y1, b,
                     [&](const SetupChunk& chunk, const SetupTriangle& t, TexelLookup* texels) {
                         return [&, texels](float l1, float l2, std::size_t first,
                                            std::uint32_t passed, int x, int y) {
                             const float l0 = 1.0f - l1 - l2;
                             glm::vec3 p, n;
                             glm::vec4 color;
                             shader.surfaceAt(fragmentOf(draw, t, chunk, l0, l1, l2), p, n, color);
                             queue.add(shader.materialOf[t.source], p, n, color,
                                       texels ? texels->at(x, y) : kWhiteTexels, first, passed);
                         };
                     });
            queue.flush();
            break;
        }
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
        const int x0 = (tile % columns) * kTileSize, y0 = (tile / columns) * kTileSize;
        const int y1 = std::min(y0 + kTileSize, target.height) - 1;
        const Buffers b = buffersOf(target, RasterState(), tile, x0, y0);
        for (int y = y0; y <= y1; ++y)
            for (std::uint64_t bits = b.sampled[y - y0]; bits != 0;) {
                // a run of sampled pixels at a time
                const int from = std::countr_zero(bits);
                const int count = std::countr_one(bits >> from);
                resolve(&b.sampleRgba[b.samplesOf(x0 + from, y) * 4],
                        &target.rgba[(std::size_t(y) * b.width + x0 + from) * 4], count);
                bits = from + count >= 64 ? 0 : bits >> (from + count) << (from + count);
            }
    });
}

}  // namespace facet::raster
