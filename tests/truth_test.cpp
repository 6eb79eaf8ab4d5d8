// Whole frames against truth worked out by hand or by geometry, each aimed at a part of the
// renderer whose breakage the OpenGL comparisons could miss: normals through the normal matrix,
// the specular term, the near and far planes, perspective-correct interpolation, lines hidden
// by other surfaces, and the dash and faint styles of hidden lines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <facet/facet.hpp>

namespace facet {
namespace {

constexpr int kSize = 200;

// An orthographic camera on +Z looking at the origin, the view 4 units high: 50 px a unit.
Camera orthoCamera(float viewHeight = 4.0f) {
    Camera c;
    c.projection = Projection::orthographic;
    c.eye = {0, 0, 5};
    c.orthoHeight = viewHeight;
    c.near = 1;
    c.far = 10;
    return c;
}

std::shared_ptr<Mesh> triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 normal) {
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = {a, b, c};
    mesh->normals = {normal, normal, normal};
    mesh->triangles = {{0, 1, 2}};
    mesh->triangleMaterials = {0};
    mesh->materials = {Material{}};
    return mesh;
}

RenderOptions options(Shading shading, int width = kSize, int height = kSize) {
    RenderOptions o;
    o.width = width;
    o.height = height;
    o.shading = shading;
    return o;
}

// The mesh seen by a perspective camera at the origin looking down −Z, 90° high.
Scene fromTheOrigin(std::shared_ptr<const Mesh> mesh, float near, float far) {
    Scene s;
    s.instances = {{std::move(mesh), glm::mat4(1.0f), std::nullopt}};
    s.camera.eye = {0, 0, 0};
    s.camera.target = {0, 0, -1};
    s.camera.fovY = 90;
    s.camera.near = near;
    s.camera.far = far;
    return s;
}

// The red channel at a pixel.
int red(const Frame& f, int x, int y) {
    return f.pixel(x, y)[0];
}

TEST(Truth, NormalsGoThroughTheNormalMatrix) {
    // GL's default light (white, directional from +Z) and material (ambient 0.2, diffuse 0.8)
    // under the scene ambient 0.2: c = 0.04 + 0.8·(n·L), L = (0,0,1).
    Scene s;
    s.camera = orthoCamera();
    const auto facing = triangle({-1, -1, 0}, {1, -1, 0}, {0, 1, 0}, {0, 0, 1});
    // Rotated 60° about +Y: n = (sin 60°, 0, cos 60°), n·L = 0.5: c = 0.44 → 112.2 → 112.
    s.instances = {{facing, glm::rotate(glm::mat4(1.0f), glm::radians(60.0f), {0, 1, 0}), {}}};
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong})
        EXPECT_EQ(red(render(s, options(shading)), 100, 110), 112) << int(shading);
    // Scaled by (2, 1, 1) a triangle in the plane x + z = 0, object normal (1,0,1)/√2: the
    // world normal is S⁻ᵀn ∝ (0.5, 0, 1), n·L = 1/√1.25 = 0.8944: c = 0.7555 → 192.7 → 193
    // (S·n instead would give n·L = 0.447: 101).
    const auto slanted = triangle({-0.5f, -1, 0.5f}, {0.5f, -1, -0.5f}, {0, 1, 0},
                                  glm::normalize(glm::vec3(1, 0, 1)));
    s.instances = {{slanted, glm::scale(glm::mat4(1.0f), {2, 1, 1}), {}}};
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong})
        EXPECT_EQ(red(render(s, options(shading)), 100, 110), 193) << int(shading);
    // Mirrored by (−1, 1, 1): it winds the other way on screen, but its outside still faces
    // the light: c = 0.84 → 214.2 → 214 (lit from behind it would be 0.04 → 10).
    s.instances = {{facing, glm::scale(glm::mat4(1.0f), {-1, 1, 1}), {}}};
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong})
        EXPECT_EQ(red(render(s, options(shading)), 100, 110), 214) << int(shading);
}

TEST(Truth, SpecularHighlightByHand) {
    // Facing the default light with the infinite viewer: H = L = V = (0,0,1), n·H = 1, so the
    // highlight is the whole specular color whatever the exponent. Diffuse 0.3, specular 0.5,
    // ambient 0.2: c = 0.04 + 0.3 + 0.5 = 0.84 → 214; without the specular term 0.34 → 87.
    Scene s;
    s.camera = orthoCamera();
    Material m;
    m.diffuse = {0.3f, 0.3f, 0.3f, 1};
    m.specular = {0.5f, 0.5f, 0.5f, 1};
    m.shininess = 20;
    s.instances = {{triangle({-1, -1, 0}, {1, -1, 0}, {0, 1, 0}, {0, 0, 1}), glm::mat4(1.0f), m}};
    for (SpecularModel model : {SpecularModel::blinn, SpecularModel::phong}) {
        s.lightModel.specular = model;
        for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong})
            EXPECT_EQ(red(render(s, options(shading)), 100, 110), 214) << int(shading);
    }
}

