#include "shadow/shadow_maps.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "raster/clip.hpp"
#include "raster/fixed_point.hpp"
#include "raster/viewport.hpp"
#include "shade/lighting.hpp"

namespace facet::shadow {
namespace {

// The bias, in texels of the map at the point (none of it a scene's constant). The point is
// moved out along its facet's normal by half a texel, then toward the light by half a texel
// plus as much as a surface at its slope can rise within a texel's half diagonal and the
// filter's radius: tan θ·(√2/2 + radius), θ between the normal and the light, tan θ capped
// where the light grazes the surface. Measured (shadow_image_test): a quarter-texel normal
// offset leaves acne on a coarse sphere in flat mode; a whole texel makes maps disagree with
// exact shadows on 1.1% of the 2CylinderEngine's pixels (0.6% with half).
constexpr float kNormalOffsetTexels = 0.5f;
constexpr float kConstantTexels = 0.5f;
constexpr float kSlopeTexels = 0.7072f;
constexpr float kMaxSlope = 16.0f;
// Spot lights with a wider cone than this get a cube: a perspective map's texels grow without
// bound toward a 180° field of view.
constexpr float kMaxSpotMapCutoff = 60.0f;

float inf() {
    return std::numeric_limits<float>::infinity();
}

struct Bounds {
    glm::vec3 min{inf()}, max{-inf()};
    void add(glm::vec3 p) { min = glm::min(min, p), max = glm::max(max, p); }
    void add(const Bounds& b) { min = glm::min(min, b.min), max = glm::max(max, b.max); }
    bool empty() const { return !(min.x <= max.x); }
};

// The eye-space points of `depth` that a surface was drawn at, each mapped by the affine
// `toSpace` and gathered by `add` into per-thread partial results that `join` merges. (One
// matrix from the window to that space: a 2-megapixel frame pays for one product a pixel.)
template <class Result, class Add>
Result reduceReceivers(const raster::DrawData& draw, const float* depth, int width, int height,
                       const glm::mat4& toSpace, Result identity, Add add) {
    const glm::mat4 toEye = toSpace * glm::inverse(draw.projection);
    return tbb::parallel_reduce(
        tbb::blocked_range<int>(0, height, 16), identity,
        [&](const tbb::blocked_range<int>& rows, Result r) {
            for (int y = rows.begin(); y != rows.end(); ++y) {
                const float ndcY = 1.0f - 2.0f * (float(y) + 0.5f) / float(height);
                for (int x = 0; x < width; ++x) {
                    const float z = depth[std::size_t(y) * width + x];
                    if (!(z < 1.0f)) continue;
                    const float ndcX = 2.0f * (float(x) + 0.5f) / float(width) - 1.0f;
                    const glm::vec4 e = toEye * glm::vec4(ndcX, ndcY, 2.0f * z - 1.0f, 1.0f);
                    add(r, glm::vec3(e) / e.w);
                }
            }
            return r;
        },
        [](Result a, const Result& b) {
            a.join(b);
            return a;
        });
}

// A unit vector perpendicular to `axis`, for a view's up.
glm::vec3 upFor(glm::vec3 axis) {
    return std::fabs(axis.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
}

// The largest z of every vertex's position mapped by `view`: how near the light the nearest
// caster is. (Only that row of the product, summed in the order glm sums a whole one.)
float nearestCaster(const raster::DrawData& draw, const glm::mat4& view) {
    const auto& eye = draw.eyePosition;
    const glm::vec4 row(view[0].z, view[1].z, view[2].z, view[3].z);
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, eye.size(), 16384), -inf(),
        [&](const tbb::blocked_range<std::size_t>& range, float nearest) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                const glm::vec3 p = eye[i];
                nearest = std::max(nearest, (row.x * p.x + row.y * p.y) + (row.z * p.z + row.w));
            }
            return nearest;
        },
        [](float a, float b) { return std::max(a, b); });
}

struct ReceiverBounds {
    Bounds b;
    void join(const ReceiverBounds& o) { b.add(o.b); }
};

float distanceToSegment(glm::vec3 p, glm::vec3 a, glm::vec3 b) {
    const glm::vec3 ab = b - a;
    const float length2 = glm::dot(ab, ab);
    const float t = length2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / length2, 0.0f, 1.0f) : 0.0f;
    return glm::length(p - (a + t * ab));
}

