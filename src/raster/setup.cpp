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

// What decides whether a triangle is drawn at all, where most of a dense mesh's end: its facing
// (culled) and the box of pixel centers it could hold (most hold none). Kept inline in the
// setup loop.
struct Kept {
    std::int64_t area;  // twice the signed area in fixed point, y down
    std::int32_t minX, minY, maxX, maxY;
};

inline bool keptOf(const RasterState& state, const TileGrid& grid, std::uint8_t drop,
                   const WindowVertex& v0, const WindowVertex& v1, const WindowVertex& v2,
                   Kept& kept) {
    // Negative area means counter-clockwise in GL's y-up window, which is GL's front face.
    // The snapped corners, widened: their products need 64 bits.
    const std::int64_t x0 = v0.x, x1 = v1.x, x2 = v2.x, y0 = v0.y, y1 = v1.y, y2 = v2.y;
    kept.area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    if (kept.area == 0) return false;
    const bool backFacing = kept.area > 0;
    if (backFacing ? state.cullBackFaces || drop == kDropBackFacing : drop == kDropFrontFacing)
        return false;
    // Pixels with a sample (their centers, i + ½, unless multisampled) in the fixed-point
    // bounding box, clamped to the viewport (an arithmetic shift is the floor of a division by
    // kSubpixelOne).
    const std::int64_t minFx = std::min({x0, x1, x2}), maxFx = std::max({x0, x1, x2});
    const std::int64_t minFy = std::min({y0, y1, y2}), maxFy = std::max({y0, y1, y2});
    const SampleBox& in = grid.samples;
    kept.minX = std::int32_t(
        std::max<std::int64_t>(0, (minFx - in.highX + kSubpixelOne - 1) >> kSubpixelBits));
    kept.minY = std::int32_t(
        std::max<std::int64_t>(0, (minFy - in.highY + kSubpixelOne - 1) >> kSubpixelBits));
    kept.maxX =
        std::int32_t(std::min<std::int64_t>(grid.width - 1, (maxFx - in.lowX) >> kSubpixelBits));
    kept.maxY =
        std::int32_t(std::min<std::int64_t>(grid.height - 1, (maxFy - in.lowY) >> kSubpixelBits));
    return kept.minX <= kept.maxX && kept.minY <= kept.maxY;
}

