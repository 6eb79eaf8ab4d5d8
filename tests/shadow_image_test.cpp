// Shadowed images against geometry: which pixels a render shows in shadow (those that differ
// from the same render without shadows) against the analytic answer, traced by the test's own
// arithmetic from the camera's matrices — a sphere's shadow on a plane (directional: the points
// whose ray toward the light meets the ball; point: whose segment to the light does), a cube's
// on the plane it stands on, a convex object's none on itself — and shadow maps against exact
// shadows on real meshes. Pixels within 1.5 px of the analytic boundary (any pixel of their
// 3×3 neighborhood classified otherwise) are not judged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <facet/facet.hpp>

#include "test_scenes.hpp"

namespace facet {
namespace {

enum Class : std::uint8_t { kLit, kShadowed, kUnsure, kElsewhere };

// A square of side 2·half in the plane y = 0, facing up.
Mesh floorMesh(float half) {
    Mesh m;
    m.positions = {{-half, 0, -half}, {half, 0, -half}, {half, 0, half}, {-half, 0, half}};
    m.triangles = {{0, 2, 1}, {0, 3, 2}};
    m.normals.assign(4, {0, 1, 0});
    return m;
}

// The icosphere of radius 1 moved to `center`, and the radius of the sphere inscribed in its
// facets (its shadow lies between that ball's and the unit ball's).
struct Ball {
    std::shared_ptr<const Mesh> mesh;
    glm::vec3 center;
    float inner = 1.0f;
};

Ball ballAt(int subdivisions, glm::vec3 center) {
    Mesh m = makeSphere(subdivisions);
    Ball b;
    b.center = center;
    for (const glm::uvec3& t : m.triangles) {
        const glm::vec3 a = m.positions[t.x], p = m.positions[t.y], q = m.positions[t.z];
        b.inner =
            std::min(b.inner, std::abs(glm::dot(glm::normalize(glm::cross(p - a, q - a)), a)));
    }
    for (glm::vec3& p : m.positions) p += center;
    prepareNormals(m, {});
    b.mesh = std::make_shared<const Mesh>(std::move(m));
    return b;
}

// The camera ray through the center of pixel (x, y): origin and unit direction, world space.
struct Ray {
    glm::dvec3 origin, direction;
};

Ray pixelRay(const Camera& camera, int width, int height, int x, int y) {
    const glm::dmat4 toWorld =
        glm::inverse(glm::dmat4(camera.projectionMatrix(float(width) / float(height))) *
                     glm::dmat4(camera.viewMatrix()));
    const double nx = 2.0 * (x + 0.5) / width - 1.0, ny = 1.0 - 2.0 * (y + 0.5) / height;
    glm::dvec4 a = toWorld * glm::dvec4(nx, ny, -1, 1), b = toWorld * glm::dvec4(nx, ny, 1, 1);
    a /= a.w, b /= b.w;
    return {glm::dvec3(a), glm::normalize(glm::dvec3(b - a))};
}

// The nearest t > 0 where the ray o + t·d (d unit) meets the ball, if it does.
std::optional<double> hitBall(glm::dvec3 o, glm::dvec3 d, glm::dvec3 c, double r) {
    const double b = glm::dot(d, o - c), k = glm::dot(o - c, o - c) - r * r;
    const double disc = b * b - k;
    if (disc < 0) return std::nullopt;
    const double t0 = -b - std::sqrt(disc), t1 = -b + std::sqrt(disc);
    if (t1 <= 0) return std::nullopt;
    return t0 > 0 ? t0 : t1;
}

// Whether the segment from p toward the light (to it, positional; along it to infinity,
// directional) meets the ball.
bool shadowedByBall(glm::dvec3 p, glm::dvec4 light, glm::dvec3 c, double r) {
    const bool positional = light.w != 0;
    const glm::dvec3 toward = positional ? glm::dvec3(light) - p : glm::dvec3(light);
    const double length = glm::length(toward);
    const std::optional<double> t = hitBall(p, toward / length, c, r);
    return t && (!positional || *t < length);
}

// Which pixels differ between two renders (by more than one step in a channel).
std::vector<bool> differing(const Frame& a, const Frame& b) {
    std::vector<bool> out(std::size_t(a.width) * a.height);
    for (std::size_t i = 0; i < out.size(); ++i)
        for (int k = 0; k < 3; ++k)
            if (std::abs(int(a.rgba[4 * i + k]) - int(b.rgba[4 * i + k])) > 1) out[i] = true;
    return out;
}

struct Judged {
    int judged = 0, shadowedJudged = 0, wrong = 0;
    std::string firstWrong;
};

// The render's shadow mask against the analytic classes, away from every class boundary.
Judged judge(const std::vector<Class>& truth, const std::vector<bool>& shadowed, int width,
             int height) {
    Judged j;
    for (int y = 1; y + 1 < height; ++y)
        for (int x = 1; x + 1 < width; ++x) {
            const Class c = truth[std::size_t(y) * width + x];
            if (c != kLit && c != kShadowed) continue;
            bool clear = true;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    clear = clear && truth[std::size_t(y + dy) * width + x + dx] == c;
            if (!clear) continue;
            ++j.judged;
            if (c == kShadowed) ++j.shadowedJudged;
            if (shadowed[std::size_t(y) * width + x] != (c == kShadowed)) {
                if (j.wrong++ == 0)
                    j.firstWrong = "(" + std::to_string(x) + ", " + std::to_string(y) + ") is " +
                                   (c == kShadowed ? "lit, not shadowed" : "shadowed, not lit");
            }
        }
    return j;
}

constexpr int kWidth = 400, kHeight = 300;

RenderOptions optionsFor(RenderMode mode, ShadowMethod method) {
    RenderOptions o;
    o.width = kWidth;
    o.height = kHeight;
    applyMode(o, mode);
    o.shadows.method = method;
    return o;
}

Camera lookingDown() {
    Camera c;
    c.eye = {0, 7, 7};
    c.target = {0, 0.5, 0};
    c.fovY = 45;
    c.near = 1;
    c.far = 30;
    return c;
}

struct SphereCase {
    const char* name;
    glm::vec4 light;
    RenderMode mode;
    ShadowMethod method;
    float spotCutoff = 180.0f;  // a spot light aimed at the ball's center (a perspective map)
};

class SphereOverPlane : public ::testing::TestWithParam<SphereCase> {};

TEST_P(SphereOverPlane, ShadowIsTheBallsShadowExceptAtItsEdge) {
    const SphereCase& p = GetParam();
    const Ball ball = ballAt(4, {0.3f, 2.2f, -0.2f});
    Scene scene;
    scene.instances.push_back({std::make_shared<const Mesh>(floorMesh(4)), glm::mat4(1), {}});
    scene.instances.push_back({ball.mesh, glm::mat4(1), {}});
    scene.camera = lookingDown();
    Light light;
    light.position = p.light;
    const glm::dvec3 spotDirection = glm::normalize(glm::dvec3(ball.center) - glm::dvec3(p.light));
    if (p.spotCutoff != 180.0f) {
        light.spotCutoff = p.spotCutoff;
        light.spotDirection = glm::vec3(spotDirection);
    }
    scene.lights = {light};

    const Frame plain = render(scene, optionsFor(p.mode, ShadowMethod::off));
    const Frame shadowed = render(scene, optionsFor(p.mode, p.method));
    std::vector<Class> truth(std::size_t(kWidth) * kHeight, kElsewhere);
    const glm::dvec3 c(ball.center);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const Ray r = pixelRay(scene.camera, kWidth, kHeight, x, y);
            if (!(r.direction.y < 0)) continue;
            const double t = -r.origin.y / r.direction.y;
            const glm::dvec3 onFloor = r.origin + t * r.direction;
            if (std::abs(onFloor.x) > 3.9 || std::abs(onFloor.z) > 3.9) continue;
            if (const auto hit = hitBall(r.origin, r.direction, c, 1.0); hit && *hit < t) continue;
            const bool outer = shadowedByBall(onFloor, glm::dvec4(p.light), c, 1.0);
            const bool inner = shadowedByBall(onFloor, glm::dvec4(p.light), c, ball.inner);
            Class& is = truth[std::size_t(y) * kWidth + x];
            is = inner ? kShadowed : outer ? kUnsure : kLit;
            if (p.spotCutoff != 180.0f) {
                // Outside the cone the light adds nothing to shadow: no pixel changes there.
                const double angle = std::acos(
                    glm::dot(glm::normalize(onFloor - glm::dvec3(p.light)), spotDirection));
                const double cutoff = p.spotCutoff * M_PI / 180.0;
                if (angle > cutoff + 1e-3)
                    is = kLit;
                else if (angle > cutoff - 1e-3)
                    is = kUnsure;
            }
        }
    const Judged j = judge(truth, differing(plain, shadowed), kWidth, kHeight);
    EXPECT_GT(j.shadowedJudged, 800) << "the shadow should cover many pixels";
    EXPECT_GT(j.judged, 40000);
    EXPECT_EQ(j.wrong, 0) << j.firstWrong;
}

INSTANTIATE_TEST_SUITE_P(
    Shadows, SphereOverPlane,
    ::testing::Values(
        SphereCase{
            "directional_map_phong", {0.4f, 1, 0.3f, 0}, RenderMode::phong, ShadowMethod::map},
        SphereCase{
            "directional_exact_phong", {0.4f, 1, 0.3f, 0}, RenderMode::phong, ShadowMethod::exact},
        SphereCase{
            "directional_map_gouraud", {0.4f, 1, 0.3f, 0}, RenderMode::gouraud, ShadowMethod::map},
        SphereCase{"directional_exact_gouraud",
                   {0.4f, 1, 0.3f, 0},
                   RenderMode::gouraud,
                   ShadowMethod::exact},
        SphereCase{"point_map_phong", {1.0f, 6, 1.0f, 1}, RenderMode::phong, ShadowMethod::map},
        SphereCase{"point_exact_phong", {1.0f, 6, 1.0f, 1}, RenderMode::phong, ShadowMethod::exact},
        SphereCase{"point_map_gouraud", {1.0f, 6, 1.0f, 1}, RenderMode::gouraud, ShadowMethod::map},
        SphereCase{
            "point_exact_gouraud", {1.0f, 6, 1.0f, 1}, RenderMode::gouraud, ShadowMethod::exact},
        SphereCase{"point_map_flat", {1.0f, 6, 1.0f, 1}, RenderMode::flat, ShadowMethod::map},
        SphereCase{
            "spot_map_phong", {1.0f, 6, 1.0f, 1}, RenderMode::phong, ShadowMethod::map, 35.0f},
        SphereCase{"spot_exact_gouraud",
                   {1.0f, 6, 1.0f, 1},
                   RenderMode::gouraud,
                   ShadowMethod::exact,
                   35.0f}),
    [](const auto& info) { return std::string(info.param.name); });

// A closed box [lo, hi]: 8 corners, 12 triangles wound counter-clockwise from outside, and a
// normal per face (corners repeated per face), so that smooth modes light it as flat faces.
Mesh boxMesh(glm::vec3 lo, glm::vec3 hi) {
    Mesh m;
    const glm::vec3 n[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const glm::vec3& normal : n) {
        // Two axes across the face, u × v = normal.
        const glm::vec3 u =
            std::abs(normal.y) > 0.5f ? glm::vec3(0, 0, 1) * normal.y : glm::vec3(0, 1, 0);
        const glm::vec3 v = glm::cross(normal, u);
        const std::uint32_t first = std::uint32_t(m.positions.size());
        const glm::vec3 center = 0.5f * (lo + hi), half = 0.5f * (hi - lo);
        for (const glm::vec2 c :
             {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)})
            m.positions.push_back(center + half * (normal + c.x * u + c.y * v));
        m.normals.insert(m.normals.end(), 4, normal);
        // (u, v) counter-clockwise seen from outside: u × v points out.
        m.triangles.push_back({first, first + 1, first + 2});
        m.triangles.push_back({first, first + 2, first + 3});
    }
    return m;
}

