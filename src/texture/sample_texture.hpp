// Texture lookups as the GL spec defines them (4.6, §8.14): the level of detail from the scale
// factor ρ, GL_NEAREST's and GL_LINEAR's texels with the half-texel convention, the wrap modes,
// and GL_LINEAR_MIPMAP_LINEAR between two levels.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <facet/texture.hpp>

namespace facet::texture {

// Texel index i of a side `size` texels long, wrapped (GL spec §8.14.2).
inline int wrapIndex(int i, int size, TextureWrap wrap) {
    switch (wrap) {
        case TextureWrap::repeat: {
            const int m = i % size;
            return m < 0 ? m + size : m;
        }
        case TextureWrap::clampToEdge:
            return std::clamp(i, 0, size - 1);
        case TextureWrap::mirroredRepeat: {
            int m = i % (2 * size);
            if (m < 0) m += 2 * size;
            return m < size ? m : 2 * size - 1 - m;
        }
    }
    return 0;
}

// floor(v) as an int, for a coordinate scaled to texels: NaN as 0, and far coordinates held
// where every wrap mode still takes them as it would (a multiple of any side below 2^14 away).
inline int floorToInt(float v) {
    if (!(std::abs(v) < 0x1p29f)) return v > 0.0f ? (1 << 29) : v < 0.0f ? -(1 << 29) : 0;
    return int(std::floor(v));
}

inline glm::vec4 texelAt(const TextureLevel& level, int i, int j) {
    const std::uint8_t* p = &level.rgba[(std::size_t(j) * std::size_t(level.width) + i) * 4];
    return glm::vec4(p[0], p[1], p[2], p[3]) * (1.0f / 255.0f);
}

// GL_NEAREST: the texel holding (s, t), i = ⌊s·width⌋.
inline glm::vec4 nearestTexel(const Texture& texture, const TextureLevel& level, glm::vec2 st) {
    const int i = wrapIndex(floorToInt(st.x * float(level.width)), level.width, texture.wrapS);
    const int j = wrapIndex(floorToInt(st.y * float(level.height)), level.height, texture.wrapT);
    return texelAt(level, i, j);
}

// GL_LINEAR: the four texels around (s, t), u = s·width − ½, weighted by the fractions.
inline glm::vec4 bilinearTexel(const Texture& texture, const TextureLevel& level, glm::vec2 st) {
    const float u = st.x * float(level.width) - 0.5f, v = st.y * float(level.height) - 0.5f;
    const int i0 = floorToInt(u), j0 = floorToInt(v);
    const float a = std::isfinite(u) ? u - std::floor(u) : 0.0f;
    const float b = std::isfinite(v) ? v - std::floor(v) : 0.0f;
    const int i[2] = {wrapIndex(i0, level.width, texture.wrapS),
                      wrapIndex(i0 + 1, level.width, texture.wrapS)};
    const int j[2] = {wrapIndex(j0, level.height, texture.wrapT),
                      wrapIndex(j0 + 1, level.height, texture.wrapT)};
    const glm::vec4 bottom =
        (1.0f - a) * texelAt(level, i[0], j[0]) + a * texelAt(level, i[1], j[0]);
    const glm::vec4 top = (1.0f - a) * texelAt(level, i[0], j[1]) + a * texelAt(level, i[1], j[1]);
    return (1.0f - b) * bottom + b * top;
}

// The texel at (s, t) filtered as `filter` says, `rhoSquared` the square of the scale factor ρ
// (texels of level 0 a pixel moves over, the longer of the two directions' derivatives): its
// level of detail λ = log2 ρ. GL_NEAREST and GL_LINEAR read level 0 whatever λ is; trilinear
// magnifies (λ ≤ 0) with GL_LINEAR and minifies between levels ⌊λ⌋ and ⌊λ⌋ + 1.
inline glm::vec4 sampleTexture(const Texture& texture, TextureFilter filter, glm::vec2 st,
                               float rhoSquared) {
    const TextureLevel& base = texture.levels.front();
    if (filter == TextureFilter::nearest) return nearestTexel(texture, base, st);
    const float lod = rhoSquared > 0.0f ? 0.5f * std::log2(rhoSquared) : 0.0f;
    if (filter == TextureFilter::linear || !(lod > 0.0f)) return bilinearTexel(texture, base, st);
    const int last = int(texture.levels.size()) - 1;
    if (lod >= float(last)) return bilinearTexel(texture, texture.levels.back(), st);
    const int d = int(lod);
    const float f = lod - float(d);
    return (1.0f - f) * bilinearTexel(texture, texture.levels[std::size_t(d)], st) +
           f * bilinearTexel(texture, texture.levels[std::size_t(d) + 1], st);
}

}  // namespace facet::texture
