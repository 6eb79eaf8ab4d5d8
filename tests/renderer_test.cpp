// A Renderer across many frames: frames a caller keeps stay as they were drawn, buffers are
// reused when nobody keeps them, and what it keeps per mesh (the edges) follows the mesh's
// identity and version; renderers on several threads at once share meshes and draw what each
// draws alone (the ThreadSanitizer build watches them). Truth: a fresh renderer drawing the
// same scene once.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <new>
#include <string>
#include <thread>
#include <vector>

#include <glm/ext/matrix_transform.hpp>

#include <facet/facet.hpp>

#include "test_scenes.hpp"

namespace facet {
namespace {

constexpr int kWidth = 160, kHeight = 120;

std::shared_ptr<Mesh> sphereMesh(int subdivisions) {
    auto mesh = std::make_shared<Mesh>(makeSphere(subdivisions));
    return mesh;
}

Scene sceneOf(std::shared_ptr<const Mesh> mesh, float azimuth) {
    return testing::framedScene(std::move(mesh), azimuth, 20, float(kWidth) / kHeight);
}

RenderOptions shaded() {
    RenderOptions o;
    o.width = kWidth, o.height = kHeight;
    o.shading = Shading::phong;
    return o;
}

RenderOptions outline() {
    return testing::lineDrawingOptions(RenderMode::outline, kWidth, kHeight);
}

bool sameImage(const Frame& a, const Frame& b) {
    return a.width == b.width && a.height == b.height && a.rgba == b.rgba && a.depth == b.depth;
}

TEST(Renderer, VertexColorsOffDrawTheMaterialsAloneAndAMixedSceneKeepsEachMeshsOwn) {
    // A sphere with colors, beside the same sphere without: with RenderOptions::vertexColors
    // off, the colored one is drawn as the plain one; on, differently, while the plain one's
    // pixels are the same either way (its triangles lit with their material), in every mode.
    auto plain = sphereMesh(3);
    auto colored = std::make_shared<Mesh>(*plain);
    for (const glm::vec3& p : colored->positions)
        colored->colors.push_back({0.5f + 0.5f * p.x, 0.5f + 0.5f * p.y, 0.2f, 1.0f});
    auto sceneOf = [](std::shared_ptr<Mesh> left, std::shared_ptr<Mesh> right) {
        Scene s;
        s.instances.push_back(
            {left, glm::translate(glm::mat4(1), glm::vec3(-1.2f, 0, 0)), std::nullopt});
        s.instances.push_back(
            {right, glm::translate(glm::mat4(1), glm::vec3(1.2f, 0, 0)), std::nullopt});
        frameSphere(s.camera, s.boundingSphere(), orbitDirection(0, 0), 2.0f);
        return s;
    };
    for (RenderMode mode : {RenderMode::flat, RenderMode::gouraud, RenderMode::phong}) {
        RenderOptions o;
        o.width = 200;
        o.height = 100;
        applyMode(o, mode);
        const Frame both = render(sceneOf(plain, plain), o);
        const Frame mixed = render(sceneOf(colored, plain), o);
        o.vertexColors = false;
        const Frame off = render(sceneOf(colored, plain), o);
        EXPECT_EQ(off.rgba, both.rgba) << int(mode);
        EXPECT_NE(mixed.rgba, both.rgba) << int(mode);
        // the right half, the plain sphere's, alike with and without the colors beside it
        const std::size_t half = std::size_t(o.width / 2) * 4;
        for (int y = 0; y < o.height; ++y)
            EXPECT_TRUE(
                std::equal(mixed.pixel(100, y), mixed.pixel(100, y) + half, both.pixel(100, y)))
                << int(mode) << " row " << y;
    }
}

TEST(Renderer, AVertexColorsAlphaIsTheSurfacesAlpha) {
    // A square facing the camera, lit head-on by one white light with no ambient anywhere: its
    // color is the vertex color (0.8, 0.4, 0.2) itself (n·L = 1), and the vertex alpha 0.5 blends
    // it over the blue background: (0.4, 0.2, 0.1 + 0.5) = (102, 51, 153) / 255.
    auto square = std::make_shared<Mesh>();
    square->positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    square->normals.assign(4, {0, 0, 1});
    square->colors.assign(4, {0.8f, 0.4f, 0.2f, 0.5f});
    square->triangles = {{0, 1, 2}, {0, 2, 3}};
    square->triangleMaterials = {0, 0};
    Material m;
    m.specular = {0, 0, 0, 1};
    square->materials = {m};
    Scene s = testing::headOnScene(square, 4);
    Light light;
    light.position = {0, 0, 1, 0};
    s.lights = {light};
    s.lightModel.ambient = {0, 0, 0, 1};
    for (RenderMode mode : {RenderMode::flat, RenderMode::gouraud, RenderMode::phong}) {
        RenderOptions o;
        o.width = o.height = 32;
        applyMode(o, mode);
        o.background = {0, 0, 1, 1};
        const Frame f = render(s, o);
        const std::uint8_t* center = f.pixel(16, 16);
        EXPECT_NEAR(center[0], 102, 1) << int(mode);
        EXPECT_NEAR(center[1], 51, 1) << int(mode);
        EXPECT_NEAR(center[2], 153, 1) << int(mode);
        o.blending.enabled = false;  // GL without GL_BLEND: the color, opaque
        const Frame opaque = render(s, o);
        EXPECT_NEAR(opaque.pixel(16, 16)[0], 204, 1) << int(mode);
        EXPECT_NEAR(opaque.pixel(16, 16)[2], 51, 1) << int(mode);
    }
}

TEST(Renderer, ManyFramesEachAsAFreshRendererDrawsIt) {
    // One renderer over 24 frames of changing views, modes and sizes: each the same bytes as a
    // renderer that draws only that frame.
    const std::shared_ptr<const Mesh> mesh = sphereMesh(3);
    Renderer renderer;
    for (int i = 0; i < 24; ++i) {
        const Scene scene = sceneOf(mesh, 15.0f * i);
        RenderOptions options = i % 3 == 0 ? outline() : shaded();
        if (i % 3 == 2) options.shading = Shading::flat, options.lines.edges = EdgeSet::feature;
        if (i % 4 == 1) options.width = 97, options.height = 61;
        const Frame& drawn = renderer.render(scene, options);
        EXPECT_TRUE(sameImage(drawn, render(scene, options))) << "frame " << i;
    }
}

TEST(Renderer, AKeptFrameOutlivesTheNextRender) {
    const std::shared_ptr<const Mesh> mesh = sphereMesh(2);
    Renderer renderer;
    renderer.render(sceneOf(mesh, 0), shaded());
    const std::shared_ptr<const Frame> kept = renderer.keepFrame();
    const Frame before = *kept;  // a copy to compare with
    const Frame& next = renderer.render(sceneOf(mesh, 90), outline());
    EXPECT_NE(&next, kept.get());
    EXPECT_TRUE(sameImage(*kept, before));
    EXPECT_FALSE(sameImage(next, before));  // a line drawing on white, not the shaded sphere
    // Nobody keeps the second frame: the third is drawn into its buffers.
    const std::uint8_t* buffer = next.rgba.data();
    const Frame& third = renderer.render(sceneOf(mesh, 45), outline());
    EXPECT_EQ(third.rgba.data(), buffer);
    EXPECT_TRUE(sameImage(*kept, before));
}

TEST(Renderer, TakeFrameMovesTheFrameOut) {
    const std::shared_ptr<const Mesh> mesh = sphereMesh(2);
    Renderer renderer;
    const std::uint8_t* buffer = renderer.render(sceneOf(mesh, 0), shaded()).rgba.data();
    const Frame taken = renderer.takeFrame();
    EXPECT_EQ(taken.rgba.data(), buffer);  // moved, not copied
    EXPECT_TRUE(sameImage(taken, render(sceneOf(mesh, 0), shaded())));
}

TEST(Renderer, AMeshChangedInPlaceIsDrawnAnewWhenItsVersionSaysSo) {
    // The renderer keeps a mesh's edges by its identity and version: squash the sphere in place
    // and bump the version, and the outline follows the squashed shape.
    const std::shared_ptr<Mesh> mesh = sphereMesh(3);
    Renderer renderer;
    const Scene scene = sceneOf(mesh, 30);
    renderer.render(scene, outline());
    const Frame first = renderer.takeFrame();
    for (glm::vec3& p : mesh->positions) p.y *= 0.4f, p.x += 0.3f * p.y * p.y;
    ++mesh->version;
    const Frame& squashed = renderer.render(scene, outline());
    EXPECT_FALSE(sameImage(squashed, first));
    EXPECT_TRUE(sameImage(squashed, render(scene, outline())));
}

TEST(Renderer, ANewMeshWhereAFreedOneWasIsNotTakenForIt) {
    // Free a mesh and make another of the same counts (it may well land at the same address):
    // its edges are its own.
    Renderer renderer;
    {
        const std::shared_ptr<const Mesh> a = sphereMesh(2);
        renderer.render(sceneOf(a, 0), outline());
    }
    const std::shared_ptr<Mesh> b = sphereMesh(2);
    for (glm::vec3& p : b->positions) p.z *= 0.3f;  // same counts, other shape
    const Scene scene = sceneOf(b, 0);
    EXPECT_TRUE(sameImage(renderer.render(scene, outline()), render(scene, outline())));
}

// A frame of the instances of the frame before copies none of their triangles again (the vertex
// stage keeps them, by each mesh's identity, version and counts, and where it sits in the
// frame). Each change below must still be drawn: half the triangles made empty in place with
// the version bumped; a mesh of the same counts but other triangles where a freed one was;
// the same two instances again after a frame that failed halfway with a shorter mesh.
TEST(Renderer, TrianglesChangedOrReplacedAreDrawnAnew) {
    const auto holed = [](Mesh& mesh) {
        for (std::size_t t = 0; t < mesh.triangles.size() / 2; ++t) mesh.triangles[t] = {0, 0, 0};
    };
    Renderer renderer;
    {
        const std::shared_ptr<Mesh> mesh = sphereMesh(3);
        const Scene scene = sceneOf(mesh, 30);
        renderer.render(scene, shaded());
        const Frame whole = renderer.takeFrame();
        holed(*mesh);
        ++mesh->version;
        const Frame& holedFrame = renderer.render(scene, shaded());
        EXPECT_FALSE(sameImage(holedFrame, whole));
        EXPECT_TRUE(sameImage(holedFrame, render(scene, shaded())));
    }
    {
        // A mesh freed, and another of the same counts and version made at its very address.
        alignas(Mesh) unsigned char storage[sizeof(Mesh)];
        const auto destroy = [](Mesh* m) { m->~Mesh(); };
        std::shared_ptr<Mesh> first(new (storage) Mesh(makeSphere(3)), destroy);
        renderer.render(sceneOf(first, 30), shaded());
        first.reset();
        const std::shared_ptr<Mesh> other(new (storage) Mesh(makeSphere(3)), destroy);
        holed(*other);
        const Scene scene = sceneOf(other, 30);
        EXPECT_TRUE(sameImage(renderer.render(scene, shaded()), render(scene, shaded())));
    }
    const std::shared_ptr<const Mesh> a = sphereMesh(2), b = sphereMesh(3);
    Scene two = sceneOf(a, 30);
    Instance second = two.instances[0];
    second.mesh = b;
    second.model[3] = glm::vec4(0.8f, 0.0f, 0.0f, 1.0f);
    two.instances.push_back(second);
    renderer.render(two, shaded());
    Scene broken = two;
    auto bad = std::make_shared<Mesh>(makeSphere(1));  // fewer triangles than b
    bad->triangles.back().x = 1000000;
    broken.instances[1].mesh = bad;
    EXPECT_THROW(renderer.render(broken, shaded()), Error);
    EXPECT_TRUE(sameImage(renderer.render(two, shaded()), render(two, shaded())));
}

// The subject and problem of the error a render throws, or "" for none.
std::string errorOf(const Scene& scene) {
    try {
        render(scene, shaded());
    } catch (const Error& e) {
        return e.subject() + ": " + e.problem();
    }
    return "";
}

// A light or camera GL would refuse is refused by the render, naming the field (and the light),
// before anything is drawn; the same checks the front ends make (validateLight, validateCamera).
TEST(Renderer, RefusesLightsAndCamerasThatCannotBe) {
    const Scene good = sceneOf(sphereMesh(2), 0);
    ASSERT_EQ(errorOf(good), "");
    auto withLight = [&](auto change) {
        Scene s = good;
        s.lights = {Light{}, Light{}};
        change(s.lights[1]);
        return errorOf(s);
    };
    EXPECT_EQ(withLight([](Light& l) { l.position.w = 0.5f; }),
              "light.position: light 2: w must be 1 (point) or 0 (directional)");
    EXPECT_EQ(withLight([](Light& l) {
                  l.position = {0, 0, 0, 0};
              }),
              "light.position: light 2: a directional light needs a nonzero direction");
    EXPECT_EQ(withLight([](Light& l) { l.constantAttenuation = 0; }),
              "light.attenuation: light 2: needs non-negative factors, not all zero");
    EXPECT_EQ(withLight([](Light& l) { l.linearAttenuation = -1; }),
              "light.attenuation: light 2: needs non-negative factors, not all zero");
    EXPECT_EQ(withLight([](Light& l) { l.spotCutoff = 120; }),
              "light.spot: light 2: the cutoff must lie in [0, 90] degrees, or be 180");
    EXPECT_EQ(withLight([](Light& l) { l.spotExponent = 129; }),
              "light.spot: light 2: the exponent must lie in [0, 128]");
    EXPECT_EQ(withLight([](Light& l) { l.spotCutoff = 30, l.spotDirection = glm::vec3(0); }),
              "light.spot: light 2: needs a nonzero direction");
    EXPECT_EQ(withLight([](Light& l) { l.spotDirection = glm::vec3(0); }), "");  // no cone
    EXPECT_EQ(withLight([](Light& l) { l.position.x = std::nanf(""); }),
              "light.position: light 2: holds a value that is not finite");
    EXPECT_EQ(withLight([](Light& l) { l.specular.g = INFINITY; }),
              "light.specular: light 2: holds a value that is not finite");
    EXPECT_EQ(withLight([](Light& l) { l.spotDirection.z = std::nanf(""); }),
              "light.spot: light 2: the direction holds a value that is not finite");
    auto withCamera = [&](auto change) {
        Scene s = good;
        change(s.camera);
        return errorOf(s);
    };
    EXPECT_EQ(withCamera([](Camera& c) { c.fovY = 180; }),
              "camera.fovY: must lie in [0.1, 179] degrees");
    EXPECT_EQ(withCamera([](Camera& c) { c.near = 0; }), "camera.near: must be above 0");
    EXPECT_EQ(withCamera([](Camera& c) { c.far = c.near; }),
              "camera.far: must be beyond the near plane");
    EXPECT_EQ(withCamera([](Camera& c) { c.eye.y = std::nanf(""); }),
              "camera.eye: holds a value that is not finite");
    EXPECT_EQ(withCamera([](Camera& c) {
                  c.projection = Projection::orthographic, c.orthoHeight = 0, c.fovY = 0;
              }),
              "camera.orthoHeight: must be above 0");
}

TEST(Renderer, RenderersOnSeveralThreadsAtOnceDrawWhatEachDrawsAlone) {
    // Three threads, each with a renderer of its own and each rendering multi-threaded inside,
    // drawing the same meshes (shared, const) in every mode at once: as a batch or a Python
    // pool would. Each frame is the bytes a renderer draws alone.
    const std::shared_ptr<const Mesh> sphere = sphereMesh(3), squashed = [] {
        auto m = sphereMesh(2);
        for (glm::vec3& p : m->positions) p.y *= 0.5f;
        return std::shared_ptr<const Mesh>(m);
    }();
    auto optionsFor = [](int i) {
        RenderOptions o = i % 2 ? outline() : shaded();
        if (i % 3 == 1) o.shading = Shading::gouraud, o.lines.edges = EdgeSet::feature;
        if (i % 4 == 1) {  // every line path: dashes, intersections, vectors
            o.lines.hidden = HiddenStyle::dashed;
            o.lines.intersections = true;
            o.lines.polylines = true;
        }
        o.threads = 2;
        return o;
    };
    constexpr int kThreads = 3, kFrames = 6;
    std::vector<std::vector<Frame>> drawn(kThreads);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
        threads.emplace_back([&, t] {
            Renderer renderer;
            for (int i = 0; i < kFrames; ++i) {
                const Scene scene = sceneOf(i % 2 ? sphere : squashed, 20.0f * (t + i));
                renderer.render(scene, optionsFor(t + i));
                drawn[t].push_back(renderer.takeFrame());
            }
        });
    for (std::thread& t : threads) t.join();
    for (int t = 0; t < kThreads; ++t)
        for (int i = 0; i < kFrames; ++i) {
            const Scene scene = sceneOf(i % 2 ? sphere : squashed, 20.0f * (t + i));
            EXPECT_TRUE(sameImage(drawn[t][i], render(scene, optionsFor(t + i))))
                << "thread " << t << ", frame " << i;
        }
}

}  // namespace
}  // namespace facet
