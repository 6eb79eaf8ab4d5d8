// The rasterizer's coverage: exact against a slow, obviously correct reference; watertight on
// meshes; and clipping.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include <tbb/task_arena.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include <facet/mesh.hpp>
#include <facet/render.hpp>

#include "pipeline/surface_pass.hpp"
#include "raster/clip.hpp"
#include "raster/coverage.hpp"
#include "raster/setup.hpp"
#include "raster/vertex_lanes.hpp"

namespace facet {
namespace {

using raster::DrawData;
using raster::SetupChunk;
using raster::TileGrid;

constexpr int kSize = 256;  // a power of two, so fixed-point coordinates survive the float trip

TileGrid gridOf(int width, int height) {
    TileGrid g;
    g.width = width;
    g.height = height;
    g.columns = (width + TileGrid::kTileSize - 1) / TileGrid::kTileSize;
    g.rows = (height + TileGrid::kTileSize - 1) / TileGrid::kTileSize;
    return g;
}

// Clip coordinates (w = 1) of a window point given in 1/256 pixels, y down.
glm::vec4 clipOfFixed(std::int64_t x, std::int64_t y, int width, int height) {
    return {float(x) / 256.0f * 2.0f / float(width) - 1.0f,
            1.0f - float(y) / 256.0f * 2.0f / float(height), 0.0f, 1.0f};
}

// What the vertex stage hands setup for these vertices, and the pass's size and culling.
struct TestDraw {
    DrawData draw;
    int width, height;
    bool cull;
};

TestDraw drawDataFor(const std::vector<glm::vec4>& clip, const std::vector<glm::uvec3>& triangles,
                     bool cull, int width, int height) {
    DrawData d;
    d.clip.assign(clip.begin(), clip.end());
    d.eyePosition.assign(clip.size(), glm::vec3(0));
    d.eyeNormal.assign(clip.size(), glm::vec3(0, 0, 1));
    d.ownTriangles = triangles;
    d.triangles = d.ownTriangles;
    d.materialOf.assign(triangles.size(), 0);
    d.mirrored.assign(triangles.size(), 0);
    d.materials.resize(1);
    // What the vertex stage does for each vertex: classify it, project it if nothing cuts it.
    d.guardX = 1.0f + 2.0f * raster::kGuardBand / float(width);
    d.guardY = 1.0f + 2.0f * raster::kGuardBand / float(height);
    d.outcode.resize(clip.size());
    d.window.resize(clip.size());
    for (std::size_t i = 0; i < clip.size(); ++i)
        d.outcode[i] =
            raster::projectVertex(clip[i], d.guardX, d.guardY, width, height, d.window[i]);
    return {std::move(d), width, height, cull};
}

// How many times facet's rasterizer covers each pixel.
std::vector<int> coverageCounts(const TestDraw& test) {
    const DrawData& draw = test.draw;
    const TileGrid grid = gridOf(test.width, test.height);
    SetupChunk chunk;
    chunk.reset(grid.count());
    raster::RasterState state;
    state.cullBackFaces = test.cull;
    raster::setupTriangles(draw, state, grid, 0, draw.triangles.size(), chunk);
    std::vector<int> counts(std::size_t(grid.width) * grid.height, 0);
    for (const raster::SetupTriangle& t : chunk.triangles)
        raster::forEachSpan(t, 0, 0, grid.width - 1, grid.height - 1, [&](const raster::Span& s) {
            for (std::int64_t i = s.first; i <= s.last; ++i)
                ++counts[std::size_t(s.y) * grid.width + s.x + i];
        });
    return counts;
}

// The reference: GL's point-sampling rule with the top-left tie-break taken in GL's window
// coordinates (y up), written from the definitions. A pixel center S is covered when, for every
// edge PQ, S lies strictly on the side of the third vertex R, or exactly on PQ where PQ is a top
// edge in window coordinates (horizontal, R below it there — above it in the image, whose y
// points down) or a left edge (not horizontal, R to its right).
struct Point {
    std::int64_t x, y;
};

std::int64_t cross(Point p, Point q, Point s) {
    return (q.x - p.x) * (s.y - p.y) - (q.y - p.y) * (s.x - p.x);
}

bool isTopOrLeft(Point p, Point q, Point r) {
    if (p.y == q.y) return r.y < p.y;  // image y: R above the edge
    // The edge's x at height r.y, compared with r.x, without dividing:
    // x(r.y) = p.x + (r.y − p.y)(q.x − p.x)/(q.y − p.y) < r.x.
    const std::int64_t dy = q.y - p.y;
    const std::int64_t lhs = (p.x - r.x) * dy + (r.y - p.y) * (q.x - p.x);
    return dy > 0 ? lhs < 0 : lhs > 0;
}

bool referenceCovers(const Point (&v)[3], Point s) {
    for (int k = 0; k < 3; ++k) {
        const Point p = v[k], q = v[(k + 1) % 3], r = v[(k + 2) % 3];
        const std::int64_t side = cross(p, q, s), inside = cross(p, q, r);
        if (inside == 0) return false;  // degenerate: covers nothing
        if (side == 0) {
            if (!isTopOrLeft(p, q, r)) return false;
        } else if ((side > 0) != (inside > 0)) {
            return false;
        }
    }
    return true;
}

TEST(Rasterizer, RandomTrianglesMatchTheReferenceExactly) {
    std::mt19937 rng(20261212);
    int compared = 0, coveredPixels = 0;
    for (int trial = 0; trial < 1500; ++trial) {
        // Mix of sizes: sub-pixel slivers to triangles larger than the viewport; a quarter of them
        // snapped to whole or half pixels so that centers fall exactly on edges and vertices.
        const int scale = std::vector<int>{2, 16, 128, 600}[trial % 4];
        std::uniform_int_distribution<std::int64_t> center(-20 * 256, (kSize + 20) * 256);
        std::uniform_int_distribution<std::int64_t> offset(-scale * 256, scale * 256);
        const std::int64_t cx = center(rng), cy = center(rng);
        Point v[3];
        for (Point& p : v) {
            p = {cx + offset(rng), cy + offset(rng)};
            if (trial % 8 < 2) p = {p.x / 128 * 128, p.y / 128 * 128};
        }
        const std::vector<glm::vec4> clip = {clipOfFixed(v[0].x, v[0].y, kSize, kSize),
                                             clipOfFixed(v[1].x, v[1].y, kSize, kSize),
                                             clipOfFixed(v[2].x, v[2].y, kSize, kSize)};
        const std::vector<int> counts =
            coverageCounts(drawDataFor(clip, {{0, 1, 2}}, false, kSize, kSize));
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const bool expected = referenceCovers(v, {x * 256 + 128, y * 256 + 128});
                const int got = counts[std::size_t(y) * kSize + x];
                ASSERT_EQ(got, expected ? 1 : 0) << "trial " << trial << " pixel " << x << "," << y;
                coveredPixels += expected;
            }
        ++compared;
    }
    EXPECT_GT(coveredPixels, 100000);  // the trials really drew something
    std::printf("coverage: %d random triangles, %d covered pixels, all equal to the reference\n",
                compared, coveredPixels);
}

TEST(Rasterizer, TessellatedSquareCoversEveryPixelOnce) {
    // A jittered 23×17 grid over a square larger than the viewport, two triangles a cell with
    // alternating diagonals: every pixel must be drawn exactly once, no holes, no double hits.
    std::mt19937 rng(7);
    const int nx = 23, ny = 17, width = 200, height = 150;
    std::uniform_int_distribution<std::int64_t> jitter(-300, 300);
    std::vector<glm::vec4> clip;
    for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
            std::int64_t x = (-10 + (width + 20) * i / nx) * 256,
                         y = (-10 + (height + 20) * j / ny) * 256;
            if (i > 0 && i < nx) x += jitter(rng);
            if (j > 0 && j < ny) y += jitter(rng);
            clip.push_back({float(x) / 256.0f * 2.0f / width - 1.0f,
                            1.0f - float(y) / 256.0f * 2.0f / height, 0, 1});
        }
    std::vector<glm::uvec3> triangles;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const std::uint32_t a = j * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
            if ((i + j) % 2) {
                triangles.push_back({a, b, d});
                triangles.push_back({a, d, c});
            } else {
                triangles.push_back({a, b, c});
                triangles.push_back({b, d, c});
            }
        }
    const std::vector<int> counts =
        coverageCounts(drawDataFor(clip, triangles, false, width, height));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            ASSERT_EQ(counts[std::size_t(y) * width + x], 1) << x << "," << y;
}