// Whether the ray p + t·d (t > 0) meets the box (slabs).
bool rayMeetsBox(glm::dvec3 p, glm::dvec3 d, glm::dvec3 lo, glm::dvec3 hi) {
    double t0 = 0, t1 = 1e30;
    for (int k = 0; k < 3; ++k) {
        if (std::abs(d[k]) < 1e-300) {
            if (p[k] < lo[k] || p[k] > hi[k]) return false;
            continue;
        }
        double a = (lo[k] - p[k]) / d[k], b = (hi[k] - p[k]) / d[k];
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a), t1 = std::min(t1, b);
    }
    return t0 < t1;
}

class CubeOnPlane : public ::testing::TestWithParam<std::tuple<RenderMode, ShadowMethod>> {};

// No peter-panning: the shadow of a cube standing on the floor starts at its base. Every floor
// pixel of the analytic shadow whose 3×3 neighborhood is floor, in the shadow, is drawn in
// shadow (so the gap between the base and the drawn shadow is at most a pixel), and none outside.
// (A solid cube's map holds its lit faces, far nearer the light than the floor at its shaded
// base: this fails when lookups move, by 4 texels, but not for a bias too large, which the
// agreement with exact shadows on real meshes below catches.)
TEST_P(CubeOnPlane, ShadowTouchesTheBase) {
    const auto [mode, method] = GetParam();
    const glm::vec3 lo(-1, 0, -1), hi(1, 2, 1);
    Scene scene;
    scene.instances.push_back({std::make_shared<const Mesh>(floorMesh(4)), glm::mat4(1), {}});
    scene.instances.push_back({std::make_shared<const Mesh>(boxMesh(lo, hi)), glm::mat4(1), {}});
    scene.camera = lookingDown();
    scene.camera.eye = {3, 6, 7};
    const glm::vec4 toLight(-1.0f, 1.1f, 0.6f, 0.0f);  // low, so the shadow is long
    Light light;
    light.position = toLight;
    scene.lights = {light};
    const Frame plain = render(scene, optionsFor(mode, ShadowMethod::off));
    const Frame shadowed = render(scene, optionsFor(mode, method));
    std::vector<Class> truth(std::size_t(kWidth) * kHeight, kElsewhere);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const Ray r = pixelRay(scene.camera, kWidth, kHeight, x, y);
            if (rayMeetsBox(r.origin, r.direction, glm::dvec3(lo), glm::dvec3(hi))) continue;
            if (!(r.direction.y < 0)) continue;
            const glm::dvec3 onFloor = r.origin - r.origin.y / r.direction.y * r.direction;
            if (std::abs(onFloor.x) > 3.9 || std::abs(onFloor.z) > 3.9) continue;
            const bool in = rayMeetsBox(onFloor, glm::dvec3(toLight), glm::dvec3(lo) + 1e-4,
                                        glm::dvec3(hi) - 1e-4);
            const bool out = rayMeetsBox(onFloor, glm::dvec3(toLight), glm::dvec3(lo) - 1e-4,
                                         glm::dvec3(hi) + 1e-4);
            truth[std::size_t(y) * kWidth + x] = in ? kShadowed : out ? kUnsure : kLit;
        }
    const Judged j = judge(truth, differing(plain, shadowed), kWidth, kHeight);
    EXPECT_GT(j.shadowedJudged, 2000);
    EXPECT_EQ(j.wrong, 0) << j.firstWrong;
}

