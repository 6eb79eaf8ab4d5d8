// Normals, welding and the sphere, against geometry worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include <facet/error.hpp>
#include <facet/io.hpp>
#include <facet/mesh.hpp>

#include "geometry/closed_surface.hpp"

namespace facet {
namespace {

// A unit cube as 12 triangles over 8 shared corners, counter-clockwise from outside.
Mesh cube() {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                   {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    m.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                   {3, 6, 2}, {3, 7, 6}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
    m.triangleMaterials.assign(12, 0);
    m.materials = {Material{}};
    return m;
}

TEST(Normals, SmoothCubeCornersPointAlongTheDiagonal) {
    // Corner (1,1,1) touches three faces; each face contributes area-weighted normals of the
    // triangles touching the corner. The +X face has both its triangles at (1,1,1) ({1,2,6},
    // {1,6,5}), +Y both ({3,6,2},{3,7,6}), +Z both ({4,5,6},{4,6,7}): equal weights, so the
    // normal is (1,1,1)/√3.
    Mesh m = cube();
    prepareNormals(m, {});
    ASSERT_EQ(m.normals.size(), 8u);
    const glm::vec3 n = m.normals[6];
    EXPECT_NEAR(n.x, 1 / std::sqrt(3.0f), 1e-6f);
    EXPECT_NEAR(n.y, 1 / std::sqrt(3.0f), 1e-6f);
    EXPECT_NEAR(n.z, 1 / std::sqrt(3.0f), 1e-6f);
}

TEST(Normals, AreaWeighting) {
    // Two triangles meeting at vertex 0 at a right angle: area 1/2 facing +Z and area 2 facing
    // +X. Weighted by area, n ∝ 0.5·(0,0,1) + 2·(1,0,0) = (2, 0, 0.5), normalized
    // (0.9701425, 0, 0.2425356); an unweighted average would give (0.7071, 0, 0.7071).
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, -2}, {0, 2, 0}};
    m.triangles = {{0, 1, 2}, {0, 3, 4}};
    m.triangleMaterials = {0, 0};
    m.materials = {Material{}};
    prepareNormals(m, {});
    EXPECT_NEAR(m.normals[0].x, 0.9701425f, 1e-6f);
    EXPECT_NEAR(m.normals[0].z, 0.2425356f, 1e-6f);
}

TEST(Normals, SmoothAngleKeepsCubeEdgesSharp) {
    // With a 30° smoothing angle no two faces of a cube (90° apart) are averaged: each corner
    // splits into 3 vertices (one per face), 24 in all, each with its face's normal.
    Mesh m = cube();
    prepareNormals(m, {true, 30.0f});
    EXPECT_EQ(m.positions.size(), 24u);
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
        const glm::vec3 face = faceNormal(m, t);
        for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(glm::dot(m.normals[m.triangles[t][k]], face), 1.0f, 1e-6f);
    }
    // At 100° everything is smooth again: 8 vertices.
    Mesh smooth = cube();
    prepareNormals(smooth, {true, 100.0f});
    EXPECT_EQ(smooth.positions.size(), 8u);
}

TEST(Normals, WeldMergesRepeatedCorners) {
    // A triangle soup as STL stores it: 12 triangles × 3 corners = 36 positions, 8 distinct.
    Mesh soup = cube();
    Mesh separate;
    for (const glm::uvec3& t : soup.triangles) {
        const std::uint32_t base = std::uint32_t(separate.positions.size());
        for (int k = 0; k < 3; ++k) separate.positions.push_back(soup.positions[t[k]]);
        separate.triangles.push_back({base, base + 1, base + 2});
    }
    weldPositions(separate);
    EXPECT_EQ(separate.positions.size(), 8u);
    ASSERT_EQ(separate.triangles.size(), 12u);
    // Each triangle still has its corners where they were, through the 8 kept vertices.
    for (std::size_t t = 0; t < 12; ++t)
        for (int k = 0; k < 3; ++k) {
            ASSERT_LT(separate.triangles[t][k], 8u);
            EXPECT_EQ(separate.positions[separate.triangles[t][k]],
                      soup.positions[soup.triangles[t][k]]);
        }
}

