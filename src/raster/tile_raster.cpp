#include "raster/tile_raster.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>
#include <type_traits>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "raster/coverage.hpp"
#include "raster/interpolation.hpp"
#include "raster/multisample_raster.hpp"
#include "raster/span_lanes.hpp"
#include "raster/texel_lookup.hpp"
#include "raster/unorm8.hpp"
#include "shade/fragment.hpp"
#include "shade/light_fragments.hpp"

namespace facet::raster {
namespace {

// What a fragment's color comes from: nothing (depth and ids only), its record's face color
// (flat shading, lit at setup), or a shader of interpolated attributes.
struct DepthOnly {};
struct FaceColors {};
struct Nothing {};  // what other shaders keep where phong keeps its fragments

// Phong lights the depth-tested fragments of spans at least this wide together, in SIMD lanes
// (shade/light_fragments.hpp); narrower ones, most of a dense mesh's, are gathered across
// triangles (PhongQueue) and lit a full block at a time. Measured at 1080p (median frame, 2
// threads) from 3, 5, 8, 12, 16 and 1000 (every span gathered): a closed 1M-triangle sphere
// 43, 32, 31.5, 32, 31.5 and 31.4 ms; the reduced bunny (wider spans) 3.8, 3.9–4.6, 3.6–4.0,
// 4.1, 4.1–4.3 and 4.4–4.7.
constexpr std::int64_t kLitInLanesFrom = 8;
// Spans at least this wide of depth-only, flat and gouraud records are drawn whole in lanes
// (raster/span_lanes.hpp; gouraud's unless clipping cut the record). The reduced bunny's gouraud
// frame, when its partial vectors still went through buffers: 2.39, 2.36 and 2.44 ms from 2, 4
// and 8 (3.3 one pixel at a time); a 1.3M-triangle sphere's within 2% of before.
constexpr std::int64_t kSpanInLanesFrom = 4;
static_assert(shade::FragmentBlock::kCapacity >= std::size_t(TileGrid::kTileSize),
              "a span is at most a tile's row");

// Writes the colors a block lit (its r, g and b) to pixels[0 … count), opaque.
template <class Block>
void writeLit(std::uint8_t* const* pixels, const Block& block, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) {
        std::uint8_t* out = pixels[k];
        out[0] = toUnorm8(block.r[k]);
        out[1] = toUnorm8(block.g[k]);
        out[2] = toUnorm8(block.b[k]);
        out[3] = 255;
    }
}

// Phong's fragments of spans too narrow to light in lanes on their own (most of a dense mesh's),
// gathered across the tile's triangles, a block of one material at a time, and lit together
// (shade/light_fragments.hpp). Their colors are written in the order they were gathered and
// before any later color write to the tile (flush), so each pixel still ends with the color of
// the last fragment that passed there.
class PhongQueue {
  public:
    // For the tile whose top-left pixel is (x0, y0).
    PhongQueue(int x0, int y0) : x0_(x0), y0_(y0) {}

    // With kColors, `color` is the fragment's vertex color (shade::kNoVertexColor: none), its
    // ambient and diffuse; fragments with one and without are lit in blocks of their own. (A
    // constant: a frame without vertex colors pays nothing for them here.)
    template <bool kColors>
    [[gnu::always_inline]] void add(const shade::PhongShader& shader, std::uint32_t material,
                                    const glm::vec3& p, const glm::vec3& n, const glm::vec4& color,
                                    std::uint8_t* pixel, int x, int y) {
        const bool colored = kColors && color.a >= 0.0f;
        if (count_ == shade::PointBlock::kCapacity ||
            (count_ > 0 && (material != material_ || colored != colored_)))
            flush(shader);
        material_ = material;
        colored_ = colored;
        block_.px[count_] = p.x, block_.py[count_] = p.y, block_.pz[count_] = p.z;
        block_.nx[count_] = n.x, block_.ny[count_] = n.y, block_.nz[count_] = n.z;
        if constexpr (kColors)
            block_.cr[count_] = color.r, block_.cg[count_] = color.g, block_.cb[count_] = color.b;
        pixels_[count_++] = pixel;
        waiting_[y - y0_] |= std::uint64_t(1) << (x - x0_);
    }
    // Whether a pixel in row y from x = first to last waits for its color.
    bool waits(int y, int first, int last) const {
        const int from = first - x0_, count = last - first + 1;
        const std::uint64_t span =
            (count >= 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << count) - 1) << from;
        return (waiting_[y - y0_] & span) != 0;
    }
    void flush(const shade::PhongShader& shader) {
        if (count_ == 0) return;
        shade::lightPoints(*shader.lighting, shader.materials[material_], block_, count_, colored_);
        writeLit(pixels_, block_, count_);
        count_ = 0;
        std::fill(std::begin(waiting_), std::end(waiting_), 0);
    }

