// The same scene gives the same bytes whatever the thread count: tiles are owned by one thread
// at a time and drawn in submission order; lines are cut in fixed blocks and their coverage is a
// maximum, which no order changes.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>

#include <tbb/task_arena.h>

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
    // (and the shaded modes multisampled)
    for (auto [mode, samples] : {std::pair{RenderMode::flat, 1},
                                 {RenderMode::gouraud, 1},
                                 {RenderMode::phong, 1},
                                 {RenderMode::wireframe, 1},
                                 {RenderMode::hiddenLine, 1},
                                 {RenderMode::outline, 1},
                                 {RenderMode::gouraud, 4},
                                 {RenderMode::phong, 8}}) {
        RenderOptions options;
        options.width = 1024;
        options.height = 768;
        applyMode(options, mode);
        options.samples = samples;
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
        if (isLineMode(mode) || mode == RenderMode::phong)
            EXPECT_GT(one.visibleLines.count(), 100u);
    }
}

// Normals summed in parallel (each task its own range of vertices, every face in order) are the
// bits one thread sums, and so is the weld: the 121k-triangle engine, welded and smoothed in
// arenas of 1, 2 and 7 threads.
TEST(Determinism, NormalsAreTheSameBitsForAnyThreadCount) {
    const Mesh loaded = loadMesh(std::string(ASSIMP_MODELS) +
                                 "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
    std::vector<Mesh> prepared;
    for (int threads : {1, 2, 7}) {
        Mesh m = loaded;
        tbb::task_arena(threads).execute([&] { prepareNormals(m, {true, 180.0f}); });
        prepared.push_back(std::move(m));
    }
    ASSERT_FALSE(prepared[0].normals.empty());
    for (std::size_t k = 1; k < prepared.size(); ++k) {
        EXPECT_TRUE(prepared[k].positions == prepared[0].positions);
        EXPECT_TRUE(prepared[k].triangles == prepared[0].triangles);
        EXPECT_EQ(std::memcmp(prepared[k].normals.data(), prepared[0].normals.data(),
                              prepared[0].normals.size() * sizeof(glm::vec3)),
                  0);
    }
}

}  // namespace
}  // namespace facet