TEST(Normals, WeldKeepsColorSeamsAndTheNormalsSmoothAcrossThem) {
    // The cube's soup again, each face a color of its own (the corners of a face all alike): a
    // corner has three faces and so three colors, and stays three vertices (24 in all), each
    // with its own face's color, yet with the smooth normal of the corner: the normalized sum of
    // the cross products of every triangle at its position (summed here by hand).
    Mesh soup = cube();
    auto smoothAt = [&](const glm::vec3& p) {
        glm::dvec3 sum(0);
        for (const glm::uvec3& t : soup.triangles)
            if (soup.positions[t.x] == p || soup.positions[t.y] == p || soup.positions[t.z] == p)
                sum += glm::cross(glm::dvec3(soup.positions[t.y] - soup.positions[t.x]),
                                  glm::dvec3(soup.positions[t.z] - soup.positions[t.x]));
        return glm::vec3(glm::normalize(sum));
    };
    Mesh colored;
    for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
        const std::uint32_t base = std::uint32_t(colored.positions.size());
        const glm::vec4 color(float(t / 2) / 6.0f, 1.0f - float(t / 2) / 6.0f, 0.5f, 1.0f);
        for (int k = 0; k < 3; ++k) {
            colored.positions.push_back(soup.positions[soup.triangles[t][k]]);
            colored.colors.push_back(color);
        }
        colored.triangles.push_back({base, base + 1, base + 2});
    }
    prepareNormals(colored, {});
    EXPECT_EQ(colored.positions.size(), 24u);
    ASSERT_EQ(colored.colors.size(), 24u);
    ASSERT_EQ(colored.normals.size(), 24u);
    for (std::size_t t = 0; t < colored.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = colored.triangles[t][k];
            EXPECT_FLOAT_EQ(colored.colors[v].r, float(t / 2) / 6.0f);
            const glm::vec3 expected = smoothAt(colored.positions[v]);
            EXPECT_NEAR(glm::dot(colored.normals[v], expected), 1.0f, 1e-6f) << t << " " << k;
        }
    // One color everywhere: the corners weld as they do without colors.
    for (glm::vec4& c : colored.colors) c = glm::vec4(1, 0, 0, 1);
    weldPositions(colored);
    EXPECT_EQ(colored.positions.size(), 8u);
    EXPECT_EQ(colored.colors.size(), 8u);
}

// Six times the signed volume the triangles enclose, from the origin (a hand sum, apart from
// the library's).
double volume6(const Mesh& m) {
    double v = 0;
    for (const glm::uvec3& t : m.triangles)
        v += glm::dot(glm::dvec3(m.positions[t.x]),
                      glm::cross(glm::dvec3(m.positions[t.y]), glm::dvec3(m.positions[t.z])));
    return v;
}

Mesh turnedInsideOut(Mesh m) {
    for (glm::uvec3& t : m.triangles) std::swap(t.y, t.z);
    return m;
}

// Two meshes as one, the second's vertices after the first's, moved by `offset`.
Mesh together(const Mesh& a, Mesh b, glm::vec3 offset) {
    Mesh m = a;
    const auto base = std::uint32_t(a.positions.size());
    for (glm::vec3& p : b.positions) m.positions.push_back(p + offset);
    for (glm::uvec3 t : b.triangles) m.triangles.push_back(t + base);
    m.triangleMaterials.assign(m.triangles.size(), 0);
    return m;
}

// Every corner of every triangle its own vertex, as files with per-face normals store them.
Mesh splitAtEveryCorner(Mesh m) {
    std::vector<glm::vec3> corners;
    for (glm::uvec3& t : m.triangles)
        for (int k = 0; k < 3; ++k) {
            corners.push_back(m.positions[t[k]]);
            t[k] = std::uint32_t(corners.size() - 1);
        }
    m.positions = corners;
    return m;
}

TEST(Orientation, InsideOutClosedPartsAreTurnedOthersLeft) {
    Mesh outward = cube();
    EXPECT_EQ(orientClosedParts(outward), 0u);
    EXPECT_NEAR(volume6(outward), 6.0, 1e-9);  // the unit cube: 6 × 1

    Mesh inward = turnedInsideOut(cube());
    EXPECT_EQ(orientClosedParts(inward), 12u);
    EXPECT_NEAR(volume6(inward), 6.0, 1e-9);

    // One cube of each: only the inside-out one turns (together their volumes cancel).
    Mesh pair = together(cube(), turnedInsideOut(cube()), {3, 0, 0});
    EXPECT_EQ(orientClosedParts(pair), 12u);
    EXPECT_NEAR(volume6(pair), 12.0, 1e-6);  // two unit cubes (a closed volume does not move)

    // A box without its top (a cup) wound inward is inside out from every point of its box:
    // from the center, 6 · (−1 + 1/6 for the missing face) = −5, which the opening's doubled
    // area (2, along z) times the half height (0.5) cannot bring to 0.
    Mesh cup = turnedInsideOut(cube());
    cup.triangles.erase(cup.triangles.begin() + 2, cup.triangles.begin() + 4);
    EXPECT_EQ(orientClosedParts(cup), 10u);

    // A flat square encloses nothing: either side may be out.
    Mesh square = cube();
    square.triangles.resize(2);
    EXPECT_EQ(orientClosedParts(square), 0u);

    // Squashed flat, a closed cube has no volume to tell its outside by.
    Mesh flat = turnedInsideOut(cube());
    for (glm::vec3& p : flat.positions) p.z *= 1e-9f;
    EXPECT_EQ(orientClosedParts(flat), 0u);

    // Split at a seam (every corner its own vertex), the cube is still one part.
    Mesh split = splitAtEveryCorner(turnedInsideOut(cube()));
    EXPECT_EQ(orientClosedParts(split), 12u);
}

