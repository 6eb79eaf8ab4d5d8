// Texture lookups as the GL spec defines them (4.6, §8.14): the level of detail from the scale
// factor ρ, GL_NEAREST's and GL_LINEAR's texels with the half-texel convention, the wrap modes,
// and GL_LINEAR_MIPMAP_LINEAR between two levels.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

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

// floorToInt(v) and the fraction above it (0 where v is held).
inline void splitFloor(float v, int& whole, float& fraction) {
    if (!(std::abs(v) < 0x1p29f)) {
        whole = floorToInt(v), fraction = 0.0f;
        return;
    }
    const float below = std::floor(v);
    whole = int(below), fraction = v - below;
}

inline glm::vec4 texelAt(const TextureLevel& level, int i, int j) {
    const std::uint8_t* p = &level.rgba[(std::size_t(j) * std::size_t(level.width) + i) * 4];
    return glm::vec4(p[0], p[1], p[2], p[3]) * (1.0f / 255.0f);
}

// Texel index i of a side `size` texels long, wrapped: at once when it is on the side already
// (nearly always, coordinates being brought into [0, 1) first for GL_REPEAT).
inline int wrapNear(int i, int size, TextureWrap wrap) {
    return unsigned(i) < unsigned(size) ? i : wrapIndex(i, size, wrap);
}

// GL_REPEAT's coordinate brought into [0, 1) (the same texels, the integer part dropped); the
// other modes' as it is.
inline float reduced(float s, TextureWrap wrap) {
    return wrap == TextureWrap::repeat && std::isfinite(s) ? s - std::floor(s) : s;
}

// GL_NEAREST: the texel holding (s, t), i = ⌊s·width⌋.
inline glm::vec4 nearestTexel(const Texture& texture, const TextureLevel& level, glm::vec2 st) {
    const int i = wrapNear(floorToInt(reduced(st.x, texture.wrapS) * float(level.width)),
                           level.width, texture.wrapS);
    const int j = wrapNear(floorToInt(reduced(st.y, texture.wrapT) * float(level.height)),
                           level.height, texture.wrapT);
    return texelAt(level, i, j);
}

// GL_LINEAR: the four texels around (s, t), u = s·width − ½, weighted by the fractions.
[[gnu::always_inline]] inline glm::vec4 bilinearTexel(const Texture& texture,
                                                      const TextureLevel& level, glm::vec2 st) {
    const float u = reduced(st.x, texture.wrapS) * float(level.width) - 0.5f;
    const float v = reduced(st.y, texture.wrapT) * float(level.height) - 0.5f;
    int i0, j0;
    float a, b;
    splitFloor(u, i0, a);
    splitFloor(v, j0, b);
    const int i[2] = {wrapNear(i0, level.width, texture.wrapS),
                      wrapNear(i0 + 1, level.width, texture.wrapS)};
    const int j[2] = {wrapNear(j0, level.height, texture.wrapT),
                      wrapNear(j0 + 1, level.height, texture.wrapT)};
    const std::uint8_t* rows[2] = {&level.rgba[std::size_t(j[0]) * std::size_t(level.width) * 4],
                                   &level.rgba[std::size_t(j[1]) * std::size_t(level.width) * 4]};
#ifdef __SSE2__
    // The four texels' channels as floats, four at a time.
    const __m128i zero = _mm_setzero_si128();
    auto texel = [&](const std::uint8_t* p) {
        std::int32_t bits;
        std::memcpy(&bits, p, 4);
        return _mm_cvtepi32_ps(
            _mm_unpacklo_epi16(_mm_unpacklo_epi8(_mm_cvtsi32_si128(bits), zero), zero));
    };
    const __m128 wa = _mm_set1_ps(a), wb = _mm_set1_ps(b);
    const __m128 t00 = texel(rows[0] + i[0] * 4), t10 = texel(rows[0] + i[1] * 4);
    const __m128 t01 = texel(rows[1] + i[0] * 4), t11 = texel(rows[1] + i[1] * 4);
    const __m128 bottom = _mm_add_ps(t00, _mm_mul_ps(wa, _mm_sub_ps(t10, t00)));
    const __m128 top = _mm_add_ps(t01, _mm_mul_ps(wa, _mm_sub_ps(t11, t01)));
    const __m128 mixed = _mm_mul_ps(_mm_add_ps(bottom, _mm_mul_ps(wb, _mm_sub_ps(top, bottom))),
                                    _mm_set1_ps(1.0f / 255.0f));
    glm::vec4 out;
    _mm_storeu_ps(&out.x, mixed);
    return out;
#else
    auto texel = [](const std::uint8_t* p) { return glm::vec4(p[0], p[1], p[2], p[3]); };
    const glm::vec4 t00 = texel(rows[0] + i[0] * 4), t10 = texel(rows[0] + i[1] * 4);
    const glm::vec4 t01 = texel(rows[1] + i[0] * 4), t11 = texel(rows[1] + i[1] * 4);
    const glm::vec4 bottom = t00 + a * (t10 - t00), top = t01 + a * (t11 - t01);
    return (bottom + b * (top - bottom)) * (1.0f / 255.0f);
#endif
}

// Which levels a lookup reads, and how much of the second: what the level of detail decides,
// once for a 2×2 quad of pixels.
struct LevelChoice {
    int first = 0, second = 0;
    float weight = 0.0f;  // of the second
    bool nearest = false;
};

// The levels for `filter` at scale factor ρ (`rhoSquared` its square: the texels of level 0 a
// pixel moves over, the longer of the two directions' derivatives), λ = log2 ρ. GL_NEAREST and
// GL_LINEAR read level 0 whatever λ is; trilinear magnifies (λ ≤ 0) with GL_LINEAR at level 0
// and minifies between levels ⌊λ⌋ and ⌊λ⌋ + 1 (the last alone beyond it).
inline LevelChoice chooseLevels(const Texture& texture, TextureFilter filter, float rhoSquared) {
    LevelChoice c;
    c.nearest = filter == TextureFilter::nearest;
    if (filter != TextureFilter::trilinear || !(rhoSquared > 1.0f)) return c;
    const float lod = 0.5f * std::log2(rhoSquared);
    const int last = int(texture.levels.size()) - 1;
    if (lod >= float(last)) {
        c.first = c.second = last;
        return c;
    }
    c.first = int(lod);
    c.second = c.first + 1;
    c.weight = lod - float(c.first);
    return c;
}

// The texel at (s, t) from the levels chosen.
[[gnu::always_inline]] inline glm::vec4 sampleLevels(const Texture& texture, const LevelChoice& c,
                                                     glm::vec2 st) {
    const TextureLevel& first = texture.levels[std::size_t(c.first)];
    if (c.nearest) return nearestTexel(texture, first, st);
    const glm::vec4 a = bilinearTexel(texture, first, st);
    if (c.weight == 0.0f) return a;
    return (1.0f - c.weight) * a +
           c.weight * bilinearTexel(texture, texture.levels[std::size_t(c.second)], st);
}

// The texel at (s, t) filtered as `filter` says (chooseLevels, sampleLevels).
inline glm::vec4 sampleTexture(const Texture& texture, TextureFilter filter, glm::vec2 st,
                               float rhoSquared) {
    return sampleLevels(texture, chooseLevels(texture, filter, rhoSquared), st);
}

}  // namespace facet::texture