INSTANTIATE_TEST_SUITE_P(Shadows, CubeOnPlane,
                         ::testing::Combine(::testing::Values(RenderMode::flat, RenderMode::phong),
                                            ::testing::Values(ShadowMethod::map,
                                                              ShadowMethod::exact)));

// A point light shut in a closed box floating over the floor reaches nothing outside it: the
// shadowed image is the image of the light with its diffuse and specular terms off (its ambient
// term stays, as in any shadow), to a step. (Shadow maps drop a closed caster's faces turned
// away from a light outside it; from inside, every face of the box is turned away.)
TEST(Shadows, ALightShutInAClosedBoxReachesNothingOutsideIt) {
    Scene scene;
    scene.instances.push_back({std::make_shared<const Mesh>(floorMesh(4)), glm::mat4(1), {}});
    scene.instances.push_back(
        {std::make_shared<const Mesh>(boxMesh({-1, 1.5f, -1}, {1, 3.5f, 1})), glm::mat4(1), {}});
    scene.camera = lookingDown();
    Light light;
    light.position = {0.2f, 2.5f, 0.1f, 1};
    scene.lights = {light};
    Scene dark = scene;
    dark.lights[0].diffuse = dark.lights[0].specular = {0, 0, 0, 1};
    for (RenderMode mode : {RenderMode::flat, RenderMode::gouraud, RenderMode::phong}) {
        const Frame expected = render(dark, optionsFor(mode, ShadowMethod::off));
        // Unshadowed, the light reaches the floor: the test can tell.
        const std::vector<bool> lit =
            differing(expected, render(scene, optionsFor(mode, ShadowMethod::off)));
        EXPECT_GT(std::count(lit.begin(), lit.end(), true), 20000) << nameOf(mode);
        for (ShadowMethod method : {ShadowMethod::map, ShadowMethod::exact}) {
            const std::vector<bool> wrong =
                differing(expected, render(scene, optionsFor(mode, method)));
            EXPECT_EQ(std::count(wrong.begin(), wrong.end(), true), 0)
                << nameOf(mode) << ", " << nameOf(method);
        }
    }
}