TEST(Rasterizer, ClosedMeshIsWatertight) {
    // A sphere seen in perspective: every pixel ray enters and leaves a closed surface, so each
    // pixel is covered by exactly two triangles or none; with back faces culled, by one or none.
    const Mesh sphere = makeSphere(3);
    const int width = 160, height = 120;
    const glm::mat4 mvp = glm::mat4(1.0f);
    std::vector<glm::vec4> clip;
    for (const glm::vec3& p : sphere.positions) {
        // A small perspective by hand: eye at z = 3 looking down −Z, 60° vertical field.
        const glm::vec3 e = 0.8f * p - glm::vec3(0.1f, -0.05f, 3.0f);
        const float f = 1.0f / std::tan(glm::radians(30.0f));
        const float aspect = float(width) / height;
        // gluPerspective with near 1, far 10: z_clip = −(11/9)·z_eye − 20/9.
        clip.push_back(
            mvp * glm::vec4(f / aspect * e.x, f * e.y, -11.0f / 9.0f * e.z - 20.0f / 9.0f, -e.z));
    }
    const std::vector<int> both =
        coverageCounts(drawDataFor(clip, sphere.triangles, false, width, height));
    const std::vector<int> front =
        coverageCounts(drawDataFor(clip, sphere.triangles, true, width, height));
    int inside = 0;
    for (std::size_t i = 0; i < both.size(); ++i) {
        ASSERT_TRUE(both[i] == 0 || both[i] == 2)
            << "pixel " << i << " covered " << both[i] << " times";
        ASSERT_EQ(front[i] * 2, both[i]) << "pixel " << i;
        inside += front[i];
    }
    EXPECT_GT(inside, 2000);  // the disk of radius ≈ 0.27·120 px: ≈ 2600 pixels
}

