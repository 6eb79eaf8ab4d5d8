// What the stages of one frame hand each other: the transformed vertices of every instance, the
// triangles to assemble, and the materials they use. Built by the vertex stage, read by setup and
// by the tile rasterizer.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <facet/huge_pages.hpp>
#include <facet/render.hpp>

#include "raster/clip.hpp"
#include "raster/viewport.hpp"
#include "shade/lighting.hpp"

namespace facet::raster {

// What the vertex stage does for each vertex: classifies it against the clip planes (the guard
// band's half-extent in NDC units) and, if none cuts it, projects it into a width × height
// window. Returns its outcode.
inline std::uint32_t projectVertex(const glm::vec4& clip, float guardX, float guardY, int width,
                                   int height, WindowVertex& window) {
    const std::uint32_t code = outcodeOf(clip, guardX, guardY);
    if (!(code & kClipPlanes) && !toWindow(clip, width, height, window))
        return code | kNoProjection;
    return code;
}

// Which faces of a triangle setup drops, besides what the pass's culling says.
enum FaceDrop : std::uint8_t {
    kKeepFaces = 0,
    kDropTriangle = 1,     // no eye sees it and no drawn pixel shows it (a line drawing's back
                           // faces of closed pieces)
    kDropBackFacing = 2,   // a shadow map's closed casters: their faces turned away from the
    kDropFrontFacing = 3,  // light (counter-clockwise, or for one wound inside out, clockwise)
};

struct DrawData {
    // One entry per vertex of every instance, instances one after another (for gouraud, with
    // a copy of each vertex for every further material that uses it). Read at random, by a
    // triangle's or a line's corners.
    HugePageVector<glm::vec4> clip;         // clip-space position; empty: see clipPosition
    HugePageVector<glm::vec3> eyePosition;  // eye-space position
    HugePageVector<glm::vec3> eyeNormal;    // unit eye-space normal
    HugePageVector<std::uint32_t> outcode;  // the clip planes it lies beyond (raster/clip.hpp)
    HugePageVector<WindowVertex> window;    // its window position, where no clip plane cuts it
    HugePageVector<glm::vec4> frontColor;   // gouraud: lit color
    HugePageVector<glm::vec4> backColor;    // gouraud with two-sided lighting: lit with −normal
    // Its vertex color, the ambient and diffuse it is lit with (shade::withColor), when any
    // instance's mesh has colors and they are drawn (RenderOptions::vertexColors); empty
    // otherwise. A vertex of a mesh without colors has shade::kNoVertexColor: its material lights
    // it.
    HugePageVector<glm::vec4> vertexColor;
    // Its texture coordinates, when any material drawn has a texture (materialTextures); empty
    // otherwise.
    HugePageVector<glm::vec2> uv;

    // One entry per triangle of every instance, in submission order.
    // Indices into the vertex arrays above: a lone instance's mesh.triangles themselves when
    // they need no offset and no vertex copies (no copy of 12 bytes a triangle each frame, nor
    // its memory), else ownTriangles. Set by every frame's vertex stage, valid during it.
    std::span<const glm::uvec3> triangles;
    std::vector<glm::uvec3> ownTriangles;
    std::vector<std::uint32_t> materialOf;  // index into materials
    std::vector<std::uint8_t> mirrored;     // 1 where the instance's transform flips orientation
    // Empty, or per triangle which of its faces setup drops (FaceDrop).
    std::vector<std::uint8_t> dropFaces;
    // Empty when every surface is opaque; else per triangle 1 where its material is translucent
    // (alpha below 1): the blend pass draws those, the passes of opaque surfaces skip them
    // (RasterState::subset).
    std::vector<std::uint8_t> translucent;

    // Per instance: where its vertices and its triangles start in the arrays above (mesh vertex
    // i is vertex firstVertex + i; copies for further materials come after the mesh's own).
    std::vector<std::uint32_t> firstVertex, firstTriangle;