TEST(Closure, ClosedSurfacesAndTheirWindingAreTold) {
    EXPECT_EQ(closureOf(cube()), Closure::outward);
    EXPECT_EQ(closureOf(turnedInsideOut(cube())), Closure::inward);
    EXPECT_EQ(closureOf(together(cube(), cube(), {3, 0, 0})), Closure::outward);

    // Joined by positions, not vertex indices: split at every corner, still closed; and −0 is 0.
    Mesh split = splitAtEveryCorner(cube());
    EXPECT_EQ(closureOf(split), Closure::outward);
    for (glm::vec3& p : split.positions)
        if (p.x == 0.0f) p.x = -0.0f;
    split.positions[0].x = 0.0f;  // one corner at +0 where the others at its place are −0
    EXPECT_EQ(closureOf(split), Closure::outward);

    // A crack of one ulp is a crack: the corner of one triangle moved off its neighbors'.
    Mesh cracked = splitAtEveryCorner(cube());
    cracked.positions[4].y = std::nextafter(cracked.positions[4].y, 2.0f);
    EXPECT_EQ(closureOf(cracked), Closure::open);

    // A cup (the top's two triangles gone) has a border.
    Mesh cup = cube();
    cup.triangles.erase(cup.triangles.begin() + 2, cup.triangles.begin() + 4);
    EXPECT_EQ(closureOf(cup), Closure::open);
    // Its border run twice the same way (the top put back wound like the bottom) is no closure.
    Mesh wrongTop = cube();
    std::swap(wrongTop.triangles[2].y, wrongTop.triangles[2].z);
    std::swap(wrongTop.triangles[3].y, wrongTop.triangles[3].z);
    EXPECT_EQ(closureOf(wrongTop), Closure::open);

    // A square drawn from both sides closes every edge but encloses nothing; nor do a cube and
    // its inside-out twin whose volumes cancel: neither has an outside to tell.
    Mesh sheet = cube();
    sheet.triangles = {{0, 2, 1}, {0, 3, 2}, {0, 1, 2}, {0, 2, 3}};
    EXPECT_EQ(closureOf(sheet), Closure::open);
    EXPECT_EQ(closureOf(together(cube(), turnedInsideOut(cube()), {3, 0, 0})), Closure::open);

    // Degenerate triangles (two corners at one position) add nothing either way.
    Mesh needles = cube();
    needles.triangles.push_back({0, 0, 1});
    needles.triangles.push_back({6, 2, 6});
    EXPECT_EQ(closureOf(needles), Closure::outward);
    EXPECT_EQ(closureOf(Mesh{}), Closure::open);
}

TEST(Closure, TheReducedBunnyIsClosed) {
    // Every edge of the npm bunny is run once each way (counted by a map of directed edges
    // while this test was written); the open Stanford original has holes in its base.
    LoadOptions asInTheFile;
    asInTheFile.orient = false;
    EXPECT_EQ(closureOf(loadMesh(FACET_SOURCE_DIR "/data/bunny.ply", nullptr, asInTheFile)),
              Closure::outward);
}

TEST(Orientation, NormalsAgainstTheWindingAreFound) {
    Mesh m = cube();
    m.normals.clear();
    for (const glm::vec3& p : m.positions) m.normals.push_back(glm::normalize(p - glm::vec3(0.5f)));
    EXPECT_FALSE(normalsPointAgainstWinding(m));
    for (glm::vec3& n : m.normals) n = -n;
    EXPECT_TRUE(normalsPointAgainstWinding(m));
}

TEST(Mesh, InconsistentArraysAreRefused) {
    Mesh m = cube();
    EXPECT_NO_THROW(validateMesh(m));
    m.triangles[3].y = 8;  // one past the last vertex
    EXPECT_THROW(validateMesh(m), Error);
    m = cube();
    m.triangleMaterials[0] = 1;  // there is one material
    EXPECT_THROW(validateMesh(m), Error);
    m = cube();
    m.normals.resize(3);
    EXPECT_THROW(validateMesh(m), Error);
}

TEST(Sphere, IsAUnitSphereWithOutwardFaces) {
    const Mesh s = makeSphere(2);
    EXPECT_EQ(s.triangles.size(), 20u * 16u);
    for (const glm::vec3& p : s.positions) EXPECT_NEAR(glm::length(p), 1.0f, 1e-6f);
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
        const glm::vec3 centroid = (s.positions[s.triangles[t].x] + s.positions[s.triangles[t].y] +
                                    s.positions[s.triangles[t].z]) /
                                   3.0f;
        EXPECT_GT(glm::dot(faceNormal(s, t), centroid), 0.0f);
    }
}

}  // namespace
}  // namespace facet
