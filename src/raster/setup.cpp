#include "raster/setup.hpp"

#include <algorithm>
#include <cmath>

#include "raster/clip.hpp"
#include "raster/direct_depth.hpp"
#include "raster/fixed_point.hpp"
#include "raster/viewport.hpp"
#include "shade/gl_shading.hpp"
#include "shade/light_fragments.hpp"

namespace facet::raster {
namespace {

void setupOne(const RasterState& state, const TileGrid& grid, std::uint32_t source,
              std::uint8_t drop, const WindowVertex (&v)[3], const std::array<glm::vec3, 3>* bary,
              const DirectDepth& direct, SetupChunk& chunk) {
    // Twice the signed area in fixed point, y down: negative means counter-clockwise in GL's
    // y-up window, which is GL's front face.
    // The snapped corners, widened: their products need 64 bits.
    const std::int64_t x[3] = {v[0].x, v[1].x, v[2].x}, y[3] = {v[0].y, v[1].y, v[2].y};
    const std::int64_t area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
    if (area == 0) return;
    const bool backFacing = area > 0;
    if (backFacing ? state.cullBackFaces || drop == kDropBackFacing : drop == kDropFrontFacing)
        return;

    SetupTriangle t;
    // Pixels whose centers (i + ½) lie in the fixed-point bounding box, clamped to the viewport;
    // first, for most of a dense mesh's triangles hold no center at all.
    const std::int64_t minFx = std::min({x[0], x[1], x[2]}), maxFx = std::max({x[0], x[1], x[2]});
    const std::int64_t minFy = std::min({y[0], y[1], y[2]}), maxFy = std::max({y[0], y[1], y[2]});
    t.minX = std::int32_t(
        std::max<std::int64_t>(0, floorDiv(minFx - kHalfPixel + kSubpixelOne - 1, kSubpixelOne)));
    t.minY = std::int32_t(
        std::max<std::int64_t>(0, floorDiv(minFy - kHalfPixel + kSubpixelOne - 1, kSubpixelOne)));
    t.maxX = std::int32_t(
        std::min<std::int64_t>(grid.width - 1, floorDiv(maxFx - kHalfPixel, kSubpixelOne)));
    t.maxY = std::int32_t(
        std::min<std::int64_t>(grid.height - 1, floorDiv(maxFy - kHalfPixel, kSubpixelOne)));
    if (t.minX > t.maxX || t.minY > t.maxY) return;

    const std::int64_t sign = area > 0 ? 1 : -1;  // make every edge ≥ 0 inside
    for (int k = 0; k < 3; ++k) {
        const int from = (k + 1) % 3, to = (k + 2) % 3;
        // E(p) = (to − from) × (p − from) = a·px + b·py + c
        t.a[k] = std::int32_t(-sign * (y[to] - y[from]));
        t.b[k] = std::int32_t(sign * (x[to] - x[from]));
        t.c[k] = -(std::int64_t(t.a[k]) * x[from] + std::int64_t(t.b[k]) * y[from]);
        // The top-left rule in GL's window coordinates (y up), as llvmpipe applies it to GL
        // framebuffers: a center on a left edge (inside toward +x) or on a horizontal edge with
        // the inside toward window +y — up the image, which is −y here — belongs to the triangle.
        // In the image that is a bottom-left rule; the parity tests check ties against llvmpipe.
        const bool topLeft = t.a[k] > 0 || (t.a[k] == 0 && t.b[k] < 0);
        if (!topLeft) t.c[k] -= 1;
    }

    // The weight planes, in double: l1 = ((p−v0)×(v2−v0))/det, l2 = ((v1−v0)×(p−v0))/det.
    double ex1 = double(v[1].fx) - v[0].fx, ey1 = double(v[1].fy) - v[0].fy;
    double ex2 = double(v[2].fx) - v[0].fx, ey2 = double(v[2].fy) - v[0].fy;
    double det = ex1 * ey2 - ex2 * ey1;
    if (det == 0.0) {  // flat before snapping only: fall back on the snapped corners
        ex1 = double(x[1] - x[0]) / kSubpixelOne, ey1 = double(y[1] - y[0]) / kSubpixelOne;
        ex2 = double(x[2] - x[0]) / kSubpixelOne, ey2 = double(y[2] - y[0]) / kSubpixelOne;
        det = ex1 * ey2 - ex2 * ey1;
    }
    t.originX = v[0].fx;
    t.originY = v[0].fy;
    const double invDet = 1.0 / det;
    t.l1dx = float(ey2 * invDet);
    t.l1dy = float(-ex2 * invDet);
    t.l2dx = float(-ey1 * invDet);
    t.l2dy = float(ex1 * invDet);
    t.z0 = v[0].z;
    t.dz1 = v[1].z - v[0].z;
    t.dz2 = v[2].z - v[0].z;
    if (drawnDirectly(t, direct)) {
        drawDepthDirectly(t, direct);
        return;
    }
    for (int k = 0; k < 3; ++k) t.invW[k] = v[k].invW;
    t.source = source;
    t.backFacing = backFacing;
    t.baryIndex = -1;
    if (bary) {
        t.baryIndex = std::int32_t(chunk.barycentrics.size());
        chunk.barycentrics.push_back(*bary);
    }
    const std::uint32_t index = std::uint32_t(chunk.triangles.size());
    chunk.triangles.push_back(t);
    const int tx0 = t.minX / TileGrid::kTileSize, tx1 = t.maxX / TileGrid::kTileSize;
    const int ty0 = t.minY / TileGrid::kTileSize, ty1 = t.maxY / TileGrid::kTileSize;
    for (int ty = ty0; ty <= ty1; ++ty)
        for (int tx = tx0; tx <= tx1; ++tx) chunk.bins[ty * grid.columns + tx].push_back(index);
}

// Flat shading's color of each of the chunk's records, the faces lit a block at a time in
// SIMD lanes (shade/light_fragments.hpp), each block of one material: as faceColor lights them.
void lightFaces(const DrawData& draw, FlatLighting at, SetupChunk& chunk) {
    chunk.flatColors.resize(chunk.triangles.size());
    shade::inMaterialBlocks(
        0, chunk.triangles.size(),
        [&](std::size_t i) { return draw.materialOf[chunk.triangles[i].source]; },
        [&](std::size_t i, shade::PointBlock& block, std::size_t k) {
            const SetupTriangle& t = chunk.triangles[i];
            const glm::uvec3 tri = draw.triangles[t.source];
            const shade::FacePoint face = shade::facePoint(
                draw.eyePosition[tri.x], draw.eyePosition[tri.y], draw.eyePosition[tri.z],
                draw.mirrored[t.source] != 0, t.backFacing && draw.twoSided, at);
            block.px[k] = face.point.x, block.py[k] = face.point.y, block.pz[k] = face.point.z;
            block.nx[k] = face.normal.x, block.ny[k] = face.normal.y, block.nz[k] = face.normal.z;
        },
        [&](std::size_t first, std::size_t count, std::uint32_t material,
            shade::PointBlock& block) {
            const shade::SurfaceMaterial& m = draw.materials[material];
            shade::lightPoints(draw.lighting, m, block, count);
            const float alpha = std::clamp(m.alpha, 0.0f, 1.0f);
            for (std::size_t k = 0; k < count; ++k)
                chunk.flatColors[first + k] = {block.r[k], block.g[k], block.b[k], alpha};
        });
}

}  // namespace

glm::vec4 faceColor(const DrawData& draw, FlatLighting at, std::uint32_t t, bool backFacing,
                    const shade::LightReach* reach) {
    const glm::uvec3 tri = draw.triangles[t];
    return shade::lightFace(draw.lighting, draw.materials[draw.materialOf[t]],
                            draw.eyePosition[tri.x], draw.eyePosition[tri.y],
                            draw.eyePosition[tri.z], draw.mirrored[t] != 0,
                            backFacing && draw.twoSided, at, reach);
}

void SetupChunk::reset(std::size_t tileCount) {
    triangles.clear();
    triangles.reserve(kTrianglesPerChunk);  // once: growing there would copy it 14 times
    barycentrics.clear();
    flatColors.clear();
    bins.resize(tileCount);
    for (auto& bin : bins) bin.clear();
}

// How far ahead setup asks for triangles' corners. Measured on a 1.3M-triangle sphere at
// 1920x1080 (2 threads): 16 ahead, 26 ms to set up a shadow map's triangles, half of them
// turned away and dropped at once; 64, 22 ms (the camera's 27 → 24); 128, no better.
constexpr std::size_t kCornersAhead = 64;

void setupTriangles(const DrawData& draw, const RasterState& state, const TileGrid& grid,
                    std::size_t begin, std::size_t end, SetupChunk& chunk,
                    const DirectDepth& direct) {
    ClipPolygon polygon;
    const bool drops = !draw.dropFaces.empty();
    // Translucent triangles are the blend pass's; with none, every triangle is opaque.
    if (state.subset == TriangleSubset::translucent && draw.translucent.empty()) return;
    const bool chooses = state.subset != TriangleSubset::all && !draw.translucent.empty();
    const std::uint8_t wanted = state.subset == TriangleSubset::translucent ? 1 : 0;
    for (std::size_t t = begin; t < end; ++t) {
        if (chooses && draw.translucent[t] != wanted) continue;
        if (t + kCornersAhead < end &&
            !(drops && draw.dropFaces[t + kCornersAhead] == kDropTriangle)) {
            // The corners of a triangle ahead: a mesh's vertex order may scatter them.
            const glm::uvec3 ahead = draw.triangles[t + kCornersAhead];
            for (int k = 0; k < 3; ++k) {
                __builtin_prefetch(&draw.window[ahead[k]]);
                __builtin_prefetch(&draw.outcode[ahead[k]]);
            }
        }
        const std::uint8_t drop = drops ? draw.dropFaces[t] : std::uint8_t(kKeepFaces);
        if (drop == kDropTriangle) continue;
        const glm::uvec3 tri = draw.triangles[t];
        // The vertex stage classified every vertex against the planes: most triangles need
        // neither clipping nor their own viewport transform.
        const std::uint32_t all = draw.outcode[tri.x] & draw.outcode[tri.y] & draw.outcode[tri.z];
        const std::uint32_t any = draw.outcode[tri.x] | draw.outcode[tri.y] | draw.outcode[tri.z];
        if (all & kOutsideMask) continue;  // wholly beyond one plane
        if (!(any & kClipPlanes)) {
            if (any & kNoProjection) continue;
            const WindowVertex v[3] = {draw.window[tri.x], draw.window[tri.y], draw.window[tri.z]};
            setupOne(state, grid, std::uint32_t(t), drop, v, nullptr, direct, chunk);
            continue;
        }
        const ClipResult result =
            clipTriangle(draw.clipPosition(tri.x), draw.clipPosition(tri.y),
                         draw.clipPosition(tri.z), draw.guardX, draw.guardY, polygon);
        if (result == ClipResult::outside) continue;
        // A fan over the clipped polygon; each piece carries its corners' barycentrics in the
        // original triangle, so attributes still come from the original vertices.
        WindowVertex window[9];
        bool ok = true;
        for (int i = 0; i < polygon.count; ++i)
            ok &= toWindow(polygon.vertices[i].clip, grid.width, grid.height, window[i]);
        if (!ok) continue;
        for (int i = 1; i + 1 < polygon.count; ++i) {
            const WindowVertex v[3] = {window[0], window[i], window[i + 1]};
            const std::array<glm::vec3, 3> bary = {
                polygon.vertices[0].bary, polygon.vertices[i].bary, polygon.vertices[i + 1].bary};
            setupOne(state, grid, std::uint32_t(t), drop, v, &bary, direct, chunk);
        }
    }
    if (state.shading == Shading::flat) lightFaces(draw, state.flatLighting, chunk);
}

}  // namespace facet::raster
