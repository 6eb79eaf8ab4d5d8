// The same scene gives the same bytes whatever the thread count: tiles are owned by one thread
// at a time and drawn in submission order; lines are cut in fixed blocks and their coverage is a
// maximum, which no order changes.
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
    for (RenderMode mode : {RenderMode::flat, RenderMode::gouraud, RenderMode::phong,
                            RenderMode::wireframe, RenderMode::hiddenLine, RenderMode::outline}) {
        RenderOptions options;
        options.width = 1024;
        options.height = 768;
        applyMode(options, mode);
        options.lines.polylines = true;
        // Lines: hidden parts dashed and intersections too, so every line path runs.
        if (mode == RenderMode::hiddenLine || mode == RenderMode::outline) {
            options.lines.hidden = HiddenStyle::dashed;
            options.lines.intersections = true;
        }
        if (mode == RenderMode::phong) options.lines.edges = EdgeSet::feature;
        options.threads = 1;
        const Frame one = render(scene, options);
        options.threads = 2;
        const Frame two = render(scene, options);
        options.threads = 7;
        const Frame seven = render(scene, options);
        EXPECT_TRUE(one.rgba == two.rgba) << int(mode);
        EXPECT_TRUE(one.rgba == seven.rgba) << int(mode);
        EXPECT_TRUE(one.depth == two.depth && one.depth == seven.depth) << int(mode);
        EXPECT_TRUE(one.visibleLines.points == seven.visibleLines.points &&
                    one.visibleLines.offsets == seven.visibleLines.offsets &&
                    one.hiddenLines.points == seven.hiddenLines.points &&
                    one.visibleLines.points == two.visibleLines.points)
            << int(mode);
        std::size_t drawn = 0;
        for (float z : one.depth) drawn += z < 1.0f;
        if (mode != RenderMode::wireframe) EXPECT_GT(drawn, one.depth.size() / 10);
        if (isLineMode(mode) || mode == RenderMode::phong) EXPECT_GT(one.visibleLines.count(), 100u);
    }
}

}  // namespace
}  // namespace facet
