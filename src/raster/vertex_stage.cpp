#include "raster/vertex_stage.hpp"

#include <algorithm>
#include <unordered_map>
#include <utility>
#include <vector>

#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <facet/error.hpp>

#include "raster/clip.hpp"
#include "raster/fixed_point.hpp"
#include "raster/vertex_lanes.hpp"
#include "shade/light_fragments.hpp"

namespace facet::raster {
namespace {

constexpr std::size_t kVertexGrain = 4096;

glm::vec3 normalizedOrZero(glm::vec3 v) {
    const float len = glm::length(v);
    return len > 0.0f ? v / len : glm::vec3(0.0f);
}

using InstanceVertices = DrawData::InstanceVertices;

// How many vertices an instance of `mesh` has in the frame: its own and the copies.
std::size_t vertexCountOf(const Mesh& mesh, const InstanceVertices& v) {
    return mesh.positions.size() + v.copies.size();
}

// Whether every triangle of the instance is drawn with one material: the instance's own, or its
// mesh's only one (what every PLY, STL and OFF file loads as, its triangles' materials all 0),
// or no per-triangle materials. (A mesh of several materials whose triangles all use one is
// not looked for: that takes a pass over them.)
bool ofOneMaterial(const Instance& instance) {
    const Mesh& mesh = *instance.mesh;
    return instance.material || mesh.triangleMaterials.empty() || mesh.materials.size() <= 1;
}

// Writes the instance's triangles from firstTriangle on, offset to its first vertex, and their
// materials; for gouraud, decides which material each vertex is lit with (into v), copying a
// vertex for each further material that lights it.
void assembleTriangles(const Mesh& mesh, std::size_t firstVertex, std::size_t firstTriangle,
                       std::uint32_t firstMaterial, bool gouraud, bool oneMaterial, bool shared,
                       DrawData& draw, InstanceVertices& v) {
    v.material.clear();
    v.copies.clear();
    if (!gouraud || oneMaterial) {
        // No vertex is lit with two materials: nothing to copy, every triangle on its own.
        if (gouraud) v.material.assign(mesh.positions.size(), firstMaterial);
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 16384),
            [&](const auto& range) {
                for (std::size_t t = range.begin(); t != range.end(); ++t) {
                    if (!shared)
                        draw.ownTriangles[firstTriangle + t] =
                            mesh.triangles[t] + glm::uvec3(std::uint32_t(firstVertex));
                    draw.materialOf[firstTriangle + t] =
                        oneMaterial ? firstMaterial : firstMaterial + mesh.triangleMaterials[t];
                }
            });
        return;
    }
    constexpr std::uint32_t kUnset = UINT32_MAX;
    v.material.assign(mesh.positions.size(), kUnset);
    std::unordered_map<std::uint64_t, std::uint32_t> copyOf;  // (vertex, material) → copy
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const std::uint32_t material = firstMaterial + mesh.triangleMaterials[t];
        glm::uvec3 tri = mesh.triangles[t];
        for (int k = 0; k < 3; ++k) {
            std::uint32_t& owner = v.material[tri[k]];
            if (owner == kUnset) owner = material;
            if (owner == material) continue;
            const std::uint64_t key = std::uint64_t(tri[k]) << 32 | material;
            auto [it, added] =
                copyOf.try_emplace(key, std::uint32_t(mesh.positions.size() + v.copies.size()));
            if (added) v.copies.emplace_back(tri[k], material);
            tri[k] = it->second;
        }
        draw.ownTriangles[firstTriangle + t] = tri + glm::uvec3(std::uint32_t(firstVertex));
        draw.materialOf[firstTriangle + t] = material;
    }
    for (std::uint32_t& m : v.material)
        if (m == kUnset) m = firstMaterial;  // a vertex no triangle uses
}

