// A textured record's texels at a pixel: its texture coordinates interpolated with perspective
// at the pixel's center, and the level of detail of its 2×2 quad as llvmpipe takes it
// (gallivm/lp_bld_sample.c, lp_build_rho with exact rho): the coordinates' differences from
// the quad's first pixel to the next in x and in y, scaled to texels, ρ² the larger of the two
// squared lengths, one λ for the four pixels. Quads are aligned in GL's window coordinates
// (x and y from the lower-left corner, y up), so that the same pixels share them as in GL.
#pragma once

#include <cmath>
#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "raster/draw_data.hpp"
#include "raster/setup.hpp"
#include "texture/sample_texture.hpp"

namespace facet::raster {

// A fragment's texels: its base color image's (white without one) and its emissive image's.
// (No member initializers: phong keeps a block of them for every record it draws, and most of
// a dense mesh's records are a pixel or two.)
struct Texels {
    glm::vec4 base;
    glm::vec3 emissive;
};
inline constexpr Texels kWhiteTexels{glm::vec4(1.0f), glm::vec3(1.0f)};

// What the texels do to a lit color: GL_MODULATE by the base texel, alpha too; with an emissive
// image (glTF's emissiveTexture), the material's emission, which the lit color holds, is taken
// out first and added back times the emissive texel, as glTF adds its emissive term.
inline glm::vec4 applyTexels(const glm::vec4& color, const Texels& t, const glm::vec3& emission,
                             bool emissive) {
    if (!emissive) return color * t.base;
    const glm::vec3 lit = glm::vec3(color) - emission;
    return glm::vec4(lit * glm::vec3(t.base) + emission * t.emissive, color.a * t.base.a);
}

class TexelLookup {
  public:
    // For record t of `chunk`, drawn with `texture`, into a target whose row `bottomRow` is the
    // image's bottom row (DrawData::bottomRow).
    TexelLookup(const DrawData& draw, const SetupChunk& chunk, const SetupTriangle& t,
                const DrawData::MaterialTexture& texture, int bottomRow)
        : t_(t),
          texture_(texture),
          emission_(draw.materials[draw.materialOf[t.source]].emission),
          bottomRow_(bottomRow) {
        // The coordinates at the record's own corners (where clipping cut the triangle, mixed
        // from the triangle's by the corners' barycentrics), each over its w: u/w, v/w and 1/w
        // are linear in the screen weights.
        const glm::uvec3 v = draw.triangles[t.source];
        const glm::vec2 uv[3] = {draw.uv[v.x], draw.uv[v.y], draw.uv[v.z]};
        for (int k = 0; k < 3; ++k) {
            glm::vec2 at = uv[k];
            if (t.baryIndex >= 0) {
                const glm::vec3& b = chunk.barycentrics[std::size_t(t.baryIndex)][std::size_t(k)];
                at = b.x * uv[0] + b.y * uv[1] + b.z * uv[2];
            }
            uv_[k] = at;
            overW_[k] = at * t.invW[k];
        }
    }

    // The texels at pixel (x, y) (y down), RGBA in [0, 1], the base's alpha as the material's
    // alpha mode takes it.
    Texels at(int x, int y) { return sample(x, y, uvAt(float(x) + 0.5f, float(y) + 0.5f)); }
    // The same where the pixel's perspective-correct weights of the record's corners are known
    // (a gouraud fragment's): no division of its own.
    Texels at(int x, int y, const glm::vec3& weights) {
        return sample(x, y, weights.x * uv_[0] + weights.y * uv_[1] + weights.z * uv_[2]);
    }

    glm::vec4 apply(const glm::vec4& color, const Texels& t) const {
        return applyTexels(color, t, emission_, texture_.emission != nullptr);
    }
    // The lit color of pixel (x, y) with its texels applied.
    glm::vec4 modulate(const glm::vec4& color, int x, int y) { return apply(color, at(x, y)); }

