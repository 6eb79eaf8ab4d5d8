// Normals, welding and the sphere, against geometry worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include <facet/error.hpp>
#include <facet/mesh.hpp>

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
    EXPECT_EQ(separate.triangles.size(), 12u);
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