class NoAcne : public ::testing::TestWithParam<std::tuple<RenderMode, ShadowMethod>> {};

// A coarse sphere alone (320 facets, the worst for self-shadowing near the terminator) shows no
// pixel in shadow where the true sphere's normal faces the light by N·L > 0.05.
TEST_P(NoAcne, ALitConvexObjectDoesNotShadowItself) {
    const auto [mode, method] = GetParam();
    const Ball ball = ballAt(2, {0, 0, 0});
    Scene scene;
    scene.instances.push_back({ball.mesh, glm::mat4(1), {}});
    scene.camera.eye = {0.5f, 1.0f, 4.0f};
    scene.camera.target = {0, 0, 0};
    scene.camera.near = 1, scene.camera.far = 10;
    const glm::dvec3 toLight = glm::normalize(glm::dvec3(1, 0.3, -0.2));  // terminator in view
    Light light;
    light.position = glm::vec4(glm::vec3(toLight), 0.0f);
    scene.lights = {light};
    const Frame plain = render(scene, optionsFor(mode, ShadowMethod::off));
    const Frame shadowed = render(scene, optionsFor(mode, method));
    const std::vector<bool> dark = differing(plain, shadowed);
    int facing = 0, acne = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const Ray r = pixelRay(scene.camera, kWidth, kHeight, x, y);
            // Inside the inscribed ball's outline, so that the pixel surely shows the mesh.
            const auto t = hitBall(r.origin, r.direction, glm::dvec3(0), ball.inner);
            if (!t) continue;
            const glm::dvec3 n = glm::normalize(r.origin + *t * r.direction);
            if (glm::dot(n, toLight) <= 0.05) continue;
            ++facing;
            acne += dark[std::size_t(y) * kWidth + x];
        }
    EXPECT_GT(facing, 10000);
    EXPECT_EQ(acne, 0);
}