TEST(Clipping, TriangleCrossingTheNearPlaneKeepsItsPartInFront) {
    // One corner behind the eye (w < 0): the polygon left has 4 corners, all with z ≥ −w, and
    // each corner's barycentrics rebuild its clip position from the original corners.
    const glm::vec4 a(0, 0, 0.5f, 1), b(1, 0, 0.5f, 1), c(0, 1, -3.0f, -1.0f);
    raster::ClipPolygon polygon;
    ASSERT_EQ(raster::clipTriangle(a, b, c, 10, 10, polygon), raster::ClipResult::clipped);
    EXPECT_EQ(polygon.count, 4);
    for (int i = 0; i < polygon.count; ++i) {
        const raster::ClipVertex& v = polygon.vertices[i];
        EXPECT_GE(v.clip.z + v.clip.w, -1e-6f);
        const glm::vec4 rebuilt = v.bary.x * a + v.bary.y * b + v.bary.z * c;
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(rebuilt[k], v.clip[k], 1e-5f);
        EXPECT_NEAR(v.bary.x + v.bary.y + v.bary.z, 1.0f, 1e-6f);
    }
}

TEST(VertexLanes, TheScalarTransformsBits) {
    // Positions in front of the eye, beside and behind it, far past the guard band, on the eye
    // plane (w = 0) and NaN, through a perspective view: the lanes' clip positions and outcodes,
    // and the window positions where no clip plane cuts, are the scalar path's bits (the
    // vertex stage's: glm's mat4 · vec4, projectVertex). A count no lane width divides.
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    const glm::mat4 mvp =
        glm::perspective(glm::radians(40.0f), 1.5f, 0.1f, 50.0f) *
        glm::lookAt(glm::vec3(0.3f, 0.2f, 4.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    std::vector<glm::vec3> positions;
    for (int i = 0; i < 4000; ++i) {
        const float reach = i % 7 == 0 ? 300.0f : i % 3 == 0 ? 6.0f : 1.5f;
        positions.emplace_back(unit(rng) * reach, unit(rng) * reach, unit(rng) * reach);
    }
    positions.push_back({0.3f, 0.2f, 4.0f});  // the eye: w = 0
    positions.push_back({std::nanf(""), 0.0f, 0.0f});
    const std::size_t n = positions.size() - 5;  // (and not the last few: a partial vector)
    const float guardX = 1.4f, guardY = 1.9f;
    const int width = 300, height = 200;
    std::vector<glm::vec4> clip(n);
    std::vector<std::uint32_t> outcode(n);
    std::vector<raster::WindowVertex> window(n);
    raster::transformVertices(positions.data(), n, mvp, guardX, guardY, width, height, clip.data(),
                              outcode.data(), window.data());
    std::vector<std::uint32_t> withoutClip(n);
    raster::transformVertices(positions.data(), n, mvp, guardX, guardY, width, height, nullptr,
                              withoutClip.data(), window.data());
    int projected = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec4 expected = mvp * glm::vec4(positions[i], 1.0f);
        raster::WindowVertex w;
        const std::uint32_t code =
            raster::projectVertex(expected, guardX, guardY, width, height, w);
        ASSERT_EQ(std::memcmp(&clip[i], &expected, sizeof expected), 0) << "vertex " << i;
        ASSERT_EQ(outcode[i], code) << "vertex " << i;
        ASSERT_EQ(withoutClip[i], code) << "vertex " << i;
        if (code & (raster::kClipPlanes | raster::kNoProjection)) continue;
        ++projected;
        ASSERT_EQ(std::memcmp(&window[i], &w, sizeof w), 0) << "vertex " << i;
    }
    EXPECT_GT(projected, 1000);
    EXPECT_LT(projected, int(n) - 500);
}

TEST(VertexLanes, TheScalarEyeSpaceBits) {
    // Eye-space positions (divided by w) and normals (turned by the normal matrix, normalized;
    // zero normals stay zero) through the lanes, into interleaved arrays and into rows, against
    // the vertex stage's scalar arithmetic; a count no lane width divides.
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    const glm::mat4 modelView =
        glm::lookAt(glm::vec3(0.3f, 2.2f, 4.0f), glm::vec3(0.5f), glm::vec3(0.0f, 1.0f, 0.0f)) *
        glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 2.5f, 0.7f));
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(modelView)));
    const std::size_t n = 1003;
    std::vector<glm::vec3> positions(n), normals(n);
    for (std::size_t i = 0; i < n; ++i) {
        positions[i] = {unit(rng) * 5, unit(rng) * 5, unit(rng) * 5};
        normals[i] = i % 17 == 0 ? glm::vec3(0) : glm::vec3(unit(rng), unit(rng), unit(rng));
    }
    std::vector<glm::vec3> eyeP(n), eyeN(n);
    std::vector<float> rows[6];
    raster::EyeOutputs out;
    out.positions = eyeP.data(), out.normals = eyeN.data();
    for (int k = 0; k < 6; ++k) rows[k].resize(n), out.rows[k] = rows[k].data();
    raster::eyeVertices(positions.data(), normals.data(), n, modelView, normalMatrix, out);
    std::vector<glm::vec3> unlit(n, glm::vec3(7));
    raster::EyeOutputs normalsOnly;
    normalsOnly.normals = unlit.data();
    raster::eyeVertices(positions.data(), nullptr, n, modelView, normalMatrix, normalsOnly);
    auto same = [](glm::vec3 a, glm::vec3 b) { return std::memcmp(&a, &b, sizeof a) == 0; };
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec4 eye = modelView * glm::vec4(positions[i], 1.0f);
        const glm::vec3 p = glm::vec3(eye) / eye.w;
        const glm::vec3 turned = normalMatrix * normals[i];
        const float length = glm::length(turned);
        const glm::vec3 unitNormal = length > 0.0f ? turned / length : glm::vec3(0.0f);
        ASSERT_TRUE(same(eyeP[i], p)) << "vertex " << i;
        ASSERT_TRUE(same(eyeN[i], unitNormal)) << "vertex " << i;
        ASSERT_TRUE(same({rows[0][i], rows[1][i], rows[2][i]}, p)) << "vertex " << i;
        ASSERT_TRUE(same({rows[3][i], rows[4][i], rows[5][i]}, unitNormal)) << "vertex " << i;
        ASSERT_TRUE(same(unlit[i], glm::vec3(0))) << "vertex " << i;
    }
}