// Appends the instance's materials to the frame and marks its triangles mirrored or not; writes
// its triangles and vertex materials (assembleTriangles) unless they are there from last frame.
void assemble(const Instance& instance, std::size_t firstVertex, std::size_t firstTriangle,
              bool mirrored, bool gouraud, bool shared, const RenderOptions& options,
              DrawData& draw, InstanceVertices& v) {
    const Mesh& mesh = *instance.mesh;
    const std::uint32_t firstMaterial = std::uint32_t(draw.materials.size());
    // A material's texture is drawn where its mesh has texture coordinates (and textures are).
    auto add = [&](const Material& m) {
        draw.materials.push_back(shade::makeSurfaceMaterial(m, draw.lighting));
        const bool coordinates =
            options.textures && !mesh.uvs.empty() && mesh.uvs.size() == mesh.positions.size();
        auto drawn = [&](const std::shared_ptr<const Texture>& image) {
            return coordinates && image && !image->levels.empty() ? image.get() : nullptr;
        };
        const Texture* base = drawn(m.texture);
        const Texture* emissive = drawn(m.emissionTexture);
        // (the filter of the file's base color sampler, else its emissive one's)
        const Texture* sampled = base ? base : emissive;
        DrawData::MaterialTexture t;
        t.texture = base, t.emission = emissive;
        t.filter = options.textureFilter.value_or(
            sampled ? sampled->filter.value_or(TextureFilter::trilinear)
                    : TextureFilter::trilinear);
        t.alphaMode = m.alphaMode, t.alphaCutoff = m.alphaCutoff;
        draw.materialTextures.push_back(t);
    };
    if (instance.material) {
        add(*instance.material);
    } else if (mesh.materials.empty()) {
        add(Material{});
    } else {
        for (const Material& m : mesh.materials) add(m);
    }
    const bool oneMaterial = ofOneMaterial(instance);

    std::fill_n(draw.mirrored.begin() + firstTriangle, mesh.triangles.size(), mirrored ? 1 : 0);
    // The same mesh, unchanged, at the same place in the frame as last time: its triangles,
    // their materials and its vertices' are there already (1M triangles: 3 ms a frame saved).
    const InstanceVertices::Source source{
        &mesh,       mesh.version,  mesh.positions.size(), mesh.triangles.size(),
        firstVertex, firstTriangle, firstMaterial,         gouraud,
        oneMaterial, shared};
    if (source == v.source && !v.mesh.expired()) return;
    v.source = {};  // until the arrays below are whole
    assembleTriangles(mesh, firstVertex, firstTriangle, firstMaterial, gouraud, oneMaterial, shared,
                      draw, v);
    v.source = source;
    v.mesh = instance.mesh;
}

// GL_SMOOTH's colors of vertices [first, first + count) of the frame from their eye-space
// positions and normals in `block`, lit with `material` in SIMD lanes
// (shade/light_fragments.hpp): evaluateLighting's colors, and with two-sided lighting the
// back's, with the normals reversed. With vertex colors, each vertex's is its ambient and
// diffuse, and its alpha the lit alpha. (A block's vertices are of one instance: they all have
// colors, or none.)
void lightBlock(DrawData& draw, std::size_t first, std::size_t count, std::uint32_t material,
                shade::PointBlock& block) {
    const shade::SurfaceMaterial& m = draw.materials[material];
    const bool colored = !draw.vertexColor.empty() && draw.vertexColor[first].a >= 0.0f;
    float alpha[shade::PointBlock::kCapacity];
    std::fill_n(alpha, count, std::clamp(m.alpha, 0.0f, 1.0f));
    if (colored)
        for (std::size_t k = 0; k < count; ++k) {
            const glm::vec4& c = draw.vertexColor[first + k];
            block.cr[k] = c.r, block.cg[k] = c.g, block.cb[k] = c.b;
            alpha[k] = std::clamp(c.a, 0.0f, 1.0f);
        }
    shade::lightPoints(draw.lighting, m, block, count, colored);
    for (std::size_t k = 0; k < count; ++k)
        draw.frontColor[first + k] = {block.r[k], block.g[k], block.b[k], alpha[k]};
    if (!draw.twoSided) return;
    for (std::size_t k = 0; k < count; ++k)
        block.nx[k] = -block.nx[k], block.ny[k] = -block.ny[k], block.nz[k] = -block.nz[k];
    shade::lightPoints(draw.lighting, m, block, count, colored);
    for (std::size_t k = 0; k < count; ++k)
        draw.backColor[first + k] = {block.r[k], block.g[k], block.b[k], alpha[k]};
}

// GL_SMOOTH's colors of vertices [begin, end) of the frame, a block at a time, each block of one
// material (materialOf(vertex)), at the eye-space positions and normals eyeOf(vertex, p, n).
template <class MaterialOf, class EyeOf>
void lightVertices(DrawData& draw, std::size_t begin, std::size_t end, const MaterialOf& materialOf,
                   const EyeOf& eyeOf) {
    shade::inMaterialBlocks(
        begin, end, materialOf,
        [&](std::size_t v, shade::PointBlock& block, std::size_t k) {
            glm::vec3 p, n;
            eyeOf(v, p, n);
            block.px[k] = p.x, block.py[k] = p.y, block.pz[k] = p.z;
            block.nx[k] = n.x, block.ny[k] = n.y, block.nz[k] = n.z;
        },
        [&](std::size_t first, std::size_t count, std::uint32_t material,
            shade::PointBlock& block) { lightBlock(draw, first, count, material, block); });
}