float distanceToTriangle(glm::vec3 p, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float n2 = glm::dot(n, n);
    if (n2 > 0.0f) {
        // Straight to the plane, when p projects inside the triangle.
        const float d = glm::dot(p - a, n);
        const glm::vec3 q = p - (d / n2) * n;
        if (glm::dot(glm::cross(b - a, q - a), n) >= 0.0f &&
            glm::dot(glm::cross(c - b, q - b), n) >= 0.0f &&
            glm::dot(glm::cross(a - c, q - c), n) >= 0.0f)
            return std::abs(d) / std::sqrt(n2);
    }
    return std::min(
        {distanceToSegment(p, a, b), distanceToSegment(p, b, c), distanceToSegment(p, c, a)});
}

// The distance from `origin` of the nearest surface: where a perspective map's near plane may
// lie (a large face near a light is nearer than any of its corners). Each triangle is first
// bounded by the sphere around its centroid; only those that could be nearer are measured.
float nearestSurfaceDistance(const raster::DrawData& draw, glm::vec3 origin) {
    const auto& eye = draw.eyePosition;
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, draw.triangles.size(), 16384), inf(),
        [&](const tbb::blocked_range<std::size_t>& range, float nearest) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                const glm::uvec3 t = draw.triangles[i];
                const glm::vec3 a = eye[t.x], b = eye[t.y], c = eye[t.z];
                const glm::vec3 m = (a + b + c) / 3.0f;
                const float r = std::sqrt(std::max(
                    {glm::dot(a - m, a - m), glm::dot(b - m, b - m), glm::dot(c - m, c - m)}));
                if (!(glm::length(m - origin) - r < nearest)) continue;
                const float d = distanceToTriangle(origin, a, b, c);
                if (std::isfinite(d)) nearest = std::min(nearest, d);
            }
            return nearest;
        },
        [](float a, float b) { return std::min(a, b); });
}

// Per cube face (+x, −x, +y, −y, +z, −z of eye space), whether a seen point lies in it, and the
// farthest seen point from the light.
struct CubeReceivers {
    glm::vec3 origin;
    std::array<bool, 6> seen{};
    float farthest = 0.0f;
    void join(const CubeReceivers& o) {
        for (int f = 0; f < 6; ++f) seen[f] = seen[f] || o.seen[f];
        farthest = std::max(farthest, o.farthest);
    }
};

int cubeFace(glm::vec3 d) {
    const glm::vec3 a = glm::abs(d);
    if (a.x >= a.y && a.x >= a.z) return d.x >= 0.0f ? 0 : 1;
    if (a.y >= a.z) return d.y >= 0.0f ? 2 : 3;
    return d.z >= 0.0f ? 4 : 5;
}

const glm::vec3 kCubeAxes[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};

// Where a perspective map looks from `origin` along `axis`, over a field of view whose half
// angle has tangent `halfTan`, between distances near and far.
ShadowMap perspectiveMap(glm::vec3 origin, glm::vec3 axis, float halfTan, float near, float far,
                         int size) {
    ShadowMap m;
    m.perspective = true;
    m.origin = origin;
    m.axis = axis;
    m.size = size;
    m.texel = 2.0f * halfTan / float(size);
    const glm::mat4 view = glm::lookAt(origin, origin + axis, upFor(axis));
    m.eyeToClip = glm::perspective(2.0f * std::atan(halfTan), 1.0f, near, far) * view;
    return m;
}

}  // namespace

int defaultShadowMapSize(int width, int height) {
    return int(std::clamp(std::bit_ceil(unsigned(std::max(width, height))), 1024u, 8192u));
}