TEST(Clipping, AGroundThroughTheEyeShowsBelowTheHorizonAtItsDepth) {
    // A ground quad y = 0 reaching 1000 units on every side of an eye 1 unit above it, looking
    // level along −z: both triangles have corners behind the eye, so every pixel of the ground is
    // drawn from a clipped polygon. With a 60° field of view and 64 rows the horizon lies on the
    // boundary between rows 31 and 32; the far edge is 0.06 px below it. Row r's centers see the
    // ground at t = (r + 0.5 − 32) / 32 · tan 30° below the horizon, at eye depth d = 1 / t,
    // and GL's window depth there is ((f + n) / (f − n) − 2fn / ((f − n) d)) / 2 + 1/2.
    auto ground = std::make_shared<Mesh>();
    ground->positions = {{-1000, 0, -1000}, {1000, 0, -1000}, {1000, 0, 1000}, {-1000, 0, 1000}};
    ground->triangles = {{0, 2, 1}, {0, 3, 2}};  // counter-clockwise seen from above
    prepareNormals(*ground, {});
    Scene scene;
    Instance instance;
    instance.mesh = ground;
    scene.instances.push_back(instance);
    scene.camera.eye = {0, 1, 0};
    scene.camera.target = {0, 1, -1};
    scene.camera.fovY = 60.0f;
    scene.camera.near = 0.1f;
    scene.camera.far = 5000.0f;
    constexpr int kSide = 64;
    const double n = 0.1, f = 5000.0;
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        RenderOptions options;
        options.width = options.height = kSide;
        options.shading = shading;
        const Frame frame = render(scene, options);
        for (int r = 0; r < kSide; ++r) {
            const double t = (r + 0.5 - 32.0) / 32.0 * std::tan(glm::radians(30.0));
            for (int x = 0; x < kSide; ++x) {
                const float depth = frame.depth[std::size_t(r) * kSide + x];
                if (r < 32) {
                    ASSERT_EQ(depth, 1.0f) << "row " << r << " column " << x;
                    continue;
                }
                const double d = 1.0 / t;
                const double expected = ((f + n) / (f - n) - 2.0 * f * n / ((f - n) * d)) / 2 + 0.5;
                // (float planes over a polygon cut at the near plane: 1.4e-5 at worst, measured)
                ASSERT_NEAR(depth, expected, 2e-5) << "row " << r << " column " << x;
                ASSERT_NE(frame.pixel(x, r)[0] | frame.pixel(x, r)[1] | frame.pixel(x, r)[2], 0)
                    << "row " << r << " column " << x;  // lit, not the black background
            }
        }
    }
}