TEST(Truth, NearAndFarPlanesCutWhatLiesBeyondThem) {
    // A perspective camera at the origin looking down −Z, near 1, far 10. Emissive squares
    // facing it: red across the whole view at z = −0.5 (nearer than the near plane), green
    // over the middle at z = −5, blue across the whole view at z = −20 (past the far plane).
    // Only the green one may show: green in the middle, the background elsewhere.
    auto square = [](float z, float half) {
        return std::vector<glm::vec3>{
            {-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}};
    };
    auto mesh = std::make_shared<Mesh>();
    const float sizes[3][2] = {{-0.5f, 1.0f}, {-5.0f, 1.0f}, {-20.0f, 40.0f}};
    for (int k = 0; k < 3; ++k) {
        const std::uint32_t b = std::uint32_t(mesh->positions.size());
        for (const glm::vec3& p : square(sizes[k][0], sizes[k][1])) mesh->positions.push_back(p);
        mesh->triangles.push_back({b, b + 1, b + 2});
        mesh->triangles.push_back({b, b + 2, b + 3});
        mesh->triangleMaterials.insert(mesh->triangleMaterials.end(),
                                       {std::uint32_t(k), std::uint32_t(k)});
    }
    mesh->normals.assign(mesh->positions.size(), {0, 0, 1});
    for (int k = 0; k < 3; ++k) {
        Material m;
        m.ambient = m.diffuse = m.specular = {0, 0, 0, 1};
        m.emission = {k == 0 ? 1.0f : 0.0f, k == 1 ? 1.0f : 0.0f, k == 2 ? 1.0f : 0.0f, 1};
        mesh->materials.push_back(m);
    }
    const Scene s = fromTheOrigin(mesh, 1, 10);
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        const Frame f = render(s, options(shading));
        // The green square at z = −5 spans ±1 of the ±5 in view: the middle fifth (80..120).
        const std::uint8_t* middle = f.pixel(100, 100);
        EXPECT_EQ(middle[0], 0);
        EXPECT_EQ(middle[1], 255);
        for (const auto [x, y] : {std::pair{10, 10}, {190, 100}, {100, 190}}) {
            const std::uint8_t* p = f.pixel(x, y);
            EXPECT_EQ(p[0] + p[1] + p[2], 0) << x << "," << y << " mode " << int(shading);
            EXPECT_EQ(f.depth[std::size_t(y) * kSize + x], 1.0f);
        }
    }
}

TEST(Truth, PerspectiveCorrectInterpolation) {
    // A floor square, y = −1, from z = −1.5 to z = −40, under a perspective camera at the origin
    // looking down −Z; its normals lean from (−1,1,0)/√2 at its near corners to (1,1,0)/√2 at
    // its far ones; light from (1,1,0) (directional), so n·L runs from 0 near to 1 far;
    // emission and ambient 0, diffuse 1. At a pixel,
    // the ray from the eye meets the floor at P; GL's perspective-correct weights are P's
    // barycentrics in the triangle, so phong lights normalize(Σ wᵢnᵢ) and gouraud interpolates
    // the vertex colors nᵢ·L with them. (Interpolated in screen space instead, the weights would
    // be those of the pixel in the projected triangle: far off at a receding floor.)
    auto mesh = std::make_shared<Mesh>();
    const glm::vec3 nearN = glm::normalize(glm::vec3(-1, 1, 0)),
                    farN = glm::normalize(glm::vec3(1, 1, 0));
    mesh->positions = {{-2, -1, -1.5f}, {2, -1, -1.5f}, {2, -1, -40}, {-2, -1, -40}};
    mesh->normals = {nearN, nearN, farN, farN};
    mesh->triangles = {{0, 1, 2}, {0, 2, 3}};
    mesh->triangleMaterials = {0, 0};
    Material m;
    m.ambient = m.specular = m.emission = {0, 0, 0, 1};
    m.diffuse = {1, 1, 1, 1};
    mesh->materials = {m};
    Scene s = fromTheOrigin(mesh, 0.5f, 100);
    Light light;
    light.position = {1, 1, 0, 0};
    s.lights = {light};
    s.lightModel.ambient = {0, 0, 0, 1};
    const Frame phong = render(s, options(Shading::phong));
    const Frame gouraud = render(s, options(Shading::gouraud));
    // Pixel centers on the image's vertical midline, below the horizon: the ray through
    // (x_ndc, y_ndc) is (x_ndc, y_ndc, −1) at fovY 90 in a square image.
    // (The floor's near edge, z = −1.5, is at y_ndc = −2/3: row 166.)
    const glm::vec3 toLight = glm::normalize(glm::vec3(1, 1, 0));
    for (int row : {104, 110, 120, 135, 150, 164}) {
        const float yNdc = 1.0f - 2.0f * (float(row) + 0.5f) / kSize;
        const float t = -1.0f / yNdc;  // the ray reaches y = −1
        const float z = -t;            // P = (0, −1, z) on the midline x = 0
        // Between the near (z = −1.5) and far (z = −40) corners, the normal's blend is linear
        // in z along the floor (both triangles agree on the midline's blend).
        const float f = (z + 1.5f) / (-40.0f + 1.5f);
        const glm::vec3 n = glm::normalize((1 - f) * nearN + f * farN);
        const float expectPhong = std::max(glm::dot(n, toLight), 0.0f) * 255.0f;
        const float expectGouraud = ((1 - f) * std::max(glm::dot(nearN, toLight), 0.0f) +
                                     f * std::max(glm::dot(farN, toLight), 0.0f)) *
                                    255.0f;
        EXPECT_NEAR(phong.pixel(100, row)[0], expectPhong, 1.0f) << "row " << row;
        EXPECT_NEAR(gouraud.pixel(100, row)[0], expectGouraud, 1.0f) << "row " << row;
    }
}