  private:
    shade::PointBlock block_;
    std::uint8_t* pixels_[shade::PointBlock::kCapacity];
    std::size_t count_ = 0;
    std::uint32_t material_ = 0;
    bool colored_ = false;
    int x0_, y0_;
    std::uint64_t waiting_[TileGrid::kTileSize] = {};  // per row of the tile, a bit per pixel
};
static_assert(TileGrid::kTileSize <= 64, "a tile's row in one word");

// Each of the pass's switches as a compile-time constant of the inner loop.
template <class Shader, bool kIds, bool kDepthTest, bool kDepthWrite>
struct Pixels {
    static constexpr bool kPhong = std::is_same_v<Shader, shade::PhongShader>;
    static constexpr bool kGouraud = std::is_same_v<Shader, shade::GouraudShader>;
    using Queue = std::conditional_t<kPhong, PhongQueue, Nothing>;

    // Every covered pixel of the triangle inside [x0, x1] × [y0, y1] is depth-tested and shaded
    // (phong's narrow spans into `queue`, their colors written when it is flushed).
    static void draw(const DrawData& draw, const SetupChunk& chunk, const SetupTriangle& t,
                     std::uint32_t record, const Shader& shader, int x0, int y0, int x1, int y1,
                     const RenderTarget& target, Queue& queue) {
        // The target's pointers in locals: a byte stored through one may alias anything, and
        // the compiler would fetch them again after every pixel.
        std::uint8_t* const rgbaBuffer = target.rgba;
        float* const depthBuffer = target.depth;
        std::uint32_t* const triangleIds = kIds ? target.ids->triangle.data() : nullptr;
        std::uint32_t* const recordIds = kIds ? target.ids->record.data() : nullptr;
        const std::size_t width = std::size_t(target.width);
        // Flat shading: one color for the whole record, converted once.
        std::uint8_t face[3] = {0, 0, 0};
        if constexpr (std::is_same_v<Shader, FaceColors>) {
            const glm::vec4& c = chunk.flatColors[std::size_t(&t - chunk.triangles.data())];
            face[0] = toUnorm8(c.r), face[1] = toUnorm8(c.g), face[2] = toUnorm8(c.b);
        }
        // Phong in lanes: the span's passing fragments, and the triangle's corners (read once
        // a span is wide enough: most records of a dense mesh never are).
        std::conditional_t<kPhong, shade::FragmentBlock, Nothing> block;
        std::uint8_t* litPixels[kPhong ? shade::FragmentBlock::kCapacity : 1];
        Texels texelsOf[kPhong ? shade::FragmentBlock::kCapacity : 1];
        shade::PhongCorners corners;
        bool haveCorners = false;
        // The other shaders' spans in lanes: what stays the same along the record.
        std::array<glm::vec4, 3> cornerColors;  // gouraud: the corners' lit colors
        bool haveColors = false;
        const std::uint32_t faceRgba = std::uint32_t(face[0]) | std::uint32_t(face[1]) << 8 |
                                       std::uint32_t(face[2]) << 16 | 0xFF000000u;  // in memory
        // What each pixel reads of the record, in locals: a depth or color stored could alias
        // the record (a float or a byte may be anything), and the compiler would read it again
        // for every pixel. A record clipping did not cut has its corners' own weights, so
        // gouraud mixes the corners' colors, read once, as GouraudShader::shade mixes them.
        const float originX = t.originX, originY = t.originY;
        const float l1dx = t.l1dx, l1dy = t.l1dy, l2dx = t.l2dx, l2dy = t.l2dy;
        const float z0 = t.z0, dz1 = t.dz1, dz2 = t.dz2;
        const float invW0 = t.invW[0], invW1 = t.invW[1], invW2 = t.invW[2];
        const bool cornersOwn = t.baryIndex < 0;
        // A textured record's texels multiply its colors (GL_MODULATE): its spans are never
        // drawn whole in lanes, and phong's always lit in lanes, for their texels to be applied.
        std::optional<TexelLookup> texels;
        if constexpr (!std::is_same_v<Shader, DepthOnly>)
            if (const DrawData::MaterialTexture* texture = draw.textureOf(t.source))
                texels.emplace(draw, chunk, t, *texture, draw.bottomRow);
        if constexpr (kGouraud)
            if (cornersOwn) cornerColors = cornerColorsOf(draw, t, shader), haveColors = true;
        // Draws span s whole in lanes.
        auto inLanes = [&](const Span& s, float dy, std::size_t row, float* depth,
                           std::uint8_t* rgba) {
            if constexpr (kGouraud) {
                if (!haveColors) cornerColors = cornerColorsOf(draw, t, shader), haveColors = true;
                gouraudSpan(t, cornerColors.data(), s.x, dy, s.first, s.last, kDepthTest,
                            kDepthWrite, depth, rgba);
            } else if constexpr (std::is_same_v<Shader, FaceColors>) {
                flatSpan(t, faceRgba, s.x, dy, s.first, s.last, kDepthTest, kDepthWrite, depth,
                         rgba);
            } else {
                depthSpan(t, s.x, dy, s.first, s.last, kDepthTest, kDepthWrite, depth,
                          kIds ? triangleIds + row : nullptr, kIds ? recordIds + row : nullptr,
                          t.source, record);
            }
        };

        // Inlined into the span loop: as a call, each record built a closure of some twenty
        // references on the stack and each span paid the call.
        forEachSpan(
            t, x0, y0, x1, y1, [&](const Span& s) __attribute__((always_inline)) {
                const std::size_t row = std::size_t(s.y) * width + s.x;
                std::uint8_t* rgba = &rgbaBuffer[row * 4];
                float* depth = &depthBuffer[row];
                const float dy = float(s.y) + 0.5f - originY;
                // Calls passed(l1, l2, out) for each of the span's pixels that passes the depth
                // test, once its depth and ids are written (l1, l2: its screen-space weights).
                auto forEachPassing = [&](auto&& passed) {
                    for (std::int64_t i = s.first; i <= s.last; ++i) {
                        const float dx = float(s.x + i) + 0.5f - originX;  // vertex 0 to center
                        // (screenWeights, from the locals)
                        const float l1 = l1dx * dx + l1dy * dy, l2 = l2dx * dx + l2dy * dy;
                        const float z = z0 + l1 * dz1 + l2 * dz2;  // linear on screen
                        if constexpr (kDepthTest)
                            if (!(z < depth[i])) continue;  // GL_LESS
                        if constexpr (kDepthWrite) depth[i] = z;
                        if constexpr (kIds) {
                            triangleIds[row + i] = t.source;
                            recordIds[row + i] = record;
                        }
                        passed(l1, l2, rgba + i * 4);
                    }
                };
                if constexpr (kPhong) {
                    if (s.last - s.first + 1 >= kLitInLanesFrom || texels) {
                        // The passing fragments gathered, then lit together.
                        std::size_t lit = 0;
                        forEachPassing([&](float l1, float l2, std::uint8_t* out) {
                            const glm::vec3 w =
                                perspectiveWeights(t, chunk, 1.0f - l1 - l2, l1, l2);
                            block.w0[lit] = w.x, block.w1[lit] = w.y, block.w2[lit] = w.z;
                            if (texels)
                                texelsOf[lit] = texels->at(s.x + int((out - rgba) / 4), s.y);
                            litPixels[lit++] = out;
                        });
                        if (lit == 0) return;
                        // Fragments gathered before these, at their pixels, come first.
                        if (queue.waits(s.y, int(s.x + s.first), int(s.x + s.last)))
                            queue.flush(shader);
                        if (!haveCorners) corners = cornersOf(draw, t, shader), haveCorners = true;
                        shade::lightFragments(*shader.lighting,
                                              shader.materials[shader.materialOf[t.source]],
                                              corners, block, lit);
                        if (texels)
                            for (std::size_t k = 0; k < lit; ++k) {
                                const glm::vec4 c = texels->apply(
                                    {block.r[k], block.g[k], block.b[k], 1.0f}, texelsOf[k]);
                                block.r[k] = c.r, block.g[k] = c.g, block.b[k] = c.b;
                            }
                        writeLit(litPixels, block, lit);
                        return;
                    }
                    const std::uint32_t material = shader.materialOf[t.source];
                    auto queued = [&]<bool kColors>() {
                        forEachPassing([&](float l1, float l2, std::uint8_t* out) {
                            glm::vec3 p, n;
                            glm::vec4 color = shade::kNoVertexColor;
                            const shade::Fragment f =
                                fragmentOf(draw, t, chunk, 1.0f - l1 - l2, l1, l2);
                            if constexpr (kColors)
                                shader.surfaceAt(f, p, n, color);
                            else
                                shader.surfaceAt(f, p, n);
                            const int x = s.x + int((out - rgba) / 4);
                            queue.template add<kColors>(shader, material, p, n, color, out, x, s.y);
                        });
                    };
                    if (shader.vertexColor)
                        queued.template operator()<true>();
                    else
                        queued.template operator()<false>();
                    return;
                }
                // (ids in lanes only with depth: a line drawing's visibility pass)
                if constexpr (!kPhong && (std::is_same_v<Shader, DepthOnly> || !kIds))
                    if (s.last - s.first + 1 >= kSpanInLanesFrom &&
                        (!kGouraud || t.baryIndex < 0) && !texels)
                        return inLanes(s, dy, row, depth, rgba);
                // Each pixel shaded as it passes.
                forEachPassing([&](float l1, float l2, std::uint8_t* out) {
                    if constexpr (std::is_same_v<Shader, FaceColors>) {
                        if (texels) {
                            const glm::vec4& c =
                                chunk.flatColors[std::size_t(&t - chunk.triangles.data())];
                            const glm::vec4 m =
                                texels->modulate(c, s.x + int((out - rgba) / 4), s.y);
                            out[0] = toUnorm8(m.r), out[1] = toUnorm8(m.g), out[2] = toUnorm8(m.b);
                            out[3] = 255;
                            return;
                        }
                        out[0] = face[0], out[1] = face[1], out[2] = face[2];
                        out[3] = 255;  // surfaces are opaque until blending is asked for
                    } else if constexpr (!std::is_same_v<Shader, DepthOnly>) {
                        glm::vec4 color;
                        const int x = s.x + int((out - rgba) / 4);
                        if (kGouraud && cornersOwn) {
                            // (perspectiveWeights and GouraudShader::shade, from the locals)
                            glm::vec3 w((1.0f - l1 - l2) * invW0, l1 * invW1, l2 * invW2);
                            w /= w.x + w.y + w.z;
                            color = w.x * cornerColors[0] + w.y * cornerColors[1] +
                                    w.z * cornerColors[2];
                            // (the texels' coordinates from the same weights)
                            if (texels) color = texels->apply(color, texels->at(x, s.y, w));
                        } else {
                            color =
                                shader.shade(fragmentOf(draw, t, chunk, 1.0f - l1 - l2, l1, l2));
                            if (texels) color = texels->modulate(color, x, s.y);
                        }
                        out[0] = toUnorm8(color.r);
                        out[1] = toUnorm8(color.g);
                        out[2] = toUnorm8(color.b);
                        out[3] = 255;
                    }
                });
            });
    }