// The record of a triangle keptOf keeps.
void setupOne(const TileGrid& grid, std::uint32_t source, const Kept& kept, const WindowVertex& v0,
              const WindowVertex& v1, const WindowVertex& v2, const std::array<glm::vec3, 3>* bary,
              const DirectDepth& direct, SetupChunk& chunk) {
    const WindowVertex* const v[3] = {&v0, &v1, &v2};
    const std::int64_t x[3] = {v0.x, v1.x, v2.x}, y[3] = {v0.y, v1.y, v2.y};
    const std::int64_t area = kept.area;
    const bool backFacing = area > 0;
    SetupTriangle t;
    t.minX = kept.minX, t.minY = kept.minY, t.maxX = kept.maxX, t.maxY = kept.maxY;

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
    double ex1 = double(v[1]->fx) - v[0]->fx, ey1 = double(v[1]->fy) - v[0]->fy;
    double ex2 = double(v[2]->fx) - v[0]->fx, ey2 = double(v[2]->fy) - v[0]->fy;
    double det = ex1 * ey2 - ex2 * ey1;
    if (det == 0.0) {  // flat before snapping only: fall back on the snapped corners
        ex1 = double(x[1] - x[0]) / kSubpixelOne, ey1 = double(y[1] - y[0]) / kSubpixelOne;
        ex2 = double(x[2] - x[0]) / kSubpixelOne, ey2 = double(y[2] - y[0]) / kSubpixelOne;
        det = ex1 * ey2 - ex2 * ey1;
    }
    t.originX = v[0]->fx;
    t.originY = v[0]->fy;
    const double invDet = 1.0 / det;
    t.l1dx = float(ey2 * invDet);
    t.l1dy = float(-ex2 * invDet);
    t.l2dx = float(-ey1 * invDet);
    t.l2dy = float(ex1 * invDet);
    t.z0 = v[0]->z;
    t.dz1 = v[1]->z - v[0]->z;
    t.dz2 = v[2]->z - v[0]->z;
    if (drawnDirectly(t, direct)) {
        drawDepthDirectly(t, direct);
        return;
    }
    for (int k = 0; k < 3; ++k) t.invW[k] = v[k]->invW;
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

// A triangle that a clip plane cuts (or that lies beyond the guard band), set up as the fan of
// its clipped polygon; each piece carries its corners' barycentrics in the original triangle,
// so attributes still come from the original vertices. Out of the setup loop, which its
// polygon's room would crowd out of registers.
[[gnu::noinline]] void setupClipped(const DrawData& draw, const RasterState& state,
                                    const TileGrid& grid, std::uint32_t source, std::uint8_t drop,
                                    const glm::uvec3& tri, const DirectDepth& direct,
                                    SetupChunk& chunk) {
    ClipPolygon polygon;
    const ClipResult result =
        clipTriangle(draw.clipPosition(tri.x), draw.clipPosition(tri.y), draw.clipPosition(tri.z),
                     draw.guardX, draw.guardY, polygon);
    if (result == ClipResult::outside) return;
    WindowVertex window[9];
    bool ok = true;
    for (int i = 0; i < polygon.count; ++i)
        ok &= toWindow(polygon.vertices[i].clip, grid.width, grid.height, window[i]);
    if (!ok) return;
    for (int i = 1; i + 1 < polygon.count; ++i) {
        Kept kept;
        if (!keptOf(state, grid, drop, window[0], window[i], window[i + 1], kept)) continue;
        const std::array<glm::vec3, 3> bary = {polygon.vertices[0].bary, polygon.vertices[i].bary,
                                               polygon.vertices[i + 1].bary};
        setupOne(grid, source, kept, window[0], window[i], window[i + 1], &bary, direct, chunk);
    }
}

// Flat shading's color of each of the chunk's records, the faces lit a block at a time in
// SIMD lanes (shade/light_fragments.hpp), each block of one material: as faceColor lights them.
void lightFaces(const DrawData& draw, FlatLighting at, SetupChunk& chunk) {
    chunk.flatColors.resize(chunk.triangles.size());
    const bool anyColors = !draw.vertexColor.empty();
    shade::inMaterialBlocks(
        0, chunk.triangles.size(),
        // (blocks of faces with a vertex color apart from those without: bit 31)
        [&](std::size_t i) {
            const std::uint32_t t = chunk.triangles[i].source;
            const bool colored = anyColors && faceVertexColor(draw, at, t).a >= 0.0f;
            return draw.materialOf[t] | (colored ? 1u << 31 : 0u);
        },
        [&](std::size_t i, shade::PointBlock& block, std::size_t k) {
            const SetupTriangle& t = chunk.triangles[i];
            const glm::uvec3 tri = draw.triangles[t.source];
            const shade::FacePoint face = shade::facePoint(
                draw.eyePosition[tri.x], draw.eyePosition[tri.y], draw.eyePosition[tri.z],
                draw.mirrored[t.source] != 0, t.backFacing && draw.twoSided, at);
            block.px[k] = face.point.x, block.py[k] = face.point.y, block.pz[k] = face.point.z;
            block.nx[k] = face.normal.x, block.ny[k] = face.normal.y, block.nz[k] = face.normal.z;
            if (!anyColors) return;
            const glm::vec4 c = faceVertexColor(draw, at, t.source);
            block.cr[k] = c.r, block.cg[k] = c.g, block.cb[k] = c.b;
        },
        [&](std::size_t first, std::size_t count, std::uint32_t key, shade::PointBlock& block) {
            const bool colored = key >> 31;
            const shade::SurfaceMaterial& m = draw.materials[key & ~(1u << 31)];
            shade::lightPoints(draw.lighting, m, block, count, colored);
            for (std::size_t k = 0; k < count; ++k) {
                const float alpha =
                    colored ? faceVertexColor(draw, at, chunk.triangles[first + k].source).a
                            : m.alpha;
                chunk.flatColors[first + k] = {block.r[k], block.g[k], block.b[k],
                                               std::clamp(alpha, 0.0f, 1.0f)};
            }
        });
}

}  // namespace