// Which triangles the blend pass draws: those whose material's alpha is below 1 (none when
// blending is off, or no surface is shaded).
void markTranslucent(const RenderOptions& options, bool lit, DrawData& draw) {
    draw.translucent.clear();
    const bool colored = !draw.vertexColor.empty();
    const bool translucentTexels =
        std::any_of(draw.materialTextures.begin(), draw.materialTextures.end(),
                    [](const DrawData::MaterialTexture& m) { return m.translucent(); });
    if (!lit || !options.blending.enabled ||
        (!colored && !translucentTexels &&
         std::none_of(draw.materials.begin(), draw.materials.end(),
                      [](const shade::SurfaceMaterial& m) { return m.alpha < 1.0f; })))
        return;
    // With vertex colors, a triangle's alpha is its corners' (where they have colors).
    auto alphaBelowOne = [&](std::size_t t) {
        const DrawData::MaterialTexture* texture = draw.textureOf(std::uint32_t(t));
        if (texture && texture->translucent()) return true;  // its texels' alpha
        if (!colored) return draw.materials[draw.materialOf[t]].alpha < 1.0f;
        const glm::uvec3 v = draw.triangles[t];
        const float a[3] = {draw.vertexColor[v.x].a, draw.vertexColor[v.y].a,
                            draw.vertexColor[v.z].a};
        if (a[0] < 0.0f) return draw.materials[draw.materialOf[t]].alpha < 1.0f;  // no color
        return a[0] < 1.0f || a[1] < 1.0f || a[2] < 1.0f;
    };
    draw.translucent.resize(draw.triangles.size());
    const bool any = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, draw.triangles.size(), 65536), false,
        [&](const auto& range, bool found) {
            for (std::size_t t = range.begin(); t != range.end(); ++t) {
                draw.translucent[t] = alphaBelowOne(t) ? 1 : 0;
                found |= draw.translucent[t] != 0;
            }
            return found;
        },
        [](bool a, bool b) { return a || b; });
    if (!any) draw.translucent.clear();  // a translucent material no triangle has
}

}  // namespace