    static std::array<glm::vec4, 3> cornerColorsOf(const DrawData& draw, const SetupTriangle& t,
                                                   const shade::GouraudShader& shader) {
        const glm::vec4* colors = t.backFacing ? shader.back : shader.front;
        const glm::uvec3 v = draw.triangles[t.source];
        return {colors[v.x], colors[v.y], colors[v.z]};
    }

    static shade::PhongCorners cornersOf(const DrawData& draw, const SetupTriangle& t,
                                         const shade::PhongShader& shader) {
        shade::PhongCorners corners;
        const glm::uvec3 v = draw.triangles[t.source];
        for (int k = 0; k < 3; ++k) {
            corners.position[k] = shader.eyePosition[v[k]];
            corners.normal[k] = shader.eyeNormal[v[k]];
        }
        corners.colored = shader.vertexColor && shader.vertexColor[v.x].a >= 0.0f;
        if (corners.colored)
            for (int k = 0; k < 3; ++k) corners.color[k] = glm::vec3(shader.vertexColor[v[k]]);
        corners.flip = t.backFacing && shader.twoSided;
        return corners;
    }
};

// Measured at 1.3M triangles (1080p, 2 threads): a shadow map's raster 18.6 ms with none asked
// for ahead, 16.3 with 4, 14 with 8.
constexpr std::size_t kRecordsAhead = 8;

