// The material library against its data file, and the camera against geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <facet/camera.hpp>
#include <facet/material.hpp>
#include <facet/mesh.hpp>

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

}  // namespace
}  // namespace facet
