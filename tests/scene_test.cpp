// The material library against its data file, and the camera against geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <facet/camera.hpp>
#include <facet/error.hpp>
#include <facet/material.hpp>
#include <facet/mesh.hpp>
#include <facet/scene.hpp>

namespace facet {
namespace {

TEST(MaterialLibrary, MatchesTheDataFile) {
    // data/materials.csv is the transcription of the classic tables; the compiled-in library
    // must say the same, row by row.
    std::ifstream csv(FACET_SOURCE_DIR "/data/materials.csv");
    ASSERT_TRUE(csv) << "data/materials.csv";
    std::string line;
    std::getline(csv, line);  // header
    std::size_t row = 0;
    while (std::getline(csv, line)) {
        std::stringstream fields(line);
        std::vector<std::string> f;
        std::string cell;
        while (std::getline(fields, cell, ',')) f.push_back(cell);
        ASSERT_EQ(f.size(), 15u) << line;
        ASSERT_LT(row, materialLibrary().size());
        const LibraryMaterial& m = materialLibrary()[row++];
        EXPECT_EQ(m.material.name, f[0]);
        EXPECT_EQ(m.demoNumber, f[1].empty() ? 0 : std::stoi(f[1]));
        const glm::vec4* colors[] = {&m.material.ambient, &m.material.diffuse,
                                     &m.material.specular};
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 4; ++k)
                EXPECT_FLOAT_EQ((*colors[c])[k], std::stof(f[2 + 4 * c + k])) << f[0];
        EXPECT_FLOAT_EQ(m.material.shininess, std::stof(f[14])) << f[0];
    }
    EXPECT_EQ(row, materialLibrary().size());
}

TEST(MaterialLibrary, FindsNamesHoweverWritten) {
    ASSERT_TRUE(findMaterial("Polished Silver"));
    EXPECT_FLOAT_EQ(findMaterial("polished-silver")->shininess, 89.6f);
    EXPECT_FALSE(findMaterial("unobtainium"));
}

TEST(Camera, FramingFitsTheBoundingSphere) {
    // After framing, the bounding sphere's silhouette lies inside the view: the angle from the
    // view axis to the sphere's tangent, asin(r/d), is at most half of each field of view.
    BoundingSphere b;
    b.center = {1, -0.5f, 0};
    b.radius = 2.5f;
    for (float aspect : {0.5f, 1.0f, 2.0f}) {
        Camera camera;
        camera.fovY = 40.0f;
        frameSphere(camera, b, orbitDirection(30, 20), aspect);
        const float d = glm::length(camera.eye - b.center);
        const float tangent = std::asin(b.radius / d);
        const float halfY = glm::radians(20.0f), halfX = std::atan(std::tan(halfY) * aspect);
        EXPECT_LE(tangent, std::min(halfX, halfY) + 1e-5f);
        EXPECT_GE(tangent, 0.9f * std::min(halfX, halfY));  // and is not lost in the middle
        EXPECT_LE(camera.near, d - b.radius);
        EXPECT_GE(camera.far, d + b.radius);
    }
}

TEST(Camera, BoundingSphereOfASphereIsTheSphere) {
    // A subdivided icosahedron's vertices lie on the unit sphere: center 0, radius 1 (the box's
    // half-diagonal would be √3).
    const BoundingSphere s = computeBoundingSphere(makeSphere(3));
    EXPECT_NEAR(glm::length(s.center), 0.0f, 1e-6f);
    EXPECT_NEAR(s.radius, 1.0f, 1e-6f);
}

TEST(Camera, OrbitDirection) {
    const glm::vec3 front = orbitDirection(0, 0), side = orbitDirection(90, 0),
                    top = orbitDirection(0, 90);
    EXPECT_NEAR(front.z, 1, 1e-6f);
    EXPECT_NEAR(side.x, 1, 1e-6f);
    EXPECT_NEAR(top.y, 1, 1e-6f);
}

TEST(Camera, MatricesAreGluPerspectiveAndLookAt) {
    // gluPerspective(90°, 1, 1, 3): f = cot(45°) = 1; m22 = (3+1)/(1−3) = −2, m32 = 2·3·1/(1−3) =
    // −3.
    Camera c;
    c.fovY = 90;
    c.near = 1;
    c.far = 3;
    const glm::mat4 p = c.projectionMatrix(1.0f);
    EXPECT_NEAR(p[0][0], 1, 1e-6f);
    EXPECT_NEAR(p[2][2], -2, 1e-6f);
    EXPECT_NEAR(p[3][2], -3, 1e-6f);
    EXPECT_NEAR(p[2][3], -1, 1e-6f);
    // gluLookAt from (0,0,5) at the origin: a translation by −5 in z.
    const glm::mat4 v = c.viewMatrix();
    EXPECT_NEAR(v[3][2], -5, 1e-6f);
}

TEST(Camera, AimFromAnEyeHugsTheSphere) {
    // A sphere of radius 2 at (1, 0, 0) seen from 10 units in front: near and far at its front
    // and back with the 5% margin, 10 − 2.1 and 10 + 2.1.
    Camera c;
    ViewRequest r;
    r.eye = glm::vec3(1, 0, 10);
    aimCamera(c, BoundingSphere{{1, 0, 0}, 2}, r, 1.0f);
    EXPECT_NEAR(c.near, 7.9f, 1e-5f);
    EXPECT_NEAR(c.far, 12.1f, 1e-5f);
    EXPECT_NEAR(glm::length(c.target - glm::vec3(1, 0, 0)), 0, 1e-6f);
    // From inside the sphere, near stays in front of the eye: 1/10000 of the far distance.
    r.eye = glm::vec3(1, 0, 1);
    aimCamera(c, BoundingSphere{{1, 0, 0}, 2}, r, 1.0f);
    EXPECT_NEAR(c.near, 3.1e-4f, 1e-7f);
    // Orbited a quarter turn about +Y and raised 90°: from +X, then from straight above… which
    // no view can look down along +Y to: refused, naming the up vector.
    r.eye = glm::vec3(1, 0, 10);
    r.azimuthDeg = 90;
    aimCamera(c, BoundingSphere{{1, 0, 0}, 2}, r, 1.0f);
    EXPECT_NEAR(c.eye.x, 11, 1e-5f);
    EXPECT_NEAR(c.eye.z, 0, 1e-5f);
    r.elevationDeg = 90;
    try {
        aimCamera(c, BoundingSphere{{1, 0, 0}, 2}, r, 1.0f);
        ADD_FAILURE() << "a view along the up axis was aimed";
    } catch (const Error& e) {
        EXPECT_EQ(e.subject(), "camera.up");
    }
}

TEST(Camera, FramingFitsAndDollyMovesAlongTheLineOfSight) {
    // Framed at fovY 90 in a square image: the distance is r / sin(45°) with r = 1.05.
    Camera c;
    c.fovY = 90;
    aimCamera(c, BoundingSphere{{0, 0, 0}, 1}, ViewRequest{}, 1.0f);
    EXPECT_NEAR(c.eye.z, 1.05f * std::sqrt(2.0f), 1e-5f);
    EXPECT_NEAR(c.far - c.near, 2.1f, 1e-5f);
    dolly(c, 0.5f);
    EXPECT_NEAR(c.eye.z, 0.525f * std::sqrt(2.0f), 1e-5f);
    EXPECT_NEAR(c.eye.x, 0, 1e-6f);
}

TEST(Camera, DefaultViewOfAFlatModelIsNotEdgeOn) {
    // A plan in the ground plane (no extent along up) is looked at from 30° above; a plane
    // facing sideways (none along the view's right) from 30° around; anything else, or a view
    // asked for, is left alone.
    auto viewOf = [](glm::vec3 lo, glm::vec3 hi, ViewRequest request = {}) {
        avoidEdgeOnView(request, Bounds{lo, hi});
        return std::pair(request.azimuthDeg, request.elevationDeg);
    };
    EXPECT_EQ(viewOf({-1, 0, -1}, {1, 0, 1}), std::pair(0.0f, kEdgeOnElevationDeg));
    EXPECT_EQ(viewOf({0, -1, -1}, {0, 1, 1}), std::pair(kEdgeOnAzimuthDeg, 0.0f));
    EXPECT_EQ(viewOf({-1, -1, 0}, {1, 1, 0}), std::pair(0.0f, 0.0f));  // face-on already
    EXPECT_EQ(viewOf({-1, -1, -1}, {1, 1, 1}), std::pair(0.0f, 0.0f));
    ViewRequest asked;
    asked.azimuthDeg = 90.0f;
    EXPECT_EQ(viewOf({-1, 0, -1}, {1, 0, 1}, asked), std::pair(90.0f, 0.0f));
    // With Z up, the ground plane is z = 0.
    ViewRequest zUp;
    zUp.up = {0, 0, 1};
    EXPECT_EQ(viewOf({-1, -1, 0}, {1, 1, 0}, zUp), std::pair(0.0f, kEdgeOnElevationDeg));
}

TEST(Floor, LiesUnderTheLowestPointFacingUp) {
    // A unit sphere at (2, 5, −1), turned by (x, y, z) → (x, −z, y), so that its center is at
    // (2, 1, 5); with +Z up, the floor is the plane z = 4 through its lowest point, a square 4
    // radii across centered under the center, facing +Z.
    auto sphere = std::make_shared<Mesh>(makeSphere(3));
    for (glm::vec3& p : sphere->positions) p += glm::vec3(2, 5, -1);
    Scene scene;
    glm::mat4 turn(1.0f);
    turn[1] = {0, 0, 1, 0};   // y → z
    turn[2] = {0, -1, 0, 0};  // z → −y
    scene.instances.push_back({sphere, turn, {}});
    const Instance floor = floorUnder(scene, {0, 0, 3});
    const Mesh& f = *floor.mesh;
    ASSERT_EQ(f.positions.size(), 4u);
    ASSERT_EQ(f.triangles.size(), 2u);
    // The turned center is (2, 1, 5); its lowest point along +Z is at z = 4.
    for (const glm::vec3& p : f.positions) {
        EXPECT_NEAR(p.z, 4.0f, 1e-5f);
        EXPECT_NEAR(std::max(std::abs(p.x - 2.0f), std::abs(p.y - 1.0f)), 2.0f, 1e-4f);
    }
    for (const glm::uvec3& t : f.triangles) {
        const glm::vec3 n =
            glm::cross(f.positions[t.y] - f.positions[t.x], f.positions[t.z] - f.positions[t.x]);
        EXPECT_GT(n.z, 0.0f) << "counter-clockwise seen from above";
    }
    for (const glm::vec3& n : f.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
    EXPECT_FALSE(floor.material);
    EXPECT_THROW(floorUnder(scene, {0, 0, 0}), Error);
    EXPECT_THROW(floorUnder(Scene{}), Error);
}

}  // namespace
}  // namespace facet