// A line drawing of two meshes under the orthographic camera, 400 px for 8 units (50 px a
// unit, world y = 0 at row 200): a wall (a square at z = 0, x in [−4, 4], y in [−1, 1]) in
// front of a triangle at z = −1 whose bottom edge runs along y = 0.19 (through the centers of
// row 190) from x = −3 to 3, wholly behind the wall, and whose apex (0, 2.5) stands above it.
Scene wallScene() {
    auto wall = std::make_shared<Mesh>();
    wall->positions = {{-4, -1, 0}, {4, -1, 0}, {4, 1, 0}, {-4, 1, 0}};
    wall->triangles = {{0, 1, 2}, {0, 2, 3}};
    wall->materials = {Material{}};
    auto behind = std::make_shared<Mesh>();
    behind->positions = {{-3, 0.19f, -1}, {3, 0.19f, -1}, {0, 2.5f, -1}};
    behind->triangles = {{0, 1, 2}};
    behind->materials = {Material{}};
    Scene s;
    s.instances = {{wall, glm::mat4(1.0f), std::nullopt}, {behind, glm::mat4(1.0f), std::nullopt}};
    s.camera = orthoCamera(8.0f);
    return s;
}

RenderOptions outlineOn(int size, HiddenStyle hidden, float width) {
    RenderOptions o;
    o.width = o.height = size;
    applyMode(o, RenderMode::outline);
    o.background = {1, 1, 1, 1};
    o.lines.hidden = hidden;
    o.lines.width = width;
    return o;
}

TEST(Truth, LinesBehindAnotherSurfaceAreHidden) {
    // The wall's border is drawn; of the triangle, only what stands above the wall (y > 1,
    // rows < 150). Its bottom edge (row 190) and the feet of its sides are hidden: no ink
    // anywhere inside the wall's square but along the wall's own border.
    const Frame f = render(wallScene(), outlineOn(400, HiddenStyle::off, 1.0f));
    int inkInside = 0;
    for (int y = 153; y <= 247; ++y)
        for (int x = 3; x <= 396; ++x) inkInside += red(f, x, y) < 128;
    EXPECT_EQ(inkInside, 0);
    // The sides above the wall are drawn: at row 100 (y = 2.01) they pass x = ±3·0.49/2.31,
    // ±0.636 units, 31.8 px either side of the middle.
    int left = 255, right = 255;
    for (int x = 160; x <= 176; ++x) left = std::min(left, red(f, x, 100));
    for (int x = 224; x <= 240; ++x) right = std::min(right, red(f, x, 100));
    EXPECT_LT(left, 64);
    EXPECT_LT(right, 64);
    // The wall's top border, at y = 1: between rows 149 and 150, half on each.
    EXPECT_LT(std::min(red(f, 200, 149), red(f, 200, 150)), 160);
}

TEST(Truth, HiddenLinesDashedAndFaintAsDocumented) {
    // Dashed: 4 on, 3 off, times the width (2 px): along the bottom edge, which lies wholly
    // hidden on row 190, dashes start every 14 px and are 8 px long plus their round caps (w/2
    // at each end): 10 px of ink, 4 px of gap.
    const Frame dashed = render(wallScene(), outlineOn(400, HiddenStyle::dashed, 2.0f));
    std::vector<int> starts, lengths;
    bool on = false;
    for (int x = 60; x < 340; ++x) {  // x = −2.8 … 2.8, away from the edge's ends
        const bool ink = red(dashed, x, 190) < 128;
        if (ink && !on) starts.push_back(x), lengths.push_back(0);
        if (ink) ++lengths.back();
        on = ink;
    }
    ASSERT_GE(starts.size(), 15u);
    for (std::size_t i = 2; i + 1 < starts.size(); ++i) {  // whole dashes, inside the range
        EXPECT_NEAR(starts[i] - starts[i - 1], 14, 1) << "dash " << i;
        EXPECT_NEAR(lengths[i], 10, 1) << "dash " << i;
    }
    // Faint: the line color at a third of its opacity. A 3 px black line fully covers row 190's
    // centers, so they are 255·(1 − 1/3) = 170 there; the sides above the wall stay black.
    const Frame faint = render(wallScene(), outlineOn(400, HiddenStyle::faint, 3.0f));
    for (int x = 100; x <= 300; x += 25) EXPECT_NEAR(red(faint, x, 190), 170, 2) << x;
    int darkest = 255;
    for (int x = 160; x <= 176; ++x) darkest = std::min(darkest, red(faint, x, 100));
    EXPECT_LE(darkest, 5);
}

}  // namespace
}  // namespace facet
