// Whole frames with values worked out by hand: flat lighting points, emission, culling,
// transparency of the background, the depth test.
#include <gtest/gtest.h>

#include <memory>

#include <facet/facet.hpp>

#include "test_scenes.hpp"

namespace facet {
namespace {

// One triangle (−1,−1,0), (1,−1,0), (0,1,0) facing +Z, seen by an orthographic camera from
// z = 5, so eye space is world space shifted by −5 in z; the view is 4 units high.
Scene triangleScene(bool clockwise = false) {
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
    mesh->normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    mesh->triangles = {clockwise ? glm::uvec3(0, 2, 1) : glm::uvec3(0, 1, 2)};
    mesh->triangleMaterials = {0};
    mesh->materials = {Material{}};
    return testing::headOnScene(mesh, 4);
}

RenderOptions smallImage(RenderMode mode) {
    RenderOptions o;
    o.width = 200;
    o.height = 200;
    applyMode(o, mode);
    o.threads = 2;
    return o;
}

TEST(Modes, FlatLightsAtTheProvokingVertexOrTheCentroid) {
    // A point light at world (0,1,1) with attenuation 1/d²; eye space (0,1,−4).
    // At the provoking (last) vertex (0,1,0): L = (0,0,1), d = 1, att = 1:
    //   c = 0.2·0.2 + 1·1·0.8 = 0.84 → 0.84·255 = 214.2 → 214.
    // At the centroid (0,−1/3,0): to the light (0, 4/3, 1), d = 5/3, L = (0, 0.8, 0.6), n·L = 0.6,
    //   att = 1/d² = 0.36: c = 0.04 + 0.36·0.6·0.8 = 0.2128 → 54.26 → 54.
    Scene s = triangleScene();
    Light light;
    light.position = {0, 1, 1, 1};
    light.constantAttenuation = 0;
    light.quadraticAttenuation = 1;
    s.lights = {light};
    RenderOptions o = smallImage(RenderMode::flat);
    const Frame atVertex = render(s, o);
    o.flatLighting = FlatLighting::centroid;
    const Frame atCentroid = render(s, o);
    for (int y = 90; y <= 130; y += 10)  // inside the triangle, which is one color
        for (int x = 90; x <= 110; x += 10) {
            EXPECT_EQ(atVertex.pixel(x, y)[0], 214) << x << "," << y;
            EXPECT_EQ(atCentroid.pixel(x, y)[0], 54) << x << "," << y;
        }
}

TEST(Modes, EmissionAloneIsExact) {
    // No light reaches the color but emission (0.25, 0.5, 0.75): every mode gives
    // 63.75 → 64, 127.5 → 128 (half to even), 191.25 → 191 inside the triangle.
    Scene s = triangleScene();
    Material m;
    m.ambient = m.diffuse = m.specular = {0, 0, 0, 1};
    m.emission = {0.25f, 0.5f, 0.75f, 1};
    s.instances[0].material = m;
    for (RenderMode mode : {RenderMode::flat, RenderMode::gouraud, RenderMode::phong}) {
        const Frame f = render(s, smallImage(mode));
        const std::uint8_t* p = f.pixel(100, 110);
        EXPECT_EQ(p[0], 64);
        EXPECT_EQ(p[1], 128);
        EXPECT_EQ(p[2], 191);
        EXPECT_EQ(p[3], 255);
    }
}

TEST(Modes, CullingDropsClockwiseTriangles) {
    RenderOptions o = smallImage(RenderMode::gouraud);
    o.cullBackFaces = true;
    EXPECT_LT(render(triangleScene(false), o).depth[110 * 200 + 100], 1.0f);
    EXPECT_EQ(render(triangleScene(true), o).depth[110 * 200 + 100], 1.0f);
    o.cullBackFaces = false;
    EXPECT_LT(render(triangleScene(true), o).depth[110 * 200 + 100], 1.0f);
}

TEST(Modes, TransparentBackground) {
    RenderOptions o = smallImage(RenderMode::phong);
    o.background = {0.5f, 0.5f, 0.5f, 0.0f};
    const Frame f = render(triangleScene(), o);
    EXPECT_EQ(f.pixel(5, 5)[3], 0);        // corner: background, transparent
    EXPECT_EQ(f.pixel(100, 110)[3], 255);  // the triangle: opaque
}

TEST(Modes, NearerSurfaceWinsWhateverTheOrder) {
    // Two overlapping triangles at z = 0 and z = 1 (nearer), submitted in both orders.
    auto make = [](bool nearFirst) {
        auto mesh = std::make_shared<Mesh>();
        const float zs[2] = {nearFirst ? 1.0f : 0.0f, nearFirst ? 0.0f : 1.0f};
        for (int i = 0; i < 2; ++i) {
            const std::uint32_t b = std::uint32_t(mesh->positions.size());
            mesh->positions.insert(mesh->positions.end(),
                                   {{-1, -1, zs[i]}, {1, -1, zs[i]}, {0, 1, zs[i]}});
            mesh->triangles.push_back({b, b + 1, b + 2});
            mesh->triangleMaterials.push_back(zs[i] > 0 ? 1 : 0);
        }
        mesh->normals.assign(6, {0, 0, 1});
        Material red, green;
        red.emission = {1, 0, 0, 1};
        green.emission = {0, 1, 0, 1};
        mesh->materials = {red, green};
        Scene s = triangleScene();
        s.instances[0].mesh = mesh;
        return s;
    };
    const Frame a = render(make(true), smallImage(RenderMode::flat));
    const Frame b = render(make(false), smallImage(RenderMode::flat));
    EXPECT_EQ(a.rgba, b.rgba);
    EXPECT_EQ(a.pixel(100, 110)[1], 255);  // green, the nearer one (emission 1 clamps to 255)
}

}  // namespace
}  // namespace facet