template <class Shader, bool kIds, bool kDepthTest, bool kDepthWrite>
void rasterBins(const DrawData& draw, std::span<const SetupChunk> chunks, int tile,
                const Shader& shader, int x0, int y0, int x1, int y1, const RenderTarget& target) {
    using Draw = Pixels<Shader, kIds, kDepthTest, kDepthWrite>;
    typename Draw::Queue queue = [&] {
        if constexpr (Draw::kPhong)
            return PhongQueue(x0, y0);
        else
            return Nothing{};
    }();
    for (std::size_t c = 0; c < chunks.size(); ++c) {
        const SetupChunk& chunk = chunks[c];
        const std::vector<std::uint32_t>& bin = chunk.bins[tile];
        for (std::size_t i = 0; i < bin.size(); ++i) {
            // A dense mesh's records are a pixel or two each, scattered over the chunk: ask for
            // the ones a few ahead (both lines of a record).
            if (i + kRecordsAhead < bin.size()) {
                const SetupTriangle* ahead = &chunk.triangles[bin[i + kRecordsAhead]];
                __builtin_prefetch(ahead);
                __builtin_prefetch(reinterpret_cast<const char*>(ahead) + 64);
            }
            Draw::draw(draw, chunk, chunk.triangles[bin[i]], SurfaceIds::recordOf(c, bin[i]),
                       shader, x0, y0, x1, y1, target, queue);
        }
    }
    if constexpr (Draw::kPhong) queue.flush(shader);
}