glm::vec4 faceVertexColor(const DrawData& draw, FlatLighting at, std::uint32_t t) {
    if (draw.vertexColor.empty()) return shade::kNoVertexColor;
    const glm::uvec3 tri = draw.triangles[t];
    const glm::vec4 last = draw.vertexColor[tri.z];
    if (at == FlatLighting::provokingVertex || last.a < 0.0f) return last;
    return (draw.vertexColor[tri.x] + draw.vertexColor[tri.y] + last) / 3.0f;
}

glm::vec4 faceColor(const DrawData& draw, FlatLighting at, std::uint32_t t, bool backFacing,
                    const shade::LightReach* reach) {
    const glm::uvec3 tri = draw.triangles[t];
    const shade::SurfaceMaterial& m = draw.materials[draw.materialOf[t]];
    const glm::vec4 c = faceVertexColor(draw, at, t);
    return shade::lightFace(draw.lighting, c.a >= 0.0f ? shade::withColor(m, c, draw.lighting) : m,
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
    const bool drops = !draw.dropFaces.empty();
    // Translucent triangles are the blend pass's; with none, every triangle is opaque.
    if (state.subset == TriangleSubset::translucent && draw.translucent.empty()) return;
    const bool chooses = state.subset != TriangleSubset::all && !draw.translucent.empty();
    const std::uint8_t wanted = state.subset == TriangleSubset::translucent ? 1 : 0;
    // The arrays in locals: a record stored could alias anything, and the compiler would fetch
    // them from `draw` again for every triangle.
    const glm::uvec3* const triangles = draw.triangles.data();
    const WindowVertex* const window = draw.window.data();
    const std::uint32_t* const outcode = draw.outcode.data();
    const std::uint8_t* const dropFaces = draw.dropFaces.data();
    for (std::size_t t = begin; t < end; ++t) {
        if (chooses && draw.translucent[t] != wanted) continue;
        if (t + kCornersAhead < end && !(drops && dropFaces[t + kCornersAhead] == kDropTriangle)) {
            // The corners of a triangle ahead: a mesh's vertex order may scatter them.
            const glm::uvec3 ahead = triangles[t + kCornersAhead];
            for (int k = 0; k < 3; ++k) {
                __builtin_prefetch(&window[ahead[k]]);
                __builtin_prefetch(&outcode[ahead[k]]);
            }
        }
        const std::uint8_t drop = drops ? dropFaces[t] : std::uint8_t(kKeepFaces);
        if (drop == kDropTriangle) continue;
        const glm::uvec3 tri = triangles[t];
        // The vertex stage classified every vertex against the planes: most triangles need
        // neither clipping nor their own viewport transform.
        const std::uint32_t all = outcode[tri.x] & outcode[tri.y] & outcode[tri.z];
        const std::uint32_t any = outcode[tri.x] | outcode[tri.y] | outcode[tri.z];
        if (all & kOutsideMask) continue;  // wholly beyond one plane
        if (!(any & kClipPlanes)) {
            if (any & kNoProjection) continue;
            const WindowVertex &v0 = window[tri.x], &v1 = window[tri.y], &v2 = window[tri.z];
            Kept kept;
            if (keptOf(state, grid, drop, v0, v1, v2, kept))
                setupOne(grid, std::uint32_t(t), kept, v0, v1, v2, nullptr, direct, chunk);
            continue;
        }
        setupClipped(draw, state, grid, std::uint32_t(t), drop, tri, direct, chunk);
    }
    if (state.shading == Shading::flat) lightFaces(draw, state.flatLighting, chunk);
}

}  // namespace facet::raster