void ShadowMaps::plan(const raster::DrawData& draw, const float* depth, int width, int height,
                      const ShadowOptions& options) {
    maps_.clear();
    first_.assign(draw.lighting.lights.size(), -1);
    cube_.assign(draw.lighting.lights.size(), 0);
    softness_ = options.softness;
    const int size = options.mapSize > 0 ? options.mapSize : defaultShadowMapSize(width, height);
    // Texels kept beyond what must be covered: the filter's reach and a rounding margin.
    const float margin = 2.0f + std::ceil(softness_);

    for (std::size_t i = 0; i < draw.lighting.lights.size() && i < shade::kMaxShadowLights; ++i) {
        const shade::EyeLight& light = draw.lighting.lights[i];
        if (!light.castsShadows) continue;
        if (!light.positional) {
            // Orthographic, looking along −L: across, the seen points; along, from past every
            // caster to the farthest seen point.
            const glm::vec3 toLight = light.position;
            const glm::mat4 view = glm::lookAt(glm::vec3(0.0f), -toLight, upFor(toLight));
            const ReceiverBounds seen =
                reduceReceivers(draw, depth, width, height, view, ReceiverBounds{},
                                [](ReceiverBounds& r, glm::vec3 p) { r.b.add(p); });
            if (seen.b.empty()) continue;
            const glm::vec3 extent = seen.b.max - seen.b.min;
            const float across = std::max({extent.x, extent.y, 1e-6f * glm::length(seen.b.max)});
            // The margin in texels of the map it widens: t = (across + 2·margin·t) / size.
            const float texel = across / (float(size) - 2.0f * margin);
            const glm::vec2 center = 0.5f * (glm::vec2(seen.b.min) + glm::vec2(seen.b.max));
            const float half = 0.5f * float(size) * texel;
            // The view looks along −z: nearer the light is larger z.
            const float nearest = std::max(nearestCaster(draw, view), seen.b.max.z);
            const float depthPad = 4.0f * texel + 1e-4f * (nearest - seen.b.min.z);
            ShadowMap m;
            m.light = int(i);
            m.size = size;
            m.texel = texel;
            m.eyeToClip =
                glm::ortho(center.x - half, center.x + half, center.y - half, center.y + half,
                           -(nearest + depthPad), -(seen.b.min.z - depthPad)) *
                view;
            first_[i] = int(maps_.size());
            maps_.push_back(std::move(m));
            continue;
        }
        const float nearestCaster = nearestSurfaceDistance(draw, light.position);
        if (!std::isfinite(nearestCaster)) continue;
        CubeReceivers seen =
            reduceReceivers(draw, depth, width, height, glm::mat4(1.0f),
                            CubeReceivers{light.position}, [](CubeReceivers& r, glm::vec3 p) {
                                const glm::vec3 d = p - r.origin;
                                r.seen[cubeFace(d)] = true;
                                r.farthest = std::max(r.farthest, glm::length(d));
                            });
        if (seen.farthest == 0.0f) continue;
        const float far = 1.01f * seen.farthest;
        const float near = std::max(0.5f * nearestCaster, 1e-5f * far);
        if (light.spot && light.spotCosCutoff >= std::cos(glm::radians(kMaxSpotMapCutoff))) {
            // The cone, widened by the margin.
            const float halfTan =
                std::tan(std::acos(light.spotCosCutoff)) * (1.0f + 2.0f * margin / float(size)) +
                2.0f * margin / float(size);
            first_[i] = int(maps_.size());
            maps_.push_back(
                perspectiveMap(light.position, light.spotDirection, halfTan, near, far, size));
            maps_.back().light = int(i);
            continue;
        }
        // A cube, its faces widened by the margin so that a filter near a face's edge stays on
        // the face; faces no seen point lies in are left empty.
        first_[i] = int(maps_.size());
        cube_[i] = 1;
        const float halfTan = 1.0f + 4.0f * margin / float(size);
        for (int f = 0; f < 6; ++f) {
            ShadowMap m = perspectiveMap(light.position, kCubeAxes[f], halfTan, near, far, size);
            m.light = int(i);
            if (!seen.seen[f]) m.size = 0;
            maps_.push_back(std::move(m));
        }
    }
    if (depth_.size() < maps_.size()) depth_.resize(maps_.size());
    for (std::size_t k = 0; k < maps_.size(); ++k) {
        depth_[k].resize(std::size_t(maps_[k].size) * maps_[k].size);
        maps_[k].depth = depth_[k].data();
    }
    dropsFor_ = -1;
}

namespace {

// What a depth-only surface pass reads of the vertices and triangles besides the triangles'
// corners: all that differs between the camera's view and a map's.
void swapProjection(raster::DrawData& a, raster::DrawData& b) {
    a.clip.swap(b.clip);
    a.outcode.swap(b.outcode);
    a.window.swap(b.window);
    a.dropFaces.swap(b.dropFaces);
    std::swap(a.guardX, b.guardX);
    std::swap(a.guardY, b.guardY);
}

}  // namespace

