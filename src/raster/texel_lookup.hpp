// A textured record's texel at a pixel: its texture coordinates interpolated with perspective
// at the pixel's center, and the level of detail of its 2×2 quad as llvmpipe takes it
// (gallivm/lp_bld_sample.c, lp_build_rho with exact rho): the coordinates' differences from
// the quad's first pixel to the next in x and in y, scaled to texels, ρ² the larger of the two
// squared lengths, one λ for the four pixels. Quads are aligned in GL's window coordinates
// (x and y from the lower-left corner, y up), so that the same pixels share them as in GL.
#pragma once

#include <cmath>
#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "raster/draw_data.hpp"
#include "raster/interpolation.hpp"
#include "raster/setup.hpp"
#include "texture/sample_texture.hpp"

namespace facet::raster {

class TexelLookup {
  public:
    // For record t of `chunk`, drawn with `texture`, into a target whose row `bottomRow` is the
    // image's bottom row (DrawData::bottomRow).
    TexelLookup(const DrawData& draw, const SetupChunk& chunk, const SetupTriangle& t,
                const DrawData::MaterialTexture& texture, int bottomRow)
        : draw_(draw),
          chunk_(chunk),
          t_(t),
          texture_(*texture.texture),
          filter_(texture.filter),
          bottomRow_(bottomRow),
          corners_(draw.triangles[t.source]),
          levels_(texture::chooseLevels(texture_, filter_, 0.0f)) {}

    // The filtered texel at pixel (x, y) (y down), RGBA in [0, 1].
    glm::vec4 at(int x, int y) {
        const glm::vec2 st = uvAt(float(x) + 0.5f, float(y) + 0.5f);
        if (filter_ == TextureFilter::trilinear) {
            // The quad's first pixel: even x, and even y counted up from the bottom row.
            const int quadX = x & ~1, quadY = bottomRow_ - ((bottomRow_ - y) & ~1);
            if (quadX != quadX_ || quadY != quadY_) {
                quadX_ = quadX, quadY_ = quadY;
                const float cx = float(quadX) + 0.5f, cy = float(quadY) + 0.5f;
                const glm::vec2 first = uvAt(cx, cy);
                const glm::vec2 size(float(texture_.width()), float(texture_.height()));
                const glm::vec2 dx = (uvAt(cx + 1.0f, cy) - first) * size;
                const glm::vec2 dy = (uvAt(cx, cy - 1.0f) - first) * size;  // (up a row)
                float rhoSquared = std::max(dx.x * dx.x + dx.y * dx.y, dy.x * dy.x + dy.y * dy.y);
                if (!std::isfinite(rhoSquared)) rhoSquared = 0.0f;  // (as llvmpipe's rho)
                levels_ = texture::chooseLevels(texture_, filter_, rhoSquared);
            }
        }
        return texture::sampleLevels(texture_, levels_, st);
    }

  private:
    // The texture coordinates at window point (px, py) of the record's plane, inside it or not
    // (a quad's pixels outside the triangle, as GL's helper invocations).
    glm::vec2 uvAt(float px, float py) const {
        float l1, l2;
        screenWeights(t_, px - t_.originX, py - t_.originY, l1, l2);
        const glm::vec3 w = perspectiveWeights(t_, chunk_, 1.0f - l1 - l2, l1, l2);
        const glm::vec2* uv = draw_.uv.data();
        return w.x * uv[corners_.x] + w.y * uv[corners_.y] + w.z * uv[corners_.z];
    }

    const DrawData& draw_;
    const SetupChunk& chunk_;
    const SetupTriangle& t_;
    const Texture& texture_;
    TextureFilter filter_;
    int bottomRow_;
    glm::uvec3 corners_;
    int quadX_ = -1, quadY_ = -1;
    texture::LevelChoice levels_;  // the quad's
};

// GL_MODULATE: the texel times the fragment's color, alpha too.
inline glm::vec4 modulate(const glm::vec4& color, const glm::vec4& texel) {
    return color * texel;
}

}  // namespace facet::raster