void runVertexStage(const Scene& scene, const View& from, const RenderOptions& options,
                    DrawData& draw) {
    const glm::mat4& view = from.view;
    const glm::mat4& projection = from.projection;
    const bool gouraud = options.shading == Shading::gouraud;
    // Line drawings light nothing; only intersection lines look at eye-space positions.
    const bool lit = options.shading != Shading::none;
    // Gouraud lights its vertices here and, without shadows or intersection lines, nothing
    // later reads where they are in eye space: then that is not kept (24 bytes a vertex less
    // to write, and for a first frame to fault in; 1M-triangle UV sphere: 12 MB).
    const bool keepEye = !gouraud || options.drawsShadows() || options.lines.intersections;
    const bool eyePositions = (lit || options.lines.intersections) && keepEye;
    // Lines, intersections and shadow maps read the clip-space positions; with none of them only
    // clipping does (DrawData::clipPosition).
    const bool keepClip =
        !lit || options.drawsLines() || options.lines.intersections || options.drawsShadows();
    // Flat shading lights each face by its own normal (shade::facePoint), never a vertex's.
    const bool eyeNormals = lit && keepEye && options.shading != Shading::flat;

    draw.projection = projection;
    draw.bottomRow = from.height - 1 + from.rowsBelow;
    draw.twoSided = scene.lightModel.twoSided;
    shade::makeLighting(scene.lights, scene.lightModel, view, draw.lighting);
    draw.materials.clear();
    draw.materialTextures.clear();
    // Sized once for every instance (the same size as last frame's touches nothing), then
    // filled instance by instance.
    std::size_t triangleCount = 0;
    for (const Instance& instance : scene.instances)
        if (instance.mesh) triangleCount += instance.mesh->triangles.size();
    // A lone instance whose triangles gouraud does not point at vertex copies (every triangle
    // of one material, or shading other than gouraud) is drawn from its mesh's own triangles.
    const bool shared = scene.instances.size() == 1 && scene.instances[0].mesh &&
                        (!gouraud || ofOneMaterial(scene.instances[0]));
    const std::size_t ownCount = shared ? 0 : triangleCount;
    if (draw.materialOf.size() != triangleCount || draw.ownTriangles.size() != ownCount) {
        // Resizing may drop a tail that an instance assembled last frame would find again.
        for (InstanceVertices& v : draw.instanceVertices) v.source = {};
        draw.materialOf.resize(triangleCount);
        draw.ownTriangles.resize(ownCount);
    }
    draw.mirrored.resize(triangleCount);
    draw.dropFaces.clear();
    draw.firstVertex.clear();
    draw.firstTriangle.clear();

    // Assembly first, so that the vertex arrays can be sized once.
    draw.instanceVertices.resize(scene.instances.size());
    std::size_t vertexCount = 0, trianglesBefore = 0;
    for (const Instance& instance : scene.instances) {
        if (!instance.mesh) throw Error("scene", "an instance has no mesh");
        const Mesh& mesh = *instance.mesh;
        validateMesh(mesh);
        const bool smooth =
            options.shading == Shading::gouraud || options.shading == Shading::phong;
        if (mesh.normals.size() != mesh.positions.size() && smooth && !mesh.triangles.empty())
            throw Error("mesh",
                        "has no normals for smooth shading (facet::prepareNormals computes them)");
        const bool mirrored = glm::determinant(glm::mat3(view * instance.model)) < 0.0f;
        draw.firstVertex.push_back(std::uint32_t(vertexCount));
        draw.firstTriangle.push_back(std::uint32_t(trianglesBefore));
        InstanceVertices& v = draw.instanceVertices[draw.firstVertex.size() - 1];
        assemble(instance, vertexCount, trianglesBefore, mirrored, gouraud, shared, options, draw,
                 v);
        trianglesBefore += mesh.triangles.size();
        vertexCount += vertexCountOf(mesh, v);
    }
    draw.triangles = shared ? std::span<const glm::uvec3>(scene.instances[0].mesh->triangles)
                            : std::span<const glm::uvec3>(draw.ownTriangles);
    draw.clip.resize(keepClip ? vertexCount : 0);
    draw.clipSources.resize(keepClip ? 0 : scene.instances.size());
    draw.eyePosition.resize(eyePositions ? vertexCount : 0);
    draw.eyeNormal.resize(eyeNormals ? vertexCount : 0);
    draw.outcode.resize(vertexCount);
    draw.window.resize(vertexCount);
    // The guard band in NDC units: window x within [−kGuardBand, width + kGuardBand].
    draw.guardX = 1.0f + 2.0f * kGuardBand / float(from.width);
    draw.guardY = 1.0f + 2.0f * kGuardBand / float(from.height);
    draw.frontColor.resize(gouraud ? vertexCount : 0);
    draw.backColor.resize(gouraud && draw.twoSided ? vertexCount : 0);
    const bool colored = lit && options.vertexColors &&
                         std::any_of(scene.instances.begin(), scene.instances.end(),
                                     [](const Instance& i) { return !i.mesh->colors.empty(); });
    draw.vertexColor.resize(colored ? vertexCount : 0);
    const bool textured =
        lit && std::any_of(draw.materialTextures.begin(), draw.materialTextures.end(),
                           [](const auto& m) { return m.texture || m.emission; });
    draw.uv.resize(textured ? vertexCount : 0);

    for (std::size_t n = 0; n < scene.instances.size(); ++n) {
        const Instance& instance = scene.instances[n];
        const InstanceVertices& iv = draw.instanceVertices[n];
        const std::size_t first = draw.firstVertex[n];
        const Mesh& mesh = *instance.mesh;
        const glm::mat4 modelView = view * instance.model;
        const glm::mat4 mvp = projection * modelView;
        const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(modelView)));
        const bool haveNormals = mesh.normals.size() == mesh.positions.size();
        const std::size_t meshVertices = mesh.positions.size();
        auto sourceOf = [&](std::size_t i) {  // the mesh vertex that instance vertex i is
            return i >= meshVertices ? iv.copies[i - meshVertices].first : i;
        };
        auto eyePositionOf = [&](std::size_t source) {
            const glm::vec4 eye = modelView * glm::vec4(mesh.positions[source], 1.0f);
            return glm::vec3(eye) / eye.w;
        };
        auto eyeNormalOf = [&](std::size_t source) {
            return haveNormals ? normalizedOrZero(normalMatrix * mesh.normals[source])
                               : glm::vec3(0);
        };
        auto normalsFrom = [&](std::size_t i) {
            return haveNormals ? &mesh.normals[i] : static_cast<const glm::vec3*>(nullptr);
        };
        // Gouraud's vertices all lit with one material, from the mesh alone.
        const bool litInLanes = gouraud && !keepEye && iv.copies.empty() &&
                                ofOneMaterial(instance) && !iv.material.empty();
        if (colored) {
            // Each vertex's color; a mesh without colors among colored ones has none
            // (shade::kNoVertexColor: its vertices, faces and fragments lit with their materials).
            tbb::parallel_for(
                tbb::blocked_range<std::size_t>(0, vertexCountOf(mesh, iv), kVertexGrain),
                [&](const tbb::blocked_range<std::size_t>& range) {
                    for (std::size_t i = range.begin(); i < range.end(); ++i)
                        draw.vertexColor[first + i] =
                            mesh.colors.empty() ? shade::kNoVertexColor : mesh.colors[sourceOf(i)];
                });
        }
        if (textured) {
            // (zeros for a mesh without: none of its materials is textured)
            const bool own = !mesh.uvs.empty();
            tbb::parallel_for(
                tbb::blocked_range<std::size_t>(0, vertexCountOf(mesh, iv), kVertexGrain),
                [&](const tbb::blocked_range<std::size_t>& range) {
                    for (std::size_t i = range.begin(); i < range.end(); ++i)
                        draw.uv[first + i] = own ? mesh.uvs[sourceOf(i)] : glm::vec2(0.0f);
                });
        }
        if (!keepClip)
            draw.clipSources[n] = {mvp, mesh.positions.data(), meshVertices, iv.copies.data()};
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, vertexCountOf(mesh, iv), kVertexGrain),
            [&](const tbb::blocked_range<std::size_t>& range) {
                // The mesh's own vertices in SIMD lanes (raster/vertex_lanes.hpp); copies for
                // further materials one by one, the same arithmetic.
                const std::size_t own = std::min(range.end(), meshVertices);
                if (range.begin() < own) {
                    const std::size_t out = first + range.begin();
                    transformVertices(&mesh.positions[range.begin()], own - range.begin(), mvp,
                                      draw.guardX, draw.guardY, from.width, from.height,
                                      keepClip ? &draw.clip[out] : nullptr, &draw.outcode[out],
                                      &draw.window[out]);
                    EyeOutputs eye;
                    if (eyePositions) eye.positions = &draw.eyePosition[out];
                    if (eyeNormals) eye.normals = &draw.eyeNormal[out];
                    if (eyePositions || eyeNormals)
                        eyeVertices(&mesh.positions[range.begin()], normalsFrom(range.begin()),
                                    own - range.begin(), modelView, normalMatrix, eye);
                }
                for (std::size_t i = std::max(range.begin(), own); i < range.end(); ++i) {
                    const std::size_t source = sourceOf(i);
                    const std::size_t out = first + i;
                    const glm::vec4 clip = mvp * glm::vec4(mesh.positions[source], 1.0f);
                    if (keepClip) draw.clip[out] = clip;
                    draw.outcode[out] = projectVertex(clip, draw.guardX, draw.guardY, from.width,
                                                      from.height, draw.window[out]);
                    if (eyePositions) draw.eyePosition[out] = eyePositionOf(source);
                    if (eyeNormals) draw.eyeNormal[out] = eyeNormalOf(source);
                }
                if (!gouraud) return;
                if (litInLanes) {
                    // One material, no copies, nothing kept in eye space: each block's
                    // positions and normals straight into its lanes.
                    shade::PointBlock block;
                    constexpr std::size_t kBlock = shade::PointBlock::kCapacity;
                    for (std::size_t i = range.begin(); i < range.end(); i += kBlock) {
                        const std::size_t count = std::min(kBlock, range.end() - i);
                        EyeOutputs eye;
                        eye.rows[0] = block.px, eye.rows[1] = block.py, eye.rows[2] = block.pz;
                        eye.rows[3] = block.nx, eye.rows[4] = block.ny, eye.rows[5] = block.nz;
                        eyeVertices(&mesh.positions[i], normalsFrom(i), count, modelView,
                                    normalMatrix, eye);
                        lightBlock(draw, first + i, count, iv.material.front(), block);
                    }
                    return;
                }
                lightVertices(
                    draw, first + range.begin(), first + range.end(),
                    [&](std::size_t v) {
                        const std::size_t i = v - first;
                        return i >= meshVertices ? iv.copies[i - meshVertices].second
                                                 : iv.material[i];
                    },
                    [&](std::size_t v, glm::vec3& p, glm::vec3& n) {
                        if (keepEye) {
                            p = draw.eyePosition[v], n = draw.eyeNormal[v];
                        } else {
                            const std::size_t source = sourceOf(v - first);
                            p = eyePositionOf(source), n = eyeNormalOf(source);
                        }
                    });
            });
    }
    markTranslucent(options, lit, draw);
}

}  // namespace facet::raster