INSTANTIATE_TEST_SUITE_P(
    Shadows, NoAcne,
    ::testing::Combine(::testing::Values(RenderMode::flat, RenderMode::gouraud, RenderMode::phong),
                       ::testing::Values(ShadowMethod::map, ShadowMethod::exact)));

// In shadow, a light's diffuse and specular terms drop out and its ambient term stays: the
// floor's shadowed pixels are e_cm + a_cm·(a_cs + a_cl), its lit ones add d_cm·d_cl·(N·L).
TEST(ShadowLighting, InShadowOnlyTheLightsAmbientTermStays) {
    const Ball ball = ballAt(3, {0, 2, 0});
    Scene scene;
    scene.instances.push_back({std::make_shared<const Mesh>(floorMesh(4)), glm::mat4(1), {}});
    scene.instances.push_back({ball.mesh, glm::mat4(1), {}});
    scene.camera = lookingDown();
    Light light;
    light.position = {0, 1, 0, 0};  // straight down: N·L = 1 on the floor
    light.ambient = {0.3f, 0.2f, 0.1f, 1};
    scene.lights = {light};
    // GL's default material: ambient 0.2, diffuse 0.8, no specular; scene ambient 0.2.
    // Shadowed: 0.2·(0.2 + (0.3, 0.2, 0.1)) = (0.10, 0.08, 0.06) → 25.5, 20.4, 15.3 of 255.
    // Lit: that + 0.8 → (0.90, 0.88, 0.86) → 229.5, 224.4, 219.3.
    for (ShadowMethod method : {ShadowMethod::map, ShadowMethod::exact}) {
        const Frame f = render(scene, optionsFor(RenderMode::phong, method));
        // The shadow's center (under the ball, seen at the image's middle) and a lit floor
        // pixel near the bottom edge.
        const Ray under = pixelRay(scene.camera, kWidth, kHeight, 0, 0);
        (void)under;
        int shadowedFound = 0, litFound = 0;
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                const Ray r = pixelRay(scene.camera, kWidth, kHeight, x, y);
                if (hitBall(r.origin, r.direction, glm::dvec3(0, 2, 0), 1.05)) continue;
                const glm::dvec3 p = r.origin - r.origin.y / r.direction.y * r.direction;
                const double d = std::hypot(p.x, p.z);
                if (std::abs(p.x) > 3.9 || std::abs(p.z) > 3.9 || (d > 0.95 && d < 1.05)) continue;
                const std::uint8_t* px = f.pixel(x, y);
                const int expected[2][3] = {{229, 224, 219}, {25, 20, 15}};
                const int* e = expected[d < 0.95];
                for (int k = 0; k < 3; ++k)
                    ASSERT_LE(std::abs(int(px[k]) - e[k]), 1)
                        << "pixel (" << x << ", " << y << ") channel " << k;
                (d < 0.95 ? shadowedFound : litFound)++;
            }
        EXPECT_GT(shadowedFound, 1000);
        EXPECT_GT(litFound, 10000);
    }
}

