// Translucent surfaces: composited back to front per pixel, whatever order their triangles come
// in, exact where they pass through each other, and bounded where too many pile up.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include <facet/facet.hpp>

namespace facet {
namespace {

constexpr int kSide = 200;  // pixels; the orthographic view is 8 units tall: 25 px a unit

// A quad over [x0, x1] × [y0, y1] at depth z = z0 + slope·x (toward the viewer on +z).
std::shared_ptr<Mesh> quad(float x0, float x1, float y0, float y1, float z0, float slope) {
    auto m = std::make_shared<Mesh>();
    for (glm::vec2 p : {glm::vec2(x0, y0), glm::vec2(x1, y0), glm::vec2(x1, y1), glm::vec2(x0, y1)})
        m->positions.push_back({p.x, p.y, z0 + slope * p.x});
    const glm::vec3 n = glm::normalize(glm::vec3(-slope, 0, 1));
    m->normals.assign(4, n);
    m->triangles = {{0, 1, 2}, {0, 2, 3}};
    return m;
}

// Unlit: the color is the emission alone, the alpha the diffuse's (GL's).
Material glass(glm::vec3 color, float alpha) {
    Material m;
    m.ambient = {0, 0, 0, 1};
    m.diffuse = {0, 0, 0, alpha};
    m.specular = {0, 0, 0, 1};
    m.emission = glm::vec4(color, 1);
    return m;
}

Scene lookingDown() {
    Scene s;
    s.camera.eye = {0, 0, 20};
    s.camera.projection = Projection::orthographic;
    s.camera.orthoHeight = 8;
    s.camera.near = 1;
    s.camera.far = 40;
    return s;
}

RenderOptions optionsFor(Shading shading) {
    RenderOptions o;
    o.width = o.height = kSide;
    o.shading = shading;
    o.background = {0, 0, 0, 0};
    return o;
}

// The pixel whose center is nearest the world point (x, y).
const std::uint8_t* at(const Frame& f, float x, float y) {
    return f.pixel(int(std::floor(100 + 25 * x)), int(std::floor(100 - 25 * y)));
}

void expectRgba(const std::uint8_t* p, glm::vec4 expected, const char* where) {
    for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(p[k], expected[k] * 255.0f, 1.0f) << where << ", channel " << k;
}

// An opaque green wall behind; a blue sheet (alpha 1/4) at z = 0 and a red one (alpha 1/2) at
// z = x/2, which passes through it along x = 0. By hand, with C = Cs·As + Cd·(1 − As):
//   x > 0, over the wall: red in front of blue: 1/2·R + 1/2·(1/4·B + 3/4·G) = (1/2, 3/8, 1/8)
//   x < 0, over the wall: blue in front of red: 1/4·B + 3/4·(1/2·R + 1/2·G) = (3/8, 3/8, 1/4)
//   the wall's alpha is 1, and stays 1.
//   red and blue alone over the clear background (0, 0, 0, 0), x > 0 (red in front):
//     color 1/2·R + 1/2·(1/4·B) = (1/2, 0, 1/8); alpha (compositing) 1/2 + 1/2·1/4 = 5/8,
//     (gl) 1/4 + 1/2·1/16 = 9/32
//   red alone over the background: color (1/2, 0, 0); alpha 1/2 (compositing), 1/4 (gl).
TEST(Blending, SurfacesThatPassThroughEachOtherCompositeBackToFrontAtEveryPixel) {
    Scene s = lookingDown();
    s.instances.push_back({quad(-3.5f, 3.5f, -1, 1, -3, 0), glm::mat4(1.0f),
                           glass({0, 1, 0}, 1)});  // the wall, opaque
    s.instances.push_back(
        {quad(-3.5f, 3.5f, -2, 2, 0, 0), glm::mat4(1.0f), glass({0, 0, 1}, 0.25f)});
    s.instances.push_back(
        {quad(-3.5f, 3.5f, -3, 3, 0, 0.5f), glm::mat4(1.0f), glass({1, 0, 0}, 0.5f)});
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        SCOPED_TRACE(int(shading));
        RenderOptions o = optionsFor(shading);
        const Frame f = render(s, o);
        expectRgba(at(f, 2, 0), {0.5f, 0.375f, 0.125f, 1}, "red in front, over the wall");
        expectRgba(at(f, -2, 0), {0.375f, 0.375f, 0.25f, 1}, "blue in front, over the wall");
        expectRgba(at(f, 2, 1.5f), {0.5f, 0, 0.125f, 0.625f}, "red over blue, no wall");
        expectRgba(at(f, 2, 2.5f), {0.5f, 0, 0, 0.5f}, "red alone");
        EXPECT_EQ(f.blendMerged, 0u);
        o.blending.alphaChannel = AlphaChannel::gl;
        const Frame g = render(s, o);
        expectRgba(at(g, 2, 1.5f), {0.5f, 0, 0.125f, 9.0f / 32.0f}, "gl alpha, red over blue");
        expectRgba(at(g, 2, 2.5f), {0.5f, 0, 0, 0.25f}, "gl alpha, red alone");
        // Without blending, as GL without GL_BLEND: the nearest surface, opaque.
        o.blending.enabled = false;
        const Frame h = render(s, o);
        expectRgba(at(h, 2, 0), {1, 0, 0, 1}, "no blending: red");
        expectRgba(at(h, -2, 0), {0, 0, 1, 1}, "no blending: blue");
    }
}

// Two translucent spheres through each other, and an opaque one among them, lit: any order of
// the triangles, and any thread count, the same bytes.
TEST(Blending, SameBytesForAnyOrderOfTheTrianglesAndAnyThreadCount) {
    Mesh ball = makeSphere(3);
    Scene s;
    s.camera.eye = {0, 0.5f, 6};
    s.camera.fovY = 40;
    const glm::vec3 centers[3] = {{-0.5f, 0, 0}, {0.5f, 0.2f, 0}, {0, -0.3f, -0.8f}};
    const char* materials[3] = {"emerald", "ruby", "gold"};
    Mesh all;
    for (int k = 0; k < 3; ++k) {
        const std::uint32_t first = std::uint32_t(all.positions.size());
        for (std::size_t v = 0; v < ball.positions.size(); ++v) {
            all.positions.push_back(ball.positions[v] + centers[k]);
            all.normals.push_back(ball.normals[v]);
        }
        for (const glm::uvec3& t : ball.triangles) {
            all.triangles.push_back(t + glm::uvec3(first));
            all.triangleMaterials.push_back(std::uint32_t(k));
        }
        all.materials.push_back(*findMaterial(materials[k]));
    }
    RenderOptions o;
    o.width = 160;
    o.height = 120;
    o.shading = Shading::phong;
    o.background = {0.2f, 0.3f, 0.4f, 0.5f};
    std::vector<std::uint8_t> first;
    std::mt19937 rng(3);
    for (int run = 0; run < 6; ++run) {
        Mesh shuffled = all;
        if (run > 0) {
            std::vector<std::size_t> order(all.triangles.size());
            for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
            std::shuffle(order.begin(), order.end(), rng);
            for (std::size_t i = 0; i < order.size(); ++i) {
                shuffled.triangles[i] = all.triangles[order[i]];
                shuffled.triangleMaterials[i] = all.triangleMaterials[order[i]];
            }
        }
        s.instances = {{std::make_shared<Mesh>(shuffled), glm::mat4(1.0f), std::nullopt}};
        o.threads = run % 2 + 1;
        const Frame f = render(s, o);
        if (run == 0) {
            first = f.rgba;
            continue;
        }
        EXPECT_EQ(std::memcmp(f.rgba.data(), first.data(), first.size()), 0)
            << "order " << run << ", " << o.threads << " threads";
    }
}

// More translucent layers than a pixel keeps exactly: the frame still draws them and says how
// many pixels merged some. Layers of one color merge exactly: 24 of alpha 1/5 over black leave
// C = c·(1 − (4/5)^24).
TEST(Blending, APixelWithMoreLayersThanKeptExactlyMergesTheFarthestAndSaysSo) {
    Scene s = lookingDown();
    constexpr int kLayers = 24;
    static_assert(kLayers > kBlendLayers);
    for (int k = 0; k < kLayers; ++k)
        s.instances.push_back({quad(-1, 1, -1, 1, float(k) * 0.1f, 0), glm::mat4(1.0f),
                               glass({1, 0.5f, 0.25f}, 0.2f)});
    const Frame f = render(s, optionsFor(Shading::flat));
    EXPECT_EQ(f.blendMerged, std::size_t(50 * 50));  // the quads cover 2 × 2 units
    const float covered = 1.0f - std::pow(0.8f, float(kLayers));
    expectRgba(at(f, 0, 0), {covered, 0.5f * covered, 0.25f * covered, covered}, "24 layers");
    // Of other colors and alphas, in any order: what is merged is the same set of fragments,
    // summed in fixed point, so the bytes are the same.
    std::mt19937 rng(9);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (Instance& layer : s.instances)
        layer.material = glass({unit(rng), unit(rng), unit(rng)}, 0.1f + 0.8f * unit(rng));
    const Frame first = render(s, optionsFor(Shading::flat));
    for (int run = 0; run < 4; ++run) {
        std::shuffle(s.instances.begin(), s.instances.end(), rng);
        const Frame again = render(s, optionsFor(Shading::flat));
        EXPECT_EQ(again.blendMerged, first.blendMerged);
        EXPECT_EQ(std::memcmp(again.rgba.data(), first.rgba.data(), first.rgba.size()), 0)
            << "order " << run;
    }
}

// glTF's alpha modes: MASK draws a surface opaque where its alpha reaches the cutoff and not
// at all where it does not; OPAQUE ignores the alpha.
TEST(Blending, MaskedSurfacesAreOpaqueOrNotDrawnAndOpaqueOnesIgnoreTheirAlpha) {
    Scene s = lookingDown();
    auto placed = [](float x, Material m) {
        return Instance{quad(x - 0.5f, x + 0.5f, -0.5f, 0.5f, 0, 0), glm::mat4(1.0f), m};
    };
    Material kept = glass({1, 0, 0}, 0.7f), dropped = glass({0, 1, 0}, 0.5f),
             opaque = glass({0, 0, 1}, 0.5f);
    kept.alphaMode = dropped.alphaMode = AlphaMode::mask;
    kept.alphaCutoff = dropped.alphaCutoff = 0.6f;
    opaque.alphaMode = AlphaMode::opaque;
    s.instances = {placed(-2, kept), placed(0, dropped), placed(2, opaque)};
    const Frame f = render(s, optionsFor(Shading::gouraud));
    expectRgba(at(f, -2, 0), {1, 0, 0, 1}, "masked, over the cutoff");
    expectRgba(at(f, 0, 0), {0, 0, 0, 0}, "masked, under the cutoff: the background");
    expectRgba(at(f, 2, 0), {0, 0, 1, 1}, "opaque");
}

}  // namespace
}  // namespace facet
