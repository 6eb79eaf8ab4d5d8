// Translucent surfaces: composited back to front per pixel, whatever order their triangles come
// in, exact where they pass through each other, bounded where too many pile up, and the lines
// drawn among them.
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

// Lines among translucent surfaces (--edges): black borders 3 px wide over an opaque green wall
// (z = −3) and an opaque blue post (z = −2, |y| ≤ 1/2), and a red sheet of alpha 1/2 over the
// left half (x ≤ 0) that leans toward the viewer away from its right border, z = −1 − x/2. By
// hand, a line's pixels within a pixel of it covered wholly, and the line under what is in front:
//   the post's top border right of the sheet: black, (0, 0, 0, 1);
//   the same border under the sheet: 1/2·R + 1/2·black = (1/2, 0, 0), alpha 1/2 + 1/2 = 1;
//   the sheet's own right border, half a pixel inside the sheet, where the sheet is nearer than
//   the border by 0.01 (a line is not hidden by its own face): black;
//   a pixel and a half inside (coverage 1/2): the line over the sheet over the wall,
//   1/2·black + 1/2·(1/2·R + 1/2·G) = (1/4, 1/4, 0); the sheet over the line would give
//   (1/2, 1/4, 0).
TEST(Blending, LinesAreDrawnUnderTheTranslucentSurfacesInFrontOfThem) {
    Scene s = lookingDown();
    s.instances.push_back(
        {quad(-3.5f, 3.5f, -3.5f, 3.5f, -3, 0), glm::mat4(1.0f), glass({0, 1, 0}, 1)});
    s.instances.push_back({quad(-3, 3, -0.5f, 0.5f, -2, 0), glm::mat4(1.0f), glass({0, 0, 1}, 1)});
    s.instances.push_back(
        {quad(-3.5f, 0, -3, 3, -1, -0.5f), glm::mat4(1.0f), glass({1, 0, 0}, 0.5f)});
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        SCOPED_TRACE(int(shading));
        RenderOptions o = optionsFor(shading);
        o.lines.edges = EdgeSet::feature;
        o.lines.width = 3;
        const Frame f = render(s, o);
        expectRgba(at(f, 2, 0.5f), {0, 0, 0, 1}, "the post's border, no sheet in front");
        expectRgba(at(f, -2, 0.5f), {0.5f, 0, 0, 1}, "the post's border under the sheet");
        expectRgba(at(f, -2, 0), {0.5f, 0, 0.5f, 1}, "the sheet over the post");
        expectRgba(at(f, -0.02f, 2), {0, 0, 0, 1}, "the sheet's border, on the sheet");
        expectRgba(at(f, -0.06f, 2), {0.25f, 0.25f, 0, 1}, "the border's edge, over the sheet");
        // Any thread count, the same bytes.
        o.threads = 1;
        EXPECT_TRUE(render(s, o).rgba == f.rgba);
    }
}

// A closed translucent box shows its back: the edges of its back faces are drawn (an opaque
// box's are hidden without a test), under its front faces. Emission-only red, alpha 1/2, over a
// white wall, feature edges black and 3 px wide. By hand, through the box: back face, then the
// front one, 1/2·R + 1/2·(1/2·R + 1/2·W) = (1, 1/4, 1/4); on a back edge between them:
// 1/2·R + 1/2·black = (1/2, 0, 0).
TEST(Blending, TheBackEdgesOfATranslucentClosedBoxAreDrawnUnderItsFront) {
    Scene s = lookingDown();
    s.instances.push_back(
        {quad(-3.5f, 3.5f, -3.5f, 3.5f, -5, 0), glm::mat4(1.0f), glass({1, 1, 1}, 1)});
    auto box = std::make_shared<Mesh>();
    for (int k = 0; k < 8; ++k)
        box->positions.push_back(
            {k & 1 ? 1.0f : -1.0f, k & 2 ? 1.0f : -1.0f, k & 4 ? 1.0f : -1.0f});
    // Counter-clockwise seen from outside.
    box->triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                      {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    const glm::mat4 turn = glm::rotate(glm::rotate(glm::mat4(1.0f), 0.6f, glm::vec3(1, 0, 0)), 0.7f,
                                       glm::vec3(0, 1, 0));
    s.instances.push_back({box, turn, glass({1, 0, 0}, 0.5f)});
    // The corner farthest from the eye (on −z): its three faces face away, and the middle of
    // each of its edges lies inside the outline, 13 to 16 px from any front edge.
    int far = 0;
    for (int k = 1; k < 8; ++k)
        if ((turn * glm::vec4(box->positions[k], 1)).z <
            (turn * glm::vec4(box->positions[far], 1)).z)
            far = k;
    RenderOptions o = optionsFor(Shading::flat);
    o.lines.edges = EdgeSet::feature;
    o.lines.width = 3;
    const Frame f = render(s, o);
    for (int axis : {1, 2, 4}) {
        const glm::vec3 middle =
            glm::vec3(turn * glm::vec4(box->positions[far] + 0.5f * (box->positions[far ^ axis] -
                                                                     box->positions[far]),
                                       1));
        expectRgba(at(f, middle.x, middle.y), {0.5f, 0, 0, 1}, "a back edge, under the front");
    }
    expectRgba(at(f, 0.4f, -0.8f), {1, 0.25f, 0.25f, 1}, "through the box, 12 px from any edge");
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
    HugePageVector<std::uint8_t> first, firstLined;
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
        // And with the feature lines among them (solid: dashes follow the chaining).
        RenderOptions lined = o;
        lined.lines.edges = EdgeSet::feature;
        lined.lines.width = 1.5f;
        const Frame g = render(s, lined);
        if (run == 0) {
            first = f.rgba;
            firstLined = g.rgba;
            EXPECT_NE(first, firstLined);
            continue;
        }
        EXPECT_EQ(std::memcmp(f.rgba.data(), first.data(), first.size()), 0)
            << "order " << run << ", " << o.threads << " threads";
        EXPECT_EQ(std::memcmp(g.rgba.data(), firstLined.data(), firstLined.size()), 0)
            << "with lines, order " << run << ", " << o.threads << " threads";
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