    // The vertex stage's working arrays per instance, kept so that a frame like the last
    // allocates nothing. Gouraud lights a vertex with one material, so a vertex used by
    // triangles of several materials gets a copy for each further material: which material
    // each mesh vertex is lit with, and the copies (the mesh vertex each repeats, its material).
    struct InstanceVertices {
        std::vector<std::uint32_t> material;
        std::vector<std::pair<std::uint32_t, std::uint32_t>> copies;
        // What they and the instance's triangles and materialOf were assembled from: a frame of
        // the same instances (most frames) assembles nothing again. A mesh is known as
        // geometry/per_mesh_cache.hpp knows it, by identity (watched: a new mesh may take a
        // freed one's address), version and counts.
        struct Source {
            const Mesh* mesh = nullptr;
            std::uint64_t version = 0;
            std::size_t vertexCount = 0, triangleCount = 0;
            std::size_t firstVertex = 0, firstTriangle = 0;
            std::uint32_t firstMaterial = 0;
            bool gouraud = false, oneMaterial = false, shared = false;
            bool operator==(const Source&) const = default;
        } source;
        std::weak_ptr<const Mesh> mesh;  // expired once that mesh is gone
    };
    std::vector<InstanceVertices> instanceVertices;

    // A shaded frame without lines or shadows keeps no clip-space positions (only clipping reads
    // them there, for the few triangles a plane cuts): vertex v's is made again from its
    // instance's, the same arithmetic as the vertex stage's. At 1M triangles that is 8 MB that
    // each frame writes and a first frame faults in.
    struct ClipSource {
        glm::mat4 mvp{1.0f};
        const glm::vec3* positions = nullptr;  // the mesh's
        std::size_t meshVertices = 0;          // then the copies, each of a mesh vertex
        const std::pair<std::uint32_t, std::uint32_t>* copies = nullptr;
    };
    std::vector<ClipSource> clipSources;  // per instance, when clip is empty
    glm::vec4 clipPosition(std::uint32_t v) const {
        if (!clip.empty()) return clip[v];
        // The instance: the last whose first vertex is v or before.
        std::size_t n = firstVertex.size() - 1;
        while (firstVertex[n] > v) --n;
        const ClipSource& s = clipSources[n];
        const std::size_t i = v - firstVertex[n];
        const std::size_t source = i >= s.meshVertices ? s.copies[i - s.meshVertices].first : i;
        return s.mvp * glm::vec4(s.positions[source], 1.0f);
    }

    std::vector<shade::SurfaceMaterial> materials;
    // Per material: the texture its surfaces are drawn with (null: none, or its mesh has no
    // texture coordinates, or textures are off) and how its texels are filtered.
    struct MaterialTexture {
        const Texture* texture = nullptr;   // the base color image
        const Texture* emission = nullptr;  // the emissive image
        TextureFilter filter = TextureFilter::trilinear;
        // How the texels' alpha is taken (Material::alphaMode): multiplied in (blend), ignored
        // (opaque), or as 1 where it reaches the cutoff and 0 elsewhere (mask).
        AlphaMode alphaMode = AlphaMode::blend;
        float alphaCutoff = 0.5f;
        // Whether some texel is not opaque as alphaMode takes it: its triangles are translucent.
        bool translucent() const {
            return texture && alphaMode != AlphaMode::opaque && !texture->opaque;
        }
    };
    std::vector<MaterialTexture> materialTextures;
    // The image's bottom row in the target's rows (a band's: below its own), where GL's window
    // y is 0: texture quads are aligned from it (raster/texel_lookup.hpp).
    int bottomRow = 0;
    // Triangle t's texture, or null.
    const MaterialTexture* textureOf(std::uint32_t t) const {
        if (uv.empty()) return nullptr;
        const MaterialTexture& m = materialTextures[materialOf[t]];
        return m.texture || m.emission ? &m : nullptr;
    }
    shade::Lighting lighting;
    glm::mat4 projection{1.0f};  // eye space to clip space
    bool twoSided = false;
    float guardX = 1.0f, guardY = 1.0f;  // the guard band's half-extent in NDC units
};

}  // namespace facet::raster