// Turns the state's run-time switches into the template's constants.
template <class Shader>
void rasterWith(const DrawData& draw, std::span<const SetupChunk> chunks, int tile,
                const RasterState& state, const Shader& shader, int x0, int y0, int x1, int y1,
                const RenderTarget& target) {
    auto withDepth = [&]<bool kIds>() {
        if (state.depthTest && state.depthWrite)
            rasterBins<Shader, kIds, true, true>(draw, chunks, tile, shader, x0, y0, x1, y1,
                                                 target);
        else if (state.depthTest)
            rasterBins<Shader, kIds, true, false>(draw, chunks, tile, shader, x0, y0, x1, y1,
                                                  target);
        else if (state.depthWrite)
            rasterBins<Shader, kIds, false, true>(draw, chunks, tile, shader, x0, y0, x1, y1,
                                                  target);
        else
            rasterBins<Shader, kIds, false, false>(draw, chunks, tile, shader, x0, y0, x1, y1,
                                                   target);
    };
    if (target.ids)
        withDepth.template operator()<true>();
    else
        withDepth.template operator()<false>();
}

// Copies `bytes` (a multiple of 16) of `pattern` to `to`, 16-byte aligned, past the caches: no
// read of the lines first, and none of them evicting what other tiles draw in.
void streamRow(void* to, const void* pattern, std::size_t bytes) {
#ifdef __SSE2__
    auto* out = static_cast<__m128i*>(to);
    const auto* in = static_cast<const __m128i*>(pattern);
    for (std::size_t k = 0; k < bytes / 16; ++k) _mm_stream_si128(out + k, _mm_load_si128(in + k));
#else
    std::memcpy(to, pattern, bytes);
#endif
}

