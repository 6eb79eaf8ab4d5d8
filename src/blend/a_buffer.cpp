#include "blend/a_buffer.hpp"

#include <algorithm>
#include <cmath>

#include <glm/common.hpp>

#include "raster/unorm8.hpp"

namespace facet::blend {

void ABuffer::begin(std::size_t pixels) {
    layers_.resize(pixels * kBlendLayers);
    count_.assign(pixels, 0);
    tail_.resize(pixels);
}

void ABuffer::keepNearest(std::size_t p, const Layer& f, bool overLine) {
    // The kept layer composited first is the one to give up, if f is in front of it.
    Layer* kept = &layers_[p * kBlendLayers];
    Layer* last = std::min_element(kept, kept + kBlendLayers,
                                   [](const Layer& a, const Layer& b) { return behind(a, b); });
    if (behind(*last, f)) {
        merge(p, *last);
        *last = f;
        const std::uint32_t bit = overLineBit(std::uint32_t(last - kept));
        count_[p] = overLine ? count_[p] | bit : count_[p] & ~bit;
    } else {
        merge(p, f);
    }
}

namespace {

// The tail's fixed point: 2^-30 steps (a pixel could merge millions of fragments in int64).
constexpr double kOne = double(1 << 30);

std::int64_t fixed(double x) {
    return std::llround(x * kOne);
}

}  // namespace

void ABuffer::merge(std::size_t p, const Layer& f) {
    Tail& t = tail_[p];
    if (!(count_[p] & kMerged)) {
        t = Tail{};
        count_[p] |= kMerged;
    }
    const double a = f.rgba.a;
    for (int k = 0; k < 3; ++k) t.weighted[k] += fixed(a * f.rgba[k]);
    t.alpha += fixed(a);
    t.squared += fixed(a * a);
    if (a < 1.0)
        t.logThrough += fixed(std::log2(1.0 - a));
    else
        ++t.opaque;
}

bool ABuffer::composite(std::size_t p, AlphaChannel alpha, std::uint8_t* rgba8,
                        const glm::vec4& line) {
    const std::uint32_t n = count_[p] & kCount;
    const bool lined = line.a > 0.0f;
    if (n == 0 && !lined) return false;
    glm::vec3 c(rgba8[0] / 255.0f, rgba8[1] / 255.0f, rgba8[2] / 255.0f);
    float a = rgba8[3] / 255.0f;
    // Premultiplied over: the lines' alpha is their coverage, whichever the alpha channel.
    auto drawLine = [&] {
        c = glm::vec3(line) + c * (1.0f - line.a);
        a = line.a + a * (1.0f - line.a);
    };
    const Tail& t = tail_[p];
    if (merged(p) && t.alpha > 0) {
        // The merged layers as one: their mean color, covering 1 − Π(1 − As) of what is behind.
        const float through = t.opaque ? 0.0f : float(std::exp2(double(t.logThrough) / kOne));
        const float covered = 1.0f - through;
        const double sum = double(t.alpha);
        const glm::vec3 mean(double(t.weighted[0]) / sum, double(t.weighted[1]) / sum,
                             double(t.weighted[2]) / sum);
        c = mean * covered + c * through;
        a = (alpha == AlphaChannel::gl ? float(double(t.squared) / sum) * covered : covered) +
            a * through;
    }
    // Their places sorted, by insertion (a pixel has a few), the layers left where they are
    // (their places also name their bits in count_).
    const Layer* layers = &layers_[p * kBlendLayers];
    std::uint8_t order[kBlendLayers];
    for (std::uint32_t i = 0; i < n; ++i) {
        std::uint32_t j = i;
        for (; j > 0 && behind(layers[i], layers[order[j - 1]]); --j) order[j] = order[j - 1];
        order[j] = std::uint8_t(i);
    }
    bool lineDrawn = !lined;
    for (std::uint32_t i = 0; i < n; ++i) {
        const Layer& layer = layers[order[i]];
        if (!lineDrawn && (count_[p] & overLineBit(order[i]))) drawLine(), lineDrawn = true;
        const glm::vec4 s = layer.rgba;
        c = glm::vec3(s) * s.a + c * (1.0f - s.a);
        a = (alpha == AlphaChannel::gl ? s.a * s.a : s.a) + a * (1.0f - s.a);
    }
    if (!lineDrawn) drawLine();
    rgba8[0] = raster::toUnorm8(c.r);
    rgba8[1] = raster::toUnorm8(c.g);
    rgba8[2] = raster::toUnorm8(c.b);
    rgba8[3] = raster::toUnorm8(a);
    return true;
}

}  // namespace facet::blend