// Shadow maps against exact shadows on three real meshes no one here wrote: of the pixels the
// mesh covers, at least 99% are in shadow in both or in neither.
TEST(ShadowMaps, AgreeWithExactShadowsOnRealMeshes) {
    const std::string models = ASSIMP_MODELS;
    for (const char* name : {"/OBJ/spider.obj", "/PLY/Wuson.ply",
                             "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb"}) {
        Mesh mesh = loadMesh(models + name);
        prepareNormals(mesh, {});
        Scene scene = testing::framedScene(std::make_shared<const Mesh>(std::move(mesh)), 30, 25,
                                           float(kWidth) / kHeight);
        Light light;
        light.position = {0.6f, 1.0f, 0.4f, 0.0f};
        scene.lights = {light};
        const Frame plain = render(scene, optionsFor(RenderMode::phong, ShadowMethod::off));
        const Frame map = render(scene, optionsFor(RenderMode::phong, ShadowMethod::map));
        const Frame exact = render(scene, optionsFor(RenderMode::phong, ShadowMethod::exact));
        const std::vector<bool> a = differing(plain, map), b = differing(plain, exact);
        int covered = 0, agree = 0, shadowed = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            if (!(plain.depth[i] < 1.0f)) continue;
            ++covered;
            agree += a[i] == b[i];
            shadowed += b[i];
        }
        EXPECT_GT(shadowed, covered / 50) << name << ": too little in shadow to compare";
        EXPECT_GE(double(agree), 0.99 * covered)
            << name << ": " << covered - agree << " of " << covered << " pixels disagree";
    }
}

// The same bytes for any number of threads, with shadows of either kind: two lights, one a
// point light (a cube of maps), soft maps.
void expectSameBytesForAnyThreadCount(ShadowMethod method) {
    Mesh bunny = loadMesh(FACET_SOURCE_DIR "/data/bunny.ply");
    prepareNormals(bunny, {});
    Scene scene = testing::framedScene(std::make_shared<const Mesh>(std::move(bunny)), 20, 20,
                                       float(kWidth) / kHeight);
    Light sun, bulb;
    sun.position = {0.5f, 1.0f, 0.2f, 0.0f};
    bulb.position = {-4.0f, 12.0f, 6.0f, 1.0f};
    bulb.diffuse = {0.5f, 0.5f, 0.5f, 1.0f};
    scene.lights = {sun, bulb};
    for (RenderMode mode : {RenderMode::flat, RenderMode::gouraud, RenderMode::phong}) {
        RenderOptions o = optionsFor(mode, method);
        o.shadows.softness = method == ShadowMethod::map ? 1.5f : 0.0f;
        o.threads = 1;
        const Frame one = render(scene, o);
        o.threads = 2;
        const Frame two = render(scene, o);
        EXPECT_TRUE(one.rgba == two.rgba) << nameOf(mode);
        const Frame plain = render(scene, optionsFor(mode, ShadowMethod::off));
        EXPECT_FALSE(one.rgba == plain.rgba) << nameOf(mode) << ": no shadow drawn";
    }
}

// (Run under ThreadSanitizer in CI, with the renderer's other multi-threaded tests.)
TEST(ShadowMaps, SameBytesForAnyThreadCount) {
    expectSameBytesForAnyThreadCount(ShadowMethod::map);
}

TEST(ExactShadows, SameBytesForAnyThreadCount) {
    expectSameBytesForAnyThreadCount(ShadowMethod::exact);
}

}  // namespace
}  // namespace facet