bool aligned16(const void* p) {
    return reinterpret_cast<std::uintptr_t>(p) % 16 == 0;
}

// `untouched`: no triangle reaches the tile, so that what is written now is the frame's, and is
// streamed (streamRow). Most of a small model's frame is such tiles: the 3.7k bunny at
// 1920x1080, 2 threads, against GL on llvmpipe side by side, gouraud 4.2 -> 2.5 ms a frame.
void clearTile(const RasterState& state, const RenderTarget& target, int x0, int y0, int x1, int y1,
               bool untouched) {
    const glm::vec4& bg = state.clearColor;
    const std::uint8_t clear[4] = {toUnorm8(bg.r), toUnorm8(bg.g), toUnorm8(bg.b), toUnorm8(bg.a)};
    // One row of the tile's clear color and depth, copied onto each row (a vector store at a
    // time).
    alignas(16) std::uint8_t pattern[TileGrid::kTileSize * 4];
    alignas(16) float farthest[TileGrid::kTileSize];
    for (int x = 0; x < TileGrid::kTileSize; ++x) std::memcpy(pattern + 4 * x, clear, 4);
    std::fill_n(farthest, TileGrid::kTileSize, 1.0f);
    const std::size_t count = std::size_t(x1 - x0 + 1);
    const bool stream = untouched && count * 4 % 16 == 0;
    for (int y = y0; y <= y1; ++y) {
        const std::size_t row = std::size_t(y) * target.width + x0;
        std::uint8_t* const rgba = target.rgba ? &target.rgba[row * 4] : nullptr;
        float* const depth = &target.depth[row];
        if (stream && aligned16(rgba) && aligned16(depth)) {
            if (rgba) streamRow(rgba, pattern, count * 4);
            streamRow(depth, farthest, count * 4);
        } else {
            if (rgba) std::memcpy(rgba, pattern, count * 4);
            std::memcpy(depth, farthest, count * 4);
        }
        if (target.ids) std::fill_n(&target.ids->triangle[row], count, SurfaceIds::kNoSurface);
    }
#ifdef __SSE2__
    if (stream) _mm_sfence();  // the streamed stores seen before the tile is handed on
#endif
}

}  // namespace

void rasterTile(const DrawData& draw, std::span<const SetupChunk> chunks, const TileGrid& grid,
                int tile, const RasterState& state, const RenderTarget& target) {
    const int x0 = (tile % grid.columns) * TileGrid::kTileSize;
    const int y0 = (tile / grid.columns) * TileGrid::kTileSize;
    const int x1 = std::min(x0 + TileGrid::kTileSize, grid.width) - 1;
    const int y1 = std::min(y0 + TileGrid::kTileSize, grid.height) - 1;
    if (state.clear)
        clearTile(state, target, x0, y0, x1, y1,
                  std::all_of(chunks.begin(), chunks.end(),
                              [&](const SetupChunk& c) { return c.bins[tile].empty(); }));

    const Shading shading = target.rgba ? state.shading : Shading::none;
    if (target.samples > 1 && shading != Shading::none)
        return rasterTileMultisampled(draw, chunks, tile, state, x0, y0, x1, y1, target);
    switch (shading) {
        case Shading::none:
            rasterWith(draw, chunks, tile, state, DepthOnly{}, x0, y0, x1, y1, target);
            break;
        case Shading::flat:
            rasterWith(draw, chunks, tile, state, FaceColors{}, x0, y0, x1, y1, target);
            break;
        case Shading::gouraud:
            rasterWith(draw, chunks, tile, state, gouraudShaderOf(draw), x0, y0, x1, y1, target);
            break;
        case Shading::phong:
            rasterWith(draw, chunks, tile, state, phongShaderOf(draw), x0, y0, x1, y1, target);
            break;
    }
}

}  // namespace facet::raster