TEST(Clipping, TrivialCases) {
    raster::ClipPolygon polygon;
    // Inside the frustum: untouched.
    EXPECT_EQ(raster::clipTriangle({0, 0, 0, 1}, {0.5f, 0, 0, 1}, {0, 0.5f, 0, 1}, 3, 3, polygon),
              raster::ClipResult::inside);
    // Wholly behind the eye, or wholly left of the viewport: nothing.
    EXPECT_EQ(raster::clipTriangle({0, 0, 2, -1}, {1, 0, 2, -1}, {0, 1, 2, -1}, 3, 3, polygon),
              raster::ClipResult::outside);
    EXPECT_EQ(raster::clipTriangle({-2, 0, 0, 1}, {-3, 0, 0, 1}, {-2, 1, 0, 1}, 3, 3, polygon),
              raster::ClipResult::outside);
    // Past the guard band on the right (x/w = 5 > 3) but partly in view: cut there.
    ASSERT_EQ(raster::clipTriangle({0, 0, 0, 1}, {5, 0, 0, 1}, {0, 0.5f, 0, 1}, 3, 3, polygon),
              raster::ClipResult::clipped);
    for (int i = 0; i < polygon.count; ++i) EXPECT_LE(polygon.vertices[i].clip.x, 3.0f + 1e-6f);
}

// A depth-only pass draws its small triangles at setup, by an atomic minimum, and bins only the
// larger ones; a pass with color bins every triangle and draws each tile in submission order.
// Their depth buffers are the same bits, with one thread or two: many small triangles piled on
// each other and on large ones, at depths all over the range.
TEST(DepthOnlyPass, DrawsSmallTrianglesAtSetupIntoTheBufferBinningGives) {
    constexpr int kSide = 256;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<glm::vec4> clip;
    std::vector<glm::uvec3> triangles;
    auto addTriangle = [&](float size) {
        const float cx = unit(rng) * kSide, cy = unit(rng) * kSide;
        for (int k = 0; k < 3; ++k) {
            const float x = cx + (unit(rng) - 0.5f) * size, y = cy + (unit(rng) - 0.5f) * size;
            clip.push_back(
                {2.0f * x / kSide - 1.0f, 1.0f - 2.0f * y / kSide, 2.0f * unit(rng) - 1.0f, 1.0f});
        }
        const auto v = std::uint32_t(clip.size() - 3);
        triangles.push_back({v, v + 1, v + 2});
    };
    for (int i = 0; i < 40000; ++i) addTriangle(0.5f + 7.0f * unit(rng));
    for (int i = 0; i < 40; ++i) addTriangle(200.0f);
    const TestDraw test = drawDataFor(clip, triangles, false, kSide, kSide);

    raster::RasterState state;
    state.shading = Shading::none;
    auto depthOf = [&](bool withColor, int threads, std::size_t& records) {
        std::vector<float> depth(std::size_t(kSide) * kSide);
        std::vector<std::uint8_t> rgba(depth.size() * 4);
        raster::RenderTarget target;
        target.width = target.height = kSide;
        target.depth = depth.data();
        target.rgba = withColor ? rgba.data() : nullptr;
        std::vector<SetupChunk> chunks;
        tbb::task_arena(threads).execute(
            [&] { pipeline::runSurfacePass(test.draw, triangles.size(), state, target, chunks); });
        records = 0;
        for (const SetupChunk& c : chunks) records += c.triangles.size();
        return depth;
    };
    std::size_t binned, direct1, direct2;
    const std::vector<float> reference = depthOf(true, 2, binned);
    for (auto [threads, records] : {std::pair{1, &direct1}, std::pair{2, &direct2}}) {
        const std::vector<float> depth = depthOf(false, threads, *records);
        EXPECT_EQ(std::memcmp(depth.data(), reference.data(), depth.size() * sizeof(float)), 0)
            << threads << " threads";
    }
    // The small triangles did go straight to the buffer.
    EXPECT_GT(binned, 30000u);
    EXPECT_LT(direct1, 1000u);
    EXPECT_EQ(direct1, direct2);
}