  private:
    // The texels at pixel (x, y), its coordinates `st`.
    Texels sample(int x, int y, glm::vec2 st) {
        if (texture_.filter == TextureFilter::trilinear) {
            // The quad's first pixel: even x, and even y counted up from the bottom row.
            const int quadX = x & ~1, quadY = bottomRow_ - ((bottomRow_ - y) & ~1);
            if (quadX != quadX_ || quadY != quadY_) chooseQuadLevels(quadX, quadY);
        } else if (quadX_ < 0) {  // (one level whatever the scale)
            quadX_ = 0;
            if (texture_.texture) baseLevels_ = levelsOf(*texture_.texture);
            if (texture_.emission) emissiveLevels_ = levelsOf(*texture_.emission);
        }
        Texels t = kWhiteTexels;
        if (texture_.texture) {
            t.base = texture::sampleLevels(*texture_.texture, baseLevels_, st);
            // (glTF's MASK: the material's own alpha is 0 or 1 already, by its cutoff)
            if (texture_.alphaMode == AlphaMode::opaque) t.base.a = 1.0f;
            if (texture_.alphaMode == AlphaMode::mask)
                t.base.a = t.base.a >= texture_.alphaCutoff ? 1.0f : 0.0f;
        }
        if (texture_.emission)
            t.emissive = glm::vec3(texture::sampleLevels(*texture_.emission, emissiveLevels_, st));
        return t;
    }

    // The levels of the quad whose first pixel is (quadX, quadY). A record's spans come row by
    // row, left to right, so the two rows of a quad row are drawn one after the other: the
    // quads of the row's first span are kept (a run of them, from rowFirst_) for its second.
    void chooseQuadLevels(int quadX, int quadY) {
        quadX_ = quadX;
        if (quadY != quadY_) quadY_ = quadY, rowFirst_ = quadX >> 1, rowCount_ = 0;
        const int slot = (quadX >> 1) - rowFirst_;
        if (slot >= 0 && slot < rowCount_) {
            baseLevels_ = rowLevels_[slot][0], emissiveLevels_ = rowLevels_[slot][1];
            return;
        }
        const float cx = float(quadX) + 0.5f, cy = float(quadY) + 0.5f;
        const glm::vec2 first = uvAt(cx, cy);
        derivatives_[0] = uvAt(cx + 1.0f, cy) - first;
        derivatives_[1] = uvAt(cx, cy - 1.0f) - first;  // (up a row)
        if (texture_.texture) baseLevels_ = levelsOf(*texture_.texture);
        if (texture_.emission) emissiveLevels_ = levelsOf(*texture_.emission);
        if (slot == rowCount_ && slot < kRowQuads) {  // the run goes on
            rowLevels_[slot][0] = baseLevels_, rowLevels_[slot][1] = emissiveLevels_;
            ++rowCount_;
        }
    }

    // The texture coordinates at window point (px, py) of the record's plane, inside it or not
    // (a quad's pixels outside the triangle, as GL's helper invocations): GL spec eq. 3.6 over
    // the record's corners, as perspectiveWeights weighs them.
    glm::vec2 uvAt(float px, float py) const {
        float l1, l2;
        screenWeights(t_, px - t_.originX, py - t_.originY, l1, l2);
        const float l0 = 1.0f - l1 - l2;
        const float w = l0 * t_.invW[0] + l1 * t_.invW[1] + l2 * t_.invW[2];
        return (l0 * overW_[0] + l1 * overW_[1] + l2 * overW_[2]) / w;
    }

    // The levels an image of its size is read from at the quad's derivatives.
    texture::LevelChoice levelsOf(const Texture& image) const {
        const glm::vec2 size(float(image.width()), float(image.height()));
        const glm::vec2 dx = derivatives_[0] * size, dy = derivatives_[1] * size;
        float rhoSquared = std::max(dx.x * dx.x + dx.y * dx.y, dy.x * dy.x + dy.y * dy.y);
        if (!std::isfinite(rhoSquared)) rhoSquared = 0.0f;  // (as llvmpipe's rho)
        return texture::chooseLevels(image, texture_.filter, rhoSquared);
    }

    const SetupTriangle& t_;
    const DrawData::MaterialTexture& texture_;
    glm::vec3 emission_;  // the material's, which the lit color holds
    int bottomRow_;
    glm::vec2 uv_[3];     // the record's corners' coordinates
    glm::vec2 overW_[3];  // … over their w
    int quadX_ = -1, quadY_ = -1;
    glm::vec2 derivatives_[2] = {glm::vec2(0.0f), glm::vec2(0.0f)};  // the quad's, in x and y
    texture::LevelChoice baseLevels_, emissiveLevels_;               // the quad's
    // The levels of a run of quads of the quad row quadY_, from quad rowFirst_ (in quads).
    static constexpr int kRowQuads = TileGrid::kTileSize / 2;
    int rowFirst_ = 0, rowCount_ = 0;
    texture::LevelChoice rowLevels_[kRowQuads][2];
};

}  // namespace facet::raster
