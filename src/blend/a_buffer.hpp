// The translucent fragments of one tile, per pixel (an A-buffer, Carpenter 1984, with a bound):
// each pixel keeps its kBlendLayers nearest fragments exactly and merges any farther ones into
// one layer behind them. Composited back to front over what the opaque surfaces left, by the
// lecture's C = Cs·As + Cd·(1 − As). Fragments come in submission order (one thread draws a
// tile), and equal depths are ordered by it, so the result depends on nothing else.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <facet/render.hpp>

namespace facet::blend {

class ABuffer {
  public:
    // Empties it for a tile of `pixels` pixels.
    void begin(std::size_t pixels);

    // A fragment of pixel p (in the tile) at window depth z, of triangle `order` (its place in
    // submission), of straight color rgba; `overLine`: in front of the pixel's lines, if any.
    void add(std::size_t p, float z, std::uint32_t order, glm::vec4 rgba, bool overLine) {
        const std::uint32_t n = count_[p] & kCount;
        if (n < kBlendLayers) {
            layers_[p * kBlendLayers + n] = {z, order, rgba};
            count_[p] += 1 | (overLine ? overLineBit(n) : 0);
            return;
        }
        keepNearest(p, {z, order, rgba}, overLine);
    }

    // Composites pixel p's fragments over `rgba8` (the opaque surface's or background's color),
    // writing the result back; with `line` (the pixel's lines, premultiplied, raster::LineLayer),
    // the lines go in front of the fragments behind them and under the first that is over them
    // (and in front of any merged tail). False when there is nothing to composite.
    bool composite(std::size_t p, AlphaChannel alpha, std::uint8_t* rgba8,
                   const glm::vec4& line = glm::vec4(0.0f));

    bool merged(std::size_t p) const { return (count_[p] & kMerged) != 0; }

  private:
    struct Layer {
        float z;
        std::uint32_t order;
        glm::vec4 rgba;
    };
    // What the fragments behind the kept ones leave, merged without their order: their
    // alpha-weighted mean color, and the light they let through. Summed in fixed point, so that
    // the sums do not depend on the order the fragments came in (the set merged does not).
    struct Tail {
        std::int64_t weighted[3] = {0, 0, 0};  // Σ As·Cs
        std::int64_t alpha = 0;                // Σ As
        std::int64_t squared = 0;              // Σ As·As (the gl alpha channel's)
        std::int64_t logThrough = 0;           // Σ log2(1 − As), of those with As < 1
        std::uint32_t opaque = 0;              // how many have As = 1 (and let nothing through)
    };
    // Whether a is composited before b: farther, or as far and submitted first.
    static bool behind(const Layer& a, const Layer& b) {
        return a.z > b.z || (a.z == b.z && a.order < b.order);
    }
    void keepNearest(std::size_t p, const Layer& f, bool overLine);
    void merge(std::size_t p, const Layer& f);

    // A pixel's count_: how many layers it keeps, which of them lie over its lines (a bit per
    // place), and whether it has a tail.
    static constexpr std::uint32_t kCount = 0xff;
    static constexpr std::uint32_t overLineBit(std::uint32_t place) { return 1u << (8 + place); }
    static constexpr std::uint32_t kMerged = 1u << 31;
    static_assert(kBlendLayers <= 16);

    std::vector<Layer> layers_;         // kBlendLayers per pixel
    std::vector<std::uint32_t> count_;  // per pixel
    std::vector<Tail> tail_;            // per pixel, set from its first merge on
};

}  // namespace facet::blend