// A surface pass sets up and draws a large mesh a batch of triangles at a time: every batch
// draws over what the ones before it left (cleared once, at the start), in submission order.
// Depth ties go to the triangle drawn first (GL_LESS), so the expected image follows from the
// order alone: triangle 0 covers all 8×8 pixels in red at depth ½; then 6 batches' worth of
// green triangles at the same depth, which must all lose; one in the second batch (white,
// nearer) covers the top half and one at the very end (blue, nearest) the left half.
TEST(SurfacePass, BatchesDrawInOrderOverOneClear) {
    constexpr int kSide = 8;
    const std::vector<glm::vec4> clip = {
        {-1, -1, 0, 1},      {3, -1, 0, 1},      {-1, 3, 0, 1},      // the whole view, z = 0
        {-1, -1, 0, 1},      {3, -1, 0, 1},      {-1, 3, 0, 1},      // again, for the greens
        {-1, 0, -0.5f, 1},   {3, 0, -0.5f, 1},   {-1, 4, -0.5f, 1},  // y ≥ 0: the image's top half
        {-3, -1, -0.75f, 1}, {0, -1, -0.75f, 1}, {0, 3, -0.75f, 1}};  // x ≤ 0: left half
    const glm::vec4 red(1, 0, 0, 1), green(0, 1, 0, 1), white(1), blue(0, 0, 1, 1);
    std::vector<glm::uvec3> triangles(1, {0, 1, 2});
    // At one thread a batch is 4 chunks of 16384 triangles; six batches and a part.
    const std::size_t perBatch = 4 * raster::kTrianglesPerChunk;
    const std::size_t greens = 6 * perBatch + 1000;
    triangles.resize(1 + greens, {3, 4, 5});
    triangles[perBatch + 5] = {6, 7, 8};  // in the second batch
    triangles.push_back({9, 10, 11});
    TestDraw test = drawDataFor(clip, triangles, false, kSide, kSide);
    test.draw.frontColor.assign(
        {red, red, red, green, green, green, white, white, white, blue, blue, blue});
    test.draw.backColor = test.draw.frontColor;

    raster::RasterState state;
    state.shading = Shading::gouraud;
    state.clearColor = {0.5f, 0.5f, 0.5f, 1.0f};
    std::vector<float> depth(kSide * kSide);
    std::vector<std::uint8_t> rgba(depth.size() * 4);
    raster::RenderTarget target;
    target.width = target.height = kSide;
    target.depth = depth.data();
    target.rgba = rgba.data();
    std::vector<SetupChunk> chunks;
    tbb::task_arena(1).execute(
        [&] { pipeline::runSurfacePass(test.draw, triangles.size(), state, target, chunks); });
    EXPECT_LE(chunks.size(), 4u);  // the setup output of one batch, not of the mesh
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) {
            const std::uint8_t* p = &rgba[4 * std::size_t(y * kSide + x)];
            const glm::vec4 want = x < kSide / 2 ? blue : y < kSide / 2 ? white : red;
            EXPECT_EQ(p[0], want.r * 255) << x << "," << y;
            EXPECT_EQ(p[1], want.g * 255) << x << "," << y;
            EXPECT_EQ(p[2], want.b * 255) << x << "," << y;
        }
}

}  // namespace
}  // namespace facet