void ShadowMaps::project(std::size_t k, raster::DrawData& draw, const ClosedCasters& closed) {
    unproject(draw);
    const ShadowMap& m = maps_[k];
    if (m.light != dropsFor_) {
        const shade::EyeLight& light = draw.lighting.lights[std::size_t(m.light)];
        closed.facesToDrop(glm::vec4(light.position, light.positional ? 1.0f : 0.0f),
                           seen_.dropFaces);
        dropsFor_ = m.light;
    }
    const std::size_t n = draw.eyePosition.size();
    seen_.clip.resize(n);
    seen_.outcode.resize(n);
    seen_.window.resize(n);
    seen_.guardX = 1.0f + 2.0f * raster::kGuardBand / float(m.size);
    seen_.guardY = seen_.guardX;
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const auto& range) {
        for (std::size_t v = range.begin(); v != range.end(); ++v) {
            const glm::vec4 c = m.eyeToClip * glm::vec4(draw.eyePosition[v], 1.0f);
            seen_.clip[v] = c;
            seen_.outcode[v] = raster::projectVertex(c, seen_.guardX, seen_.guardY, m.size, m.size,
                                                     seen_.window[v]);
        }
    });
    swapProjection(draw, seen_);
    swapped_ = true;
}

void ShadowMaps::unproject(raster::DrawData& draw) {
    if (swapped_) swapProjection(draw, seen_);
    swapped_ = false;
}

raster::RenderTarget ShadowMaps::target(std::size_t k) {
    ShadowMap& m = maps_[k];
    raster::RenderTarget t;
    t.width = m.size;
    t.height = m.size;
    t.depth = m.depth;
    return t;
}

bool ShadowMaps::steady(int light) const {
    const int first = first_[std::size_t(light)];
    return first < 0 || (!cube_[std::size_t(light)] && !maps_[std::size_t(first)].perspective);
}

MapQuery ShadowMaps::query(int light, glm::vec3 p, glm::vec3 facet, glm::vec3 toLight) const {
    MapQuery q;
    const int first = first_[std::size_t(light)];
    if (first < 0) return q;
    const ShadowMap& m = maps_[std::size_t(
        first + (cube_[std::size_t(light)] ? cubeFace(p - maps_[first].origin) : 0))];
    if (m.size == 0) return q;
    const float texel = m.perspective ? m.texel * glm::dot(p - m.origin, m.axis) : m.texel;
    const float c = glm::dot(facet, toLight);
    const float slope =
        c > 0.0f ? std::min(std::sqrt(std::max(0.0f, 1.0f - c * c)) / c, kMaxSlope) : kMaxSlope;
    q.map = &m;
    q.normalOffset = facet * (kNormalOffsetTexels * texel);
    q.lightOffset = toLight * (texel * (kConstantTexels + (kSlopeTexels + softness_) * slope));
    return q;
}

float ShadowMaps::reach(const MapQuery& query, glm::vec3 p) const {
    if (!query.map) return 1.0f;
    const ShadowMap& m = *query.map;
    const glm::vec3 q = p + query.normalOffset + query.lightOffset;
    glm::vec3 ndc;
    if (m.perspective) {
        const glm::vec4 clip = m.eyeToClip * glm::vec4(q, 1.0f);
        if (!(clip.w > 0.0f)) return 1.0f;
        ndc = glm::vec3(clip) / clip.w;
    } else {
        // An orthographic map's w is 1 exactly (its bottom row is 0, 0, 0, 1): no division.
        // (Summed in the order glm sums the product.)
        const glm::mat4& a = m.eyeToClip;
        ndc = (glm::vec3(a[0]) * q.x + glm::vec3(a[1]) * q.y) +
              (glm::vec3(a[2]) * q.z + glm::vec3(a[3]));
    }
    const float x = (ndc.x + 1.0f) * 0.5f * float(m.size);
    const float y = (1.0f - ndc.y) * 0.5f * float(m.size);
    const float z = (ndc.z + 1.0f) * 0.5f;
    if (!(x >= 0.0f && y >= 0.0f && x < float(m.size) && y < float(m.size))) return 1.0f;
    const int cx = int(x), cy = int(y);
    auto lit = [&](int tx, int ty) {
        tx = std::clamp(tx, 0, m.size - 1), ty = std::clamp(ty, 0, m.size - 1);
        const float stored = m.depth[std::size_t(ty) * m.size + tx];
        return stored >= 1.0f || z <= stored;
    };
    if (softness_ <= 0.0f) return lit(cx, cy) ? 1.0f : 0.0f;
    // Percentage-closer filtering over a disk of the softness's radius, its rim antialiased.
    const int r = int(std::ceil(softness_));
    float total = 0.0f, reached = 0.0f;
    for (int j = -r; j <= r; ++j)
        for (int i = -r; i <= r; ++i) {
            const float w =
                std::clamp(softness_ + 0.5f - std::sqrt(float(i * i + j * j)), 0.0f, 1.0f);
            if (w == 0.0f) continue;
            total += w;
            if (lit(cx + i, cy + j)) reached += w;
        }
    return reached / total;
}

}  // namespace facet::shadow
