#include "shadow/shadow_pass.hpp"

#include <algorithm>
#include <bit>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <glm/geometric.hpp>

#include "raster/interpolation.hpp"
#include "raster/setup.hpp"
#include "raster/texel_lookup.hpp"
#include "raster/unorm8.hpp"
#include "shade/gl_shading.hpp"
#include "shade/lighting.hpp"
#include "shadow/ray_origin.hpp"

namespace facet::shadow {
namespace {

constexpr int kRows = 8;  // rows a task resolves

// What a pixel's triangle gives each of its pixels: its corners, their normals on the side the
// surface is lit from (flat: the facet's), and its facet's normal. Kept for consecutive pixels
// of one set-up record.
struct TriangleCorners {
    const raster::SetupTriangle* record = nullptr;
    glm::vec3 corner[3];  // eye space
    glm::vec3 normal[3];
    glm::vec3 facet;  // unit, outward (the winding and the mirroring taken into account)
    // Flat and gouraud: per light (bit i), whether it adds a direct term anywhere on the
    // triangle — at the face's lighting point, or at a corner. Where it adds none, its shadow
    // takes nothing away: no lookup, no ray. (Phong decides per pixel.)
    std::uint32_t litDirectly = 0;
    // The triangle shaded again, for the pixels of it that a light does not reach alike (a
    // hard shadow's, mostly): gouraud, its corners lit; flat, its face's color.
    bool relit = false;
    shade::LightReach relitReach;
    glm::vec4 relitColor[3];
    // A steady light's map query, per light (bit i) and side of the facet (0: facet, 1: −facet).
    std::uint32_t queried[2] = {0, 0};
    MapQuery query[2][shade::kMaxShadowLights];
};

bool sameReach(const shade::LightReach& a, const shade::LightReach& b) {
    if (a.dimmed != b.dimmed) return false;
    for (std::uint32_t bits = a.dimmed; bits != 0; bits &= bits - 1)
        if (a.fraction[std::countr_zero(bits)] != b.fraction[std::countr_zero(bits)]) return false;
    return true;
}

void cornersOf(const raster::DrawData& draw, const raster::SetupTriangle& t,
               const raster::RasterState& state, std::size_t lights, TriangleCorners& c) {
    const Shading shading = state.shading;
    c.record = &t;
    c.relit = false;
    c.queried[0] = c.queried[1] = 0;
    const glm::uvec3 v = draw.triangles[t.source];
    for (int k = 0; k < 3; ++k) c.corner[k] = draw.eyePosition[v[k]];
    // The facet's outward normal, and where flat shading lights the face (raster::faceColor).
    const shade::FacePoint face =
        shade::facePoint(c.corner[0], c.corner[1], c.corner[2], draw.mirrored[t.source] != 0, false,
                         state.flatLighting);
    c.facet = face.normal;
    const bool fromBehind = t.backFacing && draw.twoSided;
    for (int k = 0; k < 3; ++k)
        c.normal[k] = shading == Shading::flat ? (fromBehind ? -c.facet : c.facet)
                      : fromBehind             ? -draw.eyeNormal[v[k]]
                                               : draw.eyeNormal[v[k]];
    c.litDirectly = 0;
    if (shading == Shading::phong) return;
    for (std::size_t l = 0; l < lights; ++l) {
        const shade::EyeLight& light = draw.lighting.lights[l];
        if (!light.castsShadows) continue;
        float distance;
        if (shading == Shading::flat) {
            if (shade::lightsDirectly(light, shade::towardLight(light, face.point, distance),
                                      c.normal[0]))
                c.litDirectly |= 1u << l;
            continue;
        }
        for (int k = 0; k < 3; ++k)
            if (shade::lightsDirectly(light, shade::towardLight(light, c.corner[k], distance),
                                      c.normal[k]))
                c.litDirectly |= 1u << l;
    }
}

// A pixel's surface point on its triangle.
struct SurfacePoint {
    glm::vec3 weights;
    glm::vec3 position;
    glm::vec3 shading;  // the shading normal there, not normalized (flat: the facet's)
    glm::vec3 facet;    // the facet's unit normal, on the shading normal's side
    bool flipped;       // facet is −TriangleCorners::facet
};

SurfacePoint surfacePointAt(const TriangleCorners& c, const raster::SetupChunk& chunk, int x, int y,
                            Shading shading) {
    const raster::SetupTriangle& t = *c.record;
    // The weights exactly as the tile rasterizer computed them at this pixel's center.
    const float dx = float(x) + 0.5f - t.originX, dy = float(y) + 0.5f - t.originY;
    float l1, l2;
    raster::screenWeights(t, dx, dy, l1, l2);
    SurfacePoint s;
    s.weights = raster::perspectiveWeights(t, chunk, 1.0f - l1 - l2, l1, l2);
    const glm::vec3 w = s.weights;
    s.position = w.x * c.corner[0] + w.y * c.corner[1] + w.z * c.corner[2];
    if (shading == Shading::flat) {
        s.shading = s.facet = c.normal[0];
        s.flipped = c.normal[0] != c.facet;
        return s;
    }
    // Only signs are asked of it (which side of the facet, whether a light faces it): it is
    // normalized only for a pixel shaded again (unitShading).
    const glm::vec3 n = w.x * c.normal[0] + w.y * c.normal[1] + w.z * c.normal[2];
    s.shading = n != glm::vec3(0.0f) || shading == Shading::gouraud ? n : c.facet;
    s.flipped = glm::dot(c.facet, s.shading) < 0.0f;
    s.facet = s.flipped ? -c.facet : c.facet;
    return s;
}

// Phong's shading normal at the point, of unit length (the facet's where it has none).
glm::vec3 unitShading(const SurfacePoint& s) {
    const float length = glm::length(s.shading);
    return length > 0.0f ? s.shading / length : s.facet;
}

// The pixel's color shaded again with `reach`, as its mode shades it.
glm::vec4 shadeAgain(const raster::DrawData& draw, const raster::RasterState& state,
                     const raster::SetupTriangle& t, TriangleCorners& c, const SurfacePoint& s,
                     const shade::LightReach& reach) {
    const shade::SurfaceMaterial& material = draw.materials[draw.materialOf[t.source]];
    const glm::vec4* colors = draw.vertexColor.empty() ? nullptr : draw.vertexColor.data();
    const glm::uvec3 v = draw.triangles[t.source];
    if (state.shading == Shading::phong)
        return shade::evaluateLighting(
            draw.lighting, shade::materialAt(material, colors, v, s.weights, draw.lighting),
            s.position, unitShading(s), &reach);
    if (!c.relit || !sameReach(c.relitReach, reach)) {
        if (state.shading == Shading::flat) {
            c.relitColor[0] =
                raster::faceColor(draw, state.flatLighting, t.source, t.backFacing, &reach);
        } else {
            // Each corner lit as the vertex stage lit it, but for the shadowed lights.
            for (int k = 0; k < 3; ++k) {
                const glm::vec3 corner(k == 0, k == 1, k == 2);  // its own weights
                c.relitColor[k] = shade::evaluateLighting(
                    draw.lighting, shade::materialAt(material, colors, v, corner, draw.lighting),
                    c.corner[k], c.normal[k], &reach);
            }
        }
        c.relit = true;
        c.relitReach = reach;
    }
    if (state.shading == Shading::flat) return c.relitColor[0];
    // Interpolated as the gouraud shader interpolates.
    const glm::vec3 w = s.weights;
    return w.x * c.relitColor[0] + w.y * c.relitColor[1] + w.z * c.relitColor[2];
}

// Asks for what pixel i (of a row ending at `end`) will read: on a dense mesh nearly every
// pixel has a triangle of its own, its record and corners anywhere in memory. The record and
// the triangle's corner indices well ahead (kFar), its corners' positions and normals nearer
// (kNear: by then the indices have come). Nothing for a pixel of the triangle before it.
constexpr std::size_t kFar = 24, kNear = 10;

// The triangle at pixel i (i > 0) when it is another than the pixel before's, or kNoSurface.
[[gnu::always_inline]] inline std::uint32_t newTriangleAt(const raster::SurfaceIds& ids,
                                                          std::size_t i, std::size_t end) {
    if (i >= end) return raster::SurfaceIds::kNoSurface;
    const std::uint32_t triangle = ids.triangle[i];
    return triangle == ids.triangle[i - 1] ? raster::SurfaceIds::kNoSurface : triangle;
}

[[gnu::always_inline]] inline void prefetchRecord(const raster::DrawData& draw,
                                                  const raster::SurfaceIds& ids, std::size_t i,
                                                  std::size_t end) {
    const std::uint32_t triangle = newTriangleAt(ids, i, end);
    if (triangle == raster::SurfaceIds::kNoSurface) return;
    ids.prefetchRecord(ids.record[i]);
    __builtin_prefetch(&draw.triangles[triangle]);
}

[[gnu::always_inline]] inline void prefetchCorners(const raster::DrawData& draw,
                                                   const raster::SurfaceIds& ids, std::size_t i,
                                                   std::size_t end) {
    const std::uint32_t triangle = newTriangleAt(ids, i, end);
    if (triangle == raster::SurfaceIds::kNoSurface) return;
    const glm::uvec3 v = draw.triangles[triangle];
    for (int k = 0; k < 3; ++k) {
        __builtin_prefetch(&draw.eyePosition[v[k]]);
        if (!draw.eyeNormal.empty()) __builtin_prefetch(&draw.eyeNormal[v[k]]);
    }
}

// Pixel i's prefetches, once a run of covered pixels is under way.
[[gnu::always_inline]] inline void prefetchAhead(const raster::DrawData& draw,
                                                 const raster::SurfaceIds& ids, std::size_t i,
                                                 std::size_t end) {
    prefetchRecord(draw, ids, i + kFar, end);
    prefetchCorners(draw, ids, i + kNear, end);
}

// At the start of a run, what the pixels before it would have asked for.
void prefetchRunStart(const raster::DrawData& draw, const raster::SurfaceIds& ids, std::size_t i,
                      std::size_t end) {
    for (std::size_t k = 1; k <= kNear; ++k) prefetchCorners(draw, ids, i + k, end);
    for (std::size_t k = kNear + 1; k <= kFar; ++k) prefetchRecord(draw, ids, i + k, end);
}

}  // namespace

void ShadowPass::buildOccluders(const raster::DrawData& draw) {
    if (draw.translucent.empty()) {
        occluders_.build(draw.eyePosition.data(), draw.eyePosition.size(), draw.triangles.data(),
                         draw.triangles.size());
        return;
    }
    // Translucent surfaces cast no shadow: the rays meet only the opaque ones.
    opaque_.clear();
    for (std::size_t t = 0; t < draw.triangles.size(); ++t)
        if (!draw.translucent[t]) opaque_.push_back(draw.triangles[t]);
    occluders_.build(draw.eyePosition.data(), draw.eyePosition.size(), opaque_.data(),
                     opaque_.size());
}

void ShadowPass::resolve(const raster::DrawData& draw, const raster::SurfaceIds& ids,
                         const raster::RasterState& state, const ShadowOptions& options,
                         const raster::RenderTarget& target) {
    const bool exact = options.method == ShadowMethod::exact;
    const std::size_t lights =
        std::min<std::size_t>(draw.lighting.lights.size(), shade::kMaxShadowLights);
    // A steady light's query is asked once per triangle and side (and its slope's root and
    // division with it), not per pixel.
    std::uint32_t steady = 0;
    if (!exact)
        for (std::size_t l = 0; l < lights; ++l)
            if (maps_.steady(int(l))) steady |= 1u << l;
    auto mapQuery = [&](TriangleCorners& c, const SurfacePoint& s, int l, glm::vec3 p,
                        glm::vec3 toLight) {
        if (!(steady >> l & 1u)) return maps_.query(l, p, s.facet, toLight);
        const int side = s.flipped ? 1 : 0;
        if (!(c.queried[side] >> l & 1u)) {
            c.query[side][l] = maps_.query(l, p, s.facet, toLight);
            c.queried[side] |= 1u << l;
        }
        return c.query[side][l];
    };
    // By whole rows: the item buffer and the image are read as the streams they are stored in.
    tbb::parallel_for(tbb::blocked_range<int>(0, target.height, kRows), [&](const auto& band) {
        TriangleCorners corners;
        const int x0 = 0, x1 = target.width;
        for (int y = band.begin(); y < band.end(); ++y) {
            const std::size_t row = std::size_t(y) * target.width, end = row + x1;
            bool inRun = false;
            for (int x = x0; x < x1; ++x) {
                const std::size_t i = row + x;
                // Most of an image may be background: passed over without asking ahead.
                if (ids.triangle[i] == raster::SurfaceIds::kNoSurface) {
                    inRun = false;
                    continue;
                }
                if (inRun) {
                    prefetchAhead(draw, ids, i, end);
                } else {
                    prefetchRunStart(draw, ids, i, end);
                    inRun = true;
                }
                const std::uint32_t record = ids.record[i];
                const raster::SetupTriangle& t = ids.recordAt(record);
                if (corners.record != &t) cornersOf(draw, t, state, lights, corners);
                const SurfacePoint s =
                    surfacePointAt(corners, ids.chunkOf(record), x, y, state.shading);
                // Off the facets toward the smooth surface the normals describe: a point near
                // the terminator of a coarse curved mesh is not shadowed by its neighbors.
                const glm::vec3 lifted =
                    liftToSmoothSurface(corners.corner, corners.normal, s.weights, s.position);
                // An exact ray leaves from there, pushed off the facet by ulps.
                const glm::vec3 origin = exact ? pushOffSurface(lifted, s.facet) : lifted;
                shade::LightReach reach;
                for (std::size_t l = 0; l < lights; ++l) {
                    const shade::EyeLight& light = draw.lighting.lights[l];
                    if (!light.castsShadows) continue;
                    float distance;
                    const glm::vec3 toLight = shade::towardLight(light, s.position, distance);
                    // A light that adds no direct term here has nothing to shadow: phong asks
                    // at the pixel, flat and gouraud of the triangle.
                    if (state.shading == Shading::phong
                            ? !shade::lightsDirectly(light, toLight, s.shading)
                            : !(corners.litDirectly >> l & 1u))
                        continue;
                    float f;
                    if (exact) {
                        f = occluders_.occluded(origin, light.position, light.positional) ? 0.0f
                                                                                          : 1.0f;
                    } else {
                        f = maps_.reach(mapQuery(corners, s, int(l), lifted, toLight), lifted);
                    }
                    if (f < 1.0f) reach.dim(int(l), f);
                }
                if (!reach.dimmed) continue;
                glm::vec4 c = shadeAgain(draw, state, t, corners, s, reach);
                if (const raster::DrawData::MaterialTexture* texture = draw.textureOf(t.source))
                    c = raster::TexelLookup(draw, ids.chunkOf(record), t, *texture, draw.bottomRow)
                            .modulate(c, x, y);
                std::uint8_t* out = &target.rgba[i * 4];
                out[0] = raster::toUnorm8(c.r);
                out[1] = raster::toUnorm8(c.g);
                out[2] = raster::toUnorm8(c.b);
            }
        }
    });
}

}  // namespace facet::shadow
