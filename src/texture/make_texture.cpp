// A texture's levels from its image: level 0 turned bottom row first (GL's t = 0), then each
// mipmap level made from the one before.
#include <algorithm>
#include <cmath>
#include <cstring>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <facet/error.hpp>
#include <facet/texture.hpp>

namespace facet {
namespace {

// a + (b − a)·w/256, rounded half up (w in [0, 256)).
int lerp8(int a, int b, int w) {
    return a + (((b - a) * w + 128) >> 8);
}

// The next mipmap level, as Mesa's glGenerateMipmap draws it on llvmpipe (util_gen_mipmap: a
// blit with linear filtering, clamped to the edge): each new texel a bilinear sample of `from`
// at its own center, filtered as llvmpipe filters 8-bit texels, along x then along y with
// 8-bit weights, each step rounded half up. Where a side is even that is the mean of the 2×2
// texels under it as ((a+b+1)/2 + (c+d+1)/2 + 1)/2, which llvmpipe's own levels hold (read back
// with glGetTexImage); where it is odd the texels straddle, weighted by how far the center lies
// from each.
TextureLevel halve(const TextureLevel& from) {
    TextureLevel to;
    to.width = std::max(1, from.width / 2);
    to.height = std::max(1, from.height / 2);
    to.rgba.resize(std::size_t(to.width) * std::size_t(to.height) * 4);
    // Where each new column's sample falls among the old ones: the texels and the weight of the
    // second.
    struct Tap {
        int first, second;
        int weight;  // of the second, in 1/256
    };
    auto taps = [](int toSize, int fromSize, int index) {
        const float at = (float(index) + 0.5f) * float(fromSize) / float(toSize) - 0.5f;
        const float base = std::floor(at);
        const int i = int(base);
        return Tap{std::clamp(i, 0, fromSize - 1), std::clamp(i + 1, 0, fromSize - 1),
                   int((at - base) * 256.0f)};
    };
    std::vector<Tap> columns(std::size_t(to.width));
    for (int x = 0; x < to.width; ++x) columns[std::size_t(x)] = taps(to.width, from.width, x);
    tbb::parallel_for(tbb::blocked_range<int>(0, to.height, 16), [&](const auto& rows) {
        for (int y = rows.begin(); y < rows.end(); ++y) {
            const Tap r = taps(to.height, from.height, y);
            const std::uint8_t* row0 = &from.rgba[std::size_t(r.first) * from.width * 4];
            const std::uint8_t* row1 = &from.rgba[std::size_t(r.second) * from.width * 4];
            std::uint8_t* out = &to.rgba[std::size_t(y) * to.width * 4];
            for (int x = 0; x < to.width; ++x) {
                const Tap& c = columns[std::size_t(x)];
                for (int k = 0; k < 4; ++k) {
                    const int bottom =
                        lerp8(row0[c.first * 4 + k], row0[c.second * 4 + k], c.weight);
                    const int top = lerp8(row1[c.first * 4 + k], row1[c.second * 4 + k], c.weight);
                    out[x * 4 + k] = std::uint8_t(lerp8(bottom, top, r.weight));
                }
            }
        }
    });
    return to;
}

}  // namespace

std::shared_ptr<Texture> makeTexture(std::string name, int width, int height,
                                     std::span<const std::uint8_t> rgbaTopRowFirst) {
    if (width <= 0 || height <= 0)
        throw Error(name, "the image is " + std::to_string(width) + "x" + std::to_string(height) +
                              " texels: nothing to draw");
    if (width > kMaxTextureSize || height > kMaxTextureSize)
        throw Error(name, "the image is " + std::to_string(width) + "x" + std::to_string(height) +
                              " texels, more than the " + std::to_string(kMaxTextureSize) +
                              " a side a texture may have");
    const std::size_t rowBytes = std::size_t(width) * 4;
    if (rgbaTopRowFirst.size() != rowBytes * std::size_t(height))
        throw Error(name, "the image's texels do not fill " + std::to_string(width) + "x" +
                              std::to_string(height));
    auto texture = std::make_shared<Texture>();
    texture->name = std::move(name);
    TextureLevel base;
    base.width = width, base.height = height;
    base.rgba.resize(rgbaTopRowFirst.size());
    // The file's top row is t = 1: the last row here.
    tbb::parallel_for(tbb::blocked_range<int>(0, height, 64), [&](const auto& rows) {
        for (int y = rows.begin(); y < rows.end(); ++y)
            std::memcpy(&base.rgba[std::size_t(height - 1 - y) * rowBytes],
                        &rgbaTopRowFirst[std::size_t(y) * rowBytes], rowBytes);
    });
    bool opaque = true;
    for (std::size_t i = 3; i < base.rgba.size() && opaque; i += 4) opaque = base.rgba[i] == 255;
    texture->opaque = opaque;
    texture->levels.push_back(std::move(base));
    while (texture->levels.back().width > 1 || texture->levels.back().height > 1)
        texture->levels.push_back(halve(texture->levels.back()));
    return texture;
}

}  // namespace facet
