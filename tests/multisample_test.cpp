// Multisampling against what it must give, worked out here: a half-plane's coverage of each
// pixel counted over the standard sample positions, and the center's depth and item buffer
// unchanged by the samples. (4 samples against OpenGL itself: parity_test's MultisampleParity.)
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

#include <facet/facet.hpp>

#include "test_scenes.hpp"

namespace facet {
namespace {

constexpr int kSide = 64;

// The standard positions (Direct3D 11's, which Vulkan adopted), in sixteenths of a pixel from
// its lower-left corner in GL's window space (y up), as llvmpipe places them in a framebuffer.
std::vector<glm::ivec2> standardPositions(int samples) {
    switch (samples) {
        case 1:
            return {{8, 8}};
        case 2:
            return {{12, 12}, {4, 4}};
        case 4:
            return {{6, 2}, {14, 6}, {2, 10}, {10, 14}};
        case 8:
            return {{9, 5}, {7, 11}, {13, 9}, {5, 3}, {3, 13}, {1, 7}, {11, 15}, {15, 1}};
        default:
            return {{9, 9},  {7, 5}, {5, 10}, {12, 7}, {3, 6}, {10, 13}, {13, 11}, {11, 3},
                    {6, 14}, {8, 1}, {4, 2},  {2, 12}, {0, 8}, {15, 4},  {14, 15}, {1, 0}};
    }
}

// A white emissive quad over black, seen orthographically one world unit a pixel (window x =
// world x + 32, the same for y, up): one side from (ax, ay) to (bx, by) crosses the image, the
// opposite side `far` pixels away, off it, and the other two beyond the image's edges.
// Coordinates in 1/256 of a pixel (facet snaps to that, and GL's llvmpipe too), ax even, ay odd
// and bx − ax odd: the edge's function at a sample (a multiple of 16 in both) is then odd, never
// 0, and no sample lies on it. (The quad's diagonal covers each sample once, by the fill rule.)
struct HalfPlane {
    std::int64_t ax, ay, bx, by;  // window space, 1/256 pixel
    glm::ivec2 far;               // pixels, from the edge to the opposite side
};

Scene halfPlaneScene(const HalfPlane& h) {
    auto mesh = std::make_shared<Mesh>();
    auto world = [](std::int64_t x, std::int64_t y) {
        return glm::vec3(float(x) / 256.0f - 32.0f, float(y) / 256.0f - 32.0f, 0.0f);
    };
    const std::int64_t fx = std::int64_t(h.far.x) * 256, fy = std::int64_t(h.far.y) * 256;
    mesh->positions = {world(h.ax, h.ay), world(h.bx, h.by), world(h.bx + fx, h.by + fy),
                       world(h.ax + fx, h.ay + fy)};
    mesh->triangles = {{0, 1, 2}, {0, 2, 3}};
    mesh->normals.assign(4, {0, 0, 1});
    mesh->triangleMaterials = {0, 0};
    Material white;
    white.ambient = white.diffuse = white.specular = {0, 0, 0, 1};
    white.emission = {1, 1, 1, 1};
    mesh->materials = {white};
    return testing::headOnScene(mesh, float(kSide));
}

// How many of the pixel's samples lie on the quad's side of the edge.
int samplesInside(const HalfPlane& h, const std::vector<glm::ivec2>& positions, int x, int yUp) {
    // Side of a point p: the sign of (b − a) × (p − a), the quad's that of a + far.
    auto side = [&](std::int64_t px, std::int64_t py) {
        return (h.bx - h.ax) * (py - h.ay) - (h.by - h.ay) * (px - h.ax);
    };
    const bool quadPositive = side(h.ax + h.far.x * 256, h.ay + h.far.y * 256) > 0;
    int inside = 0;
    for (const glm::ivec2& p : positions) {
        const std::int64_t e =
            side(std::int64_t(x) * 256 + 16 * p.x, std::int64_t(yUp) * 256 + 16 * p.y);
        inside += (e > 0) == quadPositive;
    }
    return inside;
}

TEST(Multisample, AHalfPlaneCoversEachPixelByItsSamplesInside) {
    // Edges steep and shallow, leaning either way, so that every sample's x and y both matter.
    const HalfPlane planes[] = {
        {30 * 256 + 2, -1 * 256 + 1, 40 * 256 + 5, 65 * 256 + 1, {-100, 0}},   // steep, right
        {40 * 256 + 6, -1 * 256 + 3, 22 * 256 + 1, 65 * 256 + 3, {100, 0}},    // steep, left
        {-1 * 256 + 4, 20 * 256 + 7, 65 * 256 + 1, 41 * 256 + 7, {0, -100}},   // shallow, rising
        {-1 * 256 + 10, 45 * 256 + 9, 65 * 256 + 3, 30 * 256 + 11, {0, 100}},  // shallow, falling
    };
    for (int samples : {1, 2, 4, 8, 16}) {
        const std::vector<glm::ivec2> positions = standardPositions(samples);
        for (const HalfPlane& h : planes) {
            ASSERT_NE(h.ax % 2, 1);
            ASSERT_EQ((h.ay % 2 + 2) % 2, 1);
            ASSERT_EQ(((h.bx - h.ax) % 2 + 2) % 2, 1);
            RenderOptions o;
            o.width = o.height = kSide;
            applyMode(o, RenderMode::flat);
            o.samples = samples;
            const Frame frame = render(halfPlaneScene(h), o);
            int wrong = 0, partial = 0;
            for (int row = 0; row < kSide; ++row)
                for (int x = 0; x < kSide; ++x) {
                    const int k = samplesInside(h, positions, x, kSide - 1 - row);
                    // the samples' mean of 255 and 0, rounded to nearest
                    const int expected = (255 * k + samples / 2) / samples;
                    partial += k > 0 && k < samples;
                    for (int c = 0; c < 3; ++c) wrong += frame.pixel(x, row)[c] != expected;
                }
            EXPECT_EQ(wrong, 0) << samples << " samples, edge from (" << h.ax << ", " << h.ay
                                << ") to (" << h.bx << ", " << h.by << ")";
            if (samples > 1) EXPECT_GT(partial, kSide / 4);  // the edge is antialiased
        }
    }
}

TEST(Multisample, DepthAndLinesStayThoseOfThePixelCenters) {
    // A shaded bunny with its hidden-line edges drawn over it: the depth and the lines come from
    // the pixel centers, whatever the samples, so only the surfaces' colors differ.
    Mesh bunny = loadMesh(FACET_SOURCE_DIR "/data/bunny.ply");
    prepareNormals(bunny, {});
    Scene scene;
    Instance instance;
    instance.mesh = std::make_shared<const Mesh>(std::move(bunny));
    instance.material = findMaterial("gold");
    scene.instances.push_back(instance);
    frameSphere(scene.camera, scene.boundingSphere(), orbitDirection(30, 20), 4.0f / 3.0f);
    RenderOptions o;
    o.width = 320;
    o.height = 240;
    o.lines.edges = EdgeSet::all;
    o.lines.removeHidden = true;
    o.lines.polylines = true;
    const Frame one = render(scene, o);
    o.samples = 4;
    const Frame four = render(scene, o);
    EXPECT_EQ(one.depth, four.depth);
    ASSERT_EQ(one.visibleLines.points.size(), four.visibleLines.points.size());
    EXPECT_EQ(one.visibleLines.points, four.visibleLines.points);
    EXPECT_NE(one.rgba, four.rgba);
}

TEST(Multisample, RefusesWhatItCannotDo) {
    Scene scene;
    Instance instance;
    instance.mesh = std::make_shared<const Mesh>(makeSphere(2));
    scene.instances.push_back(instance);
    frameSphere(scene.camera, scene.boundingSphere(), orbitDirection(0, 0), 1.0f);
    RenderOptions o;
    o.width = o.height = 32;
    for (int samples : {0, 3, 5, 32, -4}) {
        o.samples = samples;
        EXPECT_THROW(render(scene, o), Error) << samples;
    }
    o.samples = 4;
    o.shadows.method = ShadowMethod::map;
    EXPECT_THROW(render(scene, o), Error);
    o.shadows.method = ShadowMethod::off;
    o.width = o.height = kMaxImageSide;  // 4 samples of 2^28 pixels: more than a frame holds
    EXPECT_THROW(render(scene, o), Error);
}

}  // namespace
}  // namespace facet
