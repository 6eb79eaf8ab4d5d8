// The same scene gives the same bytes whatever the thread count: tiles are owned by one thread
// at a time and drawn in submission order.
#include <gtest/gtest.h>

#include <memory>

#include <facet/facet.hpp>

namespace facet {
namespace {

TEST(Determinism, OneTwoAndSevenThreadsGiveIdenticalBytes) {
    // A 121k-triangle glTF engine with 35 materials: many chunks, every tile busy.
    Mesh mesh = loadMesh(std::string(ASSIMP_MODELS) +
                         "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
    prepareNormals(mesh, {});
    Scene scene;
    scene.instances.push_back(
        {std::make_shared<const Mesh>(std::move(mesh)), glm::mat4(1.0f), std::nullopt});
    frameSphere(scene.camera, scene.boundingSphere(), orbitDirection(35, 25), 4.0f / 3.0f);
    Light light;
    light.position = {1, 2, 3, 0};
    scene.lights = {light};
    for (RenderMode mode : {RenderMode::flat, RenderMode::gouraud, RenderMode::phong}) {
        RenderOptions options;
        options.width = 1024;
        options.height = 768;
        options.mode = mode;
        options.threads = 1;
        const Frame one = render(scene, options);
        options.threads = 2;
        const Frame two = render(scene, options);
        options.threads = 7;
        const Frame seven = render(scene, options);
        EXPECT_TRUE(one.rgba == two.rgba) << int(mode);
        EXPECT_TRUE(one.rgba == seven.rgba) << int(mode);
        EXPECT_TRUE(one.depth == two.depth && one.depth == seven.depth) << int(mode);
        std::size_t drawn = 0;
        for (float z : one.depth) drawn += z < 1.0f;
        EXPECT_GT(drawn, one.depth.size() / 10);
    }
}

}  // namespace
}  // namespace facet
