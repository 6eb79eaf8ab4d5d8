// Exact shadow rays (src/shadow/): what a ray from a surface toward a light meets, against
// analytic geometry. Truth: a sphere's shadow on a plane below it (a disk under a directional
// light, the set of points whose segment to a point light crosses the sphere), computed for the
// true sphere; the icosphere inscribed in it casts a shadow between the true sphere's and that
// of the sphere inscribed in its facets (radius cos θ, θ the largest angle from a facet's center
// to its corners).
#include <gtest/gtest.h>

#include <cmath>

#include <facet/facet.hpp>

#include <glm/ext/matrix_transform.hpp>

#include "shadow/closed_casters.hpp"
#include "shadow/occluders.hpp"
#include "shadow/ray_origin.hpp"

namespace facet {
namespace {

// The sphere moved to `center`, radius 1, and its inner radius: the distance from the center
// to the nearest facet plane.
struct PlacedSphere {
    Mesh mesh;
    float inner = 1.0f;
};

PlacedSphere sphereAt(int subdivisions, glm::vec3 center) {
    PlacedSphere s{makeSphere(subdivisions)};
    for (std::size_t t = 0; t < s.mesh.triangles.size(); ++t) {
        const glm::uvec3 tri = s.mesh.triangles[t];
        const glm::vec3 a = s.mesh.positions[tri.x], b = s.mesh.positions[tri.y],
                        c = s.mesh.positions[tri.z];
        const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
        s.inner = std::min(s.inner, std::abs(glm::dot(n, a)));
    }
    for (glm::vec3& p : s.mesh.positions) p += center;
    return s;
}

// Where the shadow pass starts a ray from the point with these weights on the triangle: lifted
// toward the smooth surface, then pushed off the facet on the side the shading normal faces.
glm::vec3 rayOrigin(const glm::vec3 corner[3], const glm::vec3 normal[3], glm::vec3 w,
                    glm::vec3 shading) {
    const glm::vec3 point = w.x * corner[0] + w.y * corner[1] + w.z * corner[2];
    glm::vec3 facet = glm::normalize(glm::cross(corner[1] - corner[0], corner[2] - corner[0]));
    if (glm::dot(facet, shading) < 0.0f) facet = -facet;
    return shadow::pushOffSurface(shadow::liftToSmoothSurface(corner, normal, w, point), facet);
}

shadow::Occluders occludersOf(const Mesh& mesh) {
    shadow::Occluders o;
    o.build(mesh.positions.data(), mesh.positions.size(), mesh.triangles.data(),
            mesh.triangles.size());
    return o;
}

// Whether the segment from p to q (or the ray from p along q for a direction) meets the ball.
bool meetsBall(glm::vec3 p, glm::vec3 q, bool segment, glm::vec3 center, float radius) {
    const glm::vec3 d = segment ? q - p : q;
    const float a = glm::dot(d, d), b = glm::dot(d, p - center);
    const float c = glm::dot(p - center, p - center) - radius * radius;
    const float disc = b * b - a * c;
    if (disc < 0) return false;
    const float t = (-b - std::sqrt(disc)) / a, t2 = (-b + std::sqrt(disc)) / a;
    return t2 > 0 && (!segment || t < 1);
}

TEST(ExactShadows, ASphereShadowsTheDiskBelowItUnderADirectionalLight) {
    // The sphere at height 3 over the plane y = 0, the light straight above: the shadow is the
    // disk x² + z² < 1 (the true sphere), at least x² + z² < inner².
    const PlacedSphere s = sphereAt(3, {0, 3, 0});
    const shadow::Occluders occluders = occludersOf(s.mesh);
    int shadowed = 0, lit = 0;
    for (float x = -1.5f; x <= 1.5f; x += 0.01f)
        for (float z = -1.5f; z <= 1.5f; z += 0.05f) {
            const float r = std::sqrt(x * x + z * z);
            const bool hit = occluders.occluded({x, 0, z}, {0, 1, 0}, false);
            if (r < s.inner) {
                EXPECT_TRUE(hit) << x << ", " << z;
                ++shadowed;
            }
            if (r > 1.0f) {
                EXPECT_FALSE(hit) << x << ", " << z;
                ++lit;
            }
        }
    EXPECT_GT(shadowed, 2000);
    EXPECT_GT(lit, 3000);
}

TEST(ExactShadows, ASphereShadowsThePointsWhoseSegmentToAPointLightCrossesIt) {
    // A point light at (0.5, 6, −0.3) over the sphere at height 2.5: the shadow on the plane is
    // a conic; a point is in it where its segment to the light crosses the sphere, and the
    // light's own side is not: an occluder beyond the light casts nothing.
    const glm::vec3 center(0, 2.5f, 0), light(0.5f, 6.0f, -0.3f);
    const PlacedSphere s = sphereAt(3, center);
    const shadow::Occluders occluders = occludersOf(s.mesh);
    int shadowed = 0;
    for (float x = -3.0f; x <= 3.0f; x += 0.02f)
        for (float z = -3.0f; z <= 3.0f; z += 0.1f) {
            const glm::vec3 p(x, 0, z);
            const bool hit = occluders.occluded(p, light, true);
            if (meetsBall(p, light, true, center, s.inner)) EXPECT_TRUE(hit) << x << ", " << z;
            if (!meetsBall(p, light, true, center, 1.0f)) EXPECT_FALSE(hit) << x << ", " << z;
            shadowed += hit;
        }
    EXPECT_GT(shadowed, 500);
    // From just under the light, looking past it to the sphere's far side: nothing.
    const PlacedSphere above = sphereAt(3, {0, 9, 0});
    EXPECT_FALSE(occludersOf(above.mesh).occluded({0, 0, 0}, {0, 6, 0}, true));
    EXPECT_TRUE(occludersOf(above.mesh).occluded({0, 0, 0}, {0, 12, 0}, true));
}

TEST(ExactShadows, ALitConvexSurfaceNeverShadowsItself) {
    // A coarse sphere (80 facets) lit from many directions: every point whose shading normal
    // faces the light (N·L > 0.05) is lit, also near the terminator, where the facet itself
    // faces away and a ray from the facet's own surface would pass inside the sphere.
    const PlacedSphere s = sphereAt(1, {0.3f, -0.2f, 0.1f});
    const shadow::Occluders occluders = occludersOf(s.mesh);
    int tried = 0;
    for (int l = 0; l < 12; ++l) {
        const float a = 0.7f * l, e = 0.4f * (l % 5) - 0.8f;
        const glm::vec3 toLight(std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a));
        for (std::size_t t = 0; t < s.mesh.triangles.size(); ++t) {
            const glm::uvec3 tri = s.mesh.triangles[t];
            const glm::vec3 corner[3] = {s.mesh.positions[tri.x], s.mesh.positions[tri.y],
                                         s.mesh.positions[tri.z]};
            const glm::vec3 normal[3] = {s.mesh.normals[tri.x], s.mesh.normals[tri.y],
                                         s.mesh.normals[tri.z]};
            for (float u = 0.02f; u < 1.0f; u += 0.12f)
                for (float v = 0.02f; u + v < 1.0f; v += 0.12f) {
                    const glm::vec3 w(1 - u - v, u, v);
                    const glm::vec3 n =
                        glm::normalize(w.x * normal[0] + w.y * normal[1] + w.z * normal[2]);
                    if (glm::dot(n, toLight) <= 0.05f) continue;
                    const glm::vec3 origin = rayOrigin(corner, normal, w, n);
                    EXPECT_FALSE(occluders.occluded(origin, toLight, false))
                        << "triangle " << t << ", light " << l;
                    ++tried;
                }
        }
    }
    EXPECT_GT(tried, 5000);
}

TEST(ExactShadows, RaysLeaveSurfacesFarFromTheOrigin) {
    // A plane at x = 1000 (ulps of 6·10⁻⁵) lit from its front: a ray from its surface does not
    // hit the plane it starts on, at any point of its two triangles.
    Mesh plane;
    plane.positions = {{1000, -5, -5}, {1000, 5, -5}, {1000, 5, 5}, {1000, -5, 5}};
    plane.triangles = {{0, 1, 2}, {0, 2, 3}};
    const shadow::Occluders occluders = occludersOf(plane);
    const glm::vec3 n(1, 0, 0), normal[3] = {n, n, n};
    for (const glm::uvec3 tri : plane.triangles) {
        const glm::vec3 corner[3] = {plane.positions[tri.x], plane.positions[tri.y],
                                     plane.positions[tri.z]};
        for (float u = 0.01f; u < 1.0f; u += 0.07f)
            for (float v = 0.01f; u + v < 1.0f; v += 0.07f) {
                const glm::vec3 origin = rayOrigin(corner, normal, {1 - u - v, u, v}, n);
                EXPECT_FALSE(
                    occluders.occluded(origin, glm::normalize(glm::vec3(1, 0.3f, 0.2f)), false));
            }
    }
    // From behind, through the plane, the light is hidden.
    EXPECT_TRUE(occluders.occluded({990, 0, 0}, {1, 0, 0}, false));
}

// A unit cube over [0, 1]³, counter-clockwise from outside, and the same without its top.
Mesh unitCube(bool withTop) {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                   {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    m.triangles = {{0, 2, 1}, {0, 3, 2}, {0, 1, 5}, {0, 5, 4}, {3, 6, 2},
                   {3, 7, 6}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
    if (withTop) m.triangles.insert(m.triangles.end(), {{4, 5, 6}, {4, 6, 7}});
    return m;
}

TEST(ShadowMaps, DropTheFacesOfClosedCastersTurnedAwayFromALightOutsideThem) {
    // Four instances, the eye at the world's origin looking down −z (eye space = world space):
    // a cube; the cube mirrored into x ∈ [−3, −2] (clockwise from outside, as the eye sees it);
    // an open box; the cube flattened to a square (a sheet: both its sides cast).
    Scene scene;
    const auto cube = std::make_shared<const Mesh>(unitCube(true));
    scene.instances.push_back({cube, glm::mat4(1.0f), {}});
    scene.instances.push_back(
        {cube, glm::scale(glm::translate(glm::mat4(1.0f), {-2, 0, 0}), {-1, 1, 1}), {}});
    scene.instances.push_back({std::make_shared<const Mesh>(unitCube(false)), glm::mat4(1.0f), {}});
    scene.instances.push_back({cube, glm::scale(glm::mat4(1.0f), {1, 0, 1}), {}});
    // The frame as the vertex stage assembles it: triangles one instance after another, and
    // which of them a mirroring transform flips.
    raster::DrawData draw;
    draw.firstTriangle = {0, 12, 24, 34};
    draw.ownTriangles.resize(46);
    draw.triangles = draw.ownTriangles;
    draw.mirrored.assign(46, 0);
    std::fill(draw.mirrored.begin() + 12, draw.mirrored.begin() + 24, 1);
    shadow::ClosedCasters closed;
    closed.update(scene, glm::mat4(1.0f), draw);

    auto expectDrops = [&](glm::vec4 light, const std::vector<std::uint8_t>& expected) {
        std::vector<std::uint8_t> drops;
        closed.facesToDrop(light, drops);
        ASSERT_EQ(drops.size(), 46u);
        for (int t = 0; t < 46; ++t) EXPECT_EQ(drops[t], expected[t]) << "triangle " << t;
    };
    constexpr std::uint8_t K = raster::kKeepFaces, D = raster::kDropTriangle;
    constexpr std::uint8_t B = raster::kDropBackFacing, F = raster::kDropFrontFacing;
    // A directional light (toward +x, +y, +z) is outside everything: of the cube, the faces at
    // x = 1, y = 1 and z = 1 are turned toward it (triangles 8–9, 4–5, 10–11) and the others
    // dropped whole; of the mirrored cube, the one at its model's x = 0 (6–7), which faces +x
    // in the world, instead of x = 1; the open box and the sheet keep all.
    std::vector<std::uint8_t> directional = {D, D, D, D, K, K, D, D, K, K, K, K,   // cube
                                             D, D, D, D, K, K, K, K, D, D, K, K};  // mirrored
    directional.resize(46, K);
    expectDrops({0.3f, 1, 0.2f, 0}, directional);
    // A point light in the first cube may be inside it: its faces all stay. The mirrored cube,
    // clockwise from outside as the eye sees it, drops its faces wound counter-clockwise in the
    // map (setup tells them there).
    std::vector<std::uint8_t> point(12, K);
    point.resize(24, F);
    point.resize(46, K);
    expectDrops({0.5f, 0.5f, 0.5f, 1}, point);
    // Above both, the cube drops its faces turned away in the map (clockwise there).
    std::fill_n(point.begin(), 12, B);
    expectDrops({0.5f, 5, 0.5f, 1}, point);
    // With no closed caster there is nothing to drop: no array for setup to read.
    std::vector<std::uint8_t> drops{1};
    shadow::ClosedCasters none;
    Scene open;
    open.instances = {scene.instances[2]};
    raster::DrawData openDraw;
    openDraw.firstTriangle = {0};
    openDraw.ownTriangles.resize(10);
    openDraw.triangles = openDraw.ownTriangles;
    openDraw.mirrored.assign(10, 0);
    none.update(open, glm::mat4(1.0f), openDraw);
    none.facesToDrop({0, 1, 0, 0}, drops);
    EXPECT_TRUE(drops.empty());
}

}  // namespace
}  // namespace facet
