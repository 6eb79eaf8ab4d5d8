// Lighting in SIMD lanes. Phong shading a run of fragments of one triangle at once: the per-pixel
// lighting that dominates a phong frame of a model larger than its triangles (72% of the reduced
// bunny's 1080p frame when lit one fragment at a time). Each lane does PhongShader::shade's
// arithmetic in its order, so the colors are evaluateLighting's but for the rounding of the
// highlight's power (exp·log in lanes instead of std::pow: within a few 1e-7, far below a step of
// 8-bit color). And flat shading's faces, a block of them at a time.
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/vec3.hpp>

#include "shade/lighting.hpp"

namespace facet::shade {

// The fragments of a run: their perspective-correct weights of the triangle's three corners in
// and their lit colors out, one array per component (what lanes load and store). Room for
// kCapacity of them, a whole row of a tile.
struct FragmentBlock {
    static constexpr std::size_t kCapacity = 64;
    alignas(64) float w0[kCapacity], w1[kCapacity], w2[kCapacity];
    alignas(64) float r[kCapacity], g[kCapacity], b[kCapacity];
};

// A triangle's corners as phong interpolates them: eye-space positions and unit normals, the
// normal reversed after renormalizing when `flip` (a back face under two-sided lighting).
struct PhongCorners {
    glm::vec3 position[3], normal[3];
    glm::vec3 color[3];    // with `colored`: the corners' vertex colors (withColor)
    bool colored = false;  // (their alpha is the fragment's, not the lighting's business)
    bool flip = false;
};

// Colors of fragments [0, count) of `block` (count ≤ kCapacity), lit as PhongShader lights them
// (no shadows: a frame with shadows lights its fragments one at a time). Clamped to [0, 1].
void lightFragments(const Lighting& lighting, const SurfaceMaterial& material,
                    const PhongCorners& corners, FragmentBlock& block, std::size_t count);

// Points with their unit normals (eye space) in, their lit colors out: flat shading's faces.
struct PointBlock {
    static constexpr std::size_t kCapacity = 64;
    alignas(64) float px[kCapacity], py[kCapacity], pz[kCapacity];
    alignas(64) float nx[kCapacity], ny[kCapacity], nz[kCapacity];
    alignas(64) float r[kCapacity], g[kCapacity], b[kCapacity];
    alignas(64) float cr[kCapacity], cg[kCapacity], cb[kCapacity];  // lightPoints' `colored`
};

// Colors of points [0, count) of `block` (count ≤ kCapacity), as evaluateLighting lights them
// (no shadows). Clamped to [0, 1].
// With `colored`, each point's cr, cg, cb is its vertex color (withColor).
void lightPoints(const Lighting& lighting, const SurfaceMaterial& material, PointBlock& block,
                 std::size_t count, bool colored = false);

// Items [begin, end) (faces, vertices) gathered into blocks for lightPoints, each block of one
// material: place(i, block, k) puts item i's point and normal at k, and lit(first, count,
// material, block) lights a full block (items first … first + count − 1) and takes its colors.
template <class MaterialOf, class Place, class Lit>
void inMaterialBlocks(std::size_t begin, std::size_t end, const MaterialOf& materialOf,
                      const Place& place, const Lit& lit) {
    PointBlock block;
    std::size_t first = begin, filled = 0;  // the block holds items [first, first + filled)
    std::uint32_t material = 0;
    for (std::size_t i = begin; i < end; ++i) {
        const std::uint32_t m = materialOf(i);
        if (filled == PointBlock::kCapacity || (filled > 0 && m != material)) {
            lit(first, filled, material, block);
            first += filled, filled = 0;
        }
        material = m;
        place(i, block, filled++);
    }
    if (filled > 0) lit(first, filled, material, block);
}

}  // namespace facet::shade
