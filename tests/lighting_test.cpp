// The lighting equation against values worked out by hand (the arithmetic beside each).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <hwy/targets.h>

#include <glm/trigonometric.hpp>

#include <facet/material.hpp>

#include "shade/fragment.hpp"
#include "shade/light_fragments.hpp"
#include "shade/lighting.hpp"

namespace facet {
namespace {

constexpr float kTolerance = 1e-5f;

// One light given in eye space (the view is the identity here).
shade::Lighting lightingWith(const Light& light, LightModel model = {}) {
    return shade::makeLighting({light}, model, glm::mat4(1.0f));
}

glm::vec4 litColor(const shade::Lighting& lighting, const Material& material, glm::vec3 p,
                   glm::vec3 n) {
    return shade::evaluateLighting(lighting, shade::makeSurfaceMaterial(material, lighting), p, n);
}

Material library(const char* name) {
    return *findMaterial(name);
}

TEST(Lighting, DefaultsFacingTheLight) {
    // GL defaults: material ambient 0.2, diffuse 0.8; scene ambient 0.2; LIGHT0 white from +Z.
    // c = a_cm·a_cs + (n·L)·d_cm·d_cl = 0.2·0.2 + 1·0.8·1 = 0.84; alpha = diffuse alpha = 1.
    const glm::vec4 c =
        litColor(shade::makeLighting({}, {}, glm::mat4(1.0f)), Material{}, {0, 0, -5}, {0, 0, 1});
    EXPECT_NEAR(c.r, 0.84f, kTolerance);
    EXPECT_NEAR(c.g, 0.84f, kTolerance);
    EXPECT_NEAR(c.b, 0.84f, kTolerance);
    EXPECT_FLOAT_EQ(c.a, 1.0f);
}

TEST(Lighting, BrassBlinnHighlightAt45Degrees) {
    // n = (0,0,1), L = (0,1,1)/√2 so n·L = 0.70710678; infinite viewer V = (0,0,1):
    // H = normalize(L + V) = (0, 0.38268343, 0.92387953), n·H = 0.92387953,
    // (n·H)^27.8974 = exp(27.8974 · ln 0.92387953) = 0.10983925.
    // R = 0.2·0.329412 + 0.70710678·0.780392 + 0.10983925·0.992157 = 0.72668065
    // G = 0.2·0.223529 + 0.70710678·0.568627 + 0.10983925·0.941176 = 0.55016387
    // B = 0.2·0.027451 + 0.70710678·0.113725 + 0.10983925·0.807843 = 0.17463879
    Light light;
    light.position = {0, 1, 1, 0};
    const glm::vec4 c = litColor(lightingWith(light), library("brass"), {0, 0, -3}, {0, 0, 1});
    EXPECT_NEAR(c.r, 0.72668065f, kTolerance);
    EXPECT_NEAR(c.g, 0.55016387f, kTolerance);
    EXPECT_NEAR(c.b, 0.17463879f, kTolerance);
}

TEST(Lighting, LecturePhongSpecularUsesTheReflectedRay) {
    // Same scene, (V·R)^s: R = 2(n·L)n − L = (0, −0.70710678, 0.70710678), V·R = 0.70710678,
    // 0.70710678^27.8974 = 6.3244520e-05.
    // R = 0.2·0.329412 + 0.70710678·0.780392 + 6.3244520e-05·0.992157 = 0.61776562
    Light light;
    light.position = {0, 1, 1, 0};
    LightModel model;
    model.specular = SpecularModel::phong;
    const glm::vec4 c =
        litColor(lightingWith(light, model), library("brass"), {0, 0, -3}, {0, 0, 1});
    EXPECT_NEAR(c.r, 0.61776562f, kTolerance);
    EXPECT_NEAR(c.g, 0.44684533f, kTolerance);
    EXPECT_NEAR(c.b, 0.08595701f, kTolerance);
}

TEST(Lighting, LocalViewerMovesTheHighlight) {
    // Chrome at p = (3,0,−4): the local viewer's V = −p/|p| = (−0.6, 0, 0.8).
    // H = normalize(L + V) with L = (0, 0.70710678, 0.70710678): n·H = 0.85168063,
    // (n·H)^76.8 = 4.4183088e-06; c = 0.2·0.25 + 0.70710678·0.4 + 4.4183088e-06·0.774597 =
    // 0.33284613. The infinite viewer instead: n·H = 0.92387953, c = 0.33461418.
    Light light;
    light.position = {0, 1, 1, 0};
    LightModel local;
    local.localViewer = true;
    EXPECT_NEAR(litColor(lightingWith(light, local), library("chrome"), {3, 0, -4}, {0, 0, 1}).r,
                0.33284613f, kTolerance);
    EXPECT_NEAR(litColor(lightingWith(light), library("chrome"), {3, 0, -4}, {0, 0, 1}).r,
                0.33461418f, kTolerance);
}

TEST(Lighting, PointLightAttenuation) {
    // Light at (0,0,2), point at the origin: d = 2; att = 1/(1 + 0.5·2 + 0.25·4) = 1/3.
    // c = 0.04 + (1/3)·(1·0.8) = 0.30666667.
    Light light;
    light.position = {0, 0, 2, 1};
    light.constantAttenuation = 1.0f;
    light.linearAttenuation = 0.5f;
    light.quadraticAttenuation = 0.25f;
    EXPECT_NEAR(litColor(lightingWith(light), Material{}, {0, 0, 0}, {0, 0, 1}).r, 0.30666667f,
                kTolerance);
}

TEST(Lighting, SpotConeAndExponent) {
    // Light at (0,0,2) aiming down −Z, cutoff 30°, exponent 2.
    // At p = (1,0,0): L = (−1,0,2)/√5, −L·s = 2/√5 = 0.89442719 (26.6°, inside);
    // spot = 0.8; n·L = 0.89442719; c = 0.04 + 0.8·0.89442719·0.8 = 0.61243340.
    // At p = (2,0,0): −L·s = 2/√8 = 0.70710678 (45°, outside): c = 0.04.
    Light light;
    light.position = {0, 0, 2, 1};
    light.spotDirection = {0, 0, -1};
    light.spotCutoff = 30.0f;
    light.spotExponent = 2.0f;
    const shade::Lighting lighting = lightingWith(light);
    EXPECT_NEAR(litColor(lighting, Material{}, {1, 0, 0}, {0, 0, 1}).r, 0.61243340f, kTolerance);
    EXPECT_NEAR(litColor(lighting, Material{}, {2, 0, 0}, {0, 0, 1}).r, 0.04f, kTolerance);
}

TEST(Lighting, SpotConeOnADirectionalLight) {
    // GL applies the cone to directional lights as well (checked against llvmpipe in the parity
    // tests). L = (0,0,1) everywhere; s = normalize(0.1, 0, −1); −L·s = 1/√1.01 = 0.99503719
    // (5.7°, inside a 8° cutoff); spot = 0.99503719^20 = 0.90528695;
    // c = 0.04 + 0.90528695·(1·0.8) = 0.76422956. Aimed 30° away instead: 0.04.
    Light light;
    light.position = {0, 0, 1, 0};
    light.spotDirection = {0.1f, 0, -1};
    light.spotCutoff = 8.0f;
    light.spotExponent = 20.0f;
    EXPECT_NEAR(litColor(lightingWith(light), Material{}, {0, 0, -2}, {0, 0, 1}).r, 0.76422956f,
                kTolerance);
    light.spotDirection = {std::tan(glm::radians(30.0f)), 0, -1};
    EXPECT_NEAR(litColor(lightingWith(light), Material{}, {0, 0, -2}, {0, 0, 1}).r, 0.04f,
                kTolerance);
}

TEST(Lighting, ShininessZeroTakesZeroToTheZerothAsOne) {
    // Seen from behind: n = (0,0,−1), L = (0, 0.6, −0.8) so n·L = 0.8 > 0, V = (0,0,1),
    // H = normalize(0, 0.6, 0.2) so n·H = −0.316 < 0. With shininess 0 GL takes (n⊙H)^0 = 0^0
    // as 1 (llvmpipe's fixed function gives full white), so c = 1 from the specular alone.
    Light light;
    light.position = {0, 0.6f, -0.8f, 0};
    LightModel dark;
    dark.ambient = {0, 0, 0, 1};
    Material m;
    m.ambient = m.diffuse = {0, 0, 0, 1};
    m.specular = {1, 1, 1, 1};
    m.shininess = 0;
    EXPECT_NEAR(litColor(lightingWith(light, dark), m, {0, 0, -5}, {0, 0, -1}).r, 1.0f, kTolerance);
    m.shininess = 1;  // any positive exponent: max(n·H, 0)^s = 0
    EXPECT_NEAR(litColor(lightingWith(light, dark), m, {0, 0, -5}, {0, 0, -1}).r, 0.0f, kTolerance);
}

TEST(Lighting, LightBehindKeepsOnlyAmbient) {
    // n·L < 0: no diffuse and no specular (f = 0), but the light's ambient stays:
    // c = 0.2·0.2 + 0.2·0.5 = 0.14, even with a white specular material.
    Light light;
    light.position = {0, 0, -1, 0};
    light.ambient = {0.5f, 0.5f, 0.5f, 1.0f};
    Material m;
    m.specular = {1, 1, 1, 1};
    m.shininess = 1;
    EXPECT_NEAR(litColor(lightingWith(light), m, {0, 0, -3}, {0, 0, 1}).r, 0.14f, kTolerance);
}

TEST(Lighting, ClampsToOne) {
    // Emission 0.9 + 0.04 + 0.8 = 1.74 → clamped to 1; alpha is the diffuse alpha, 0.55.
    Material m;
    m.emission = {0.9f, 0.9f, 0.9f, 1.0f};
    m.diffuse.a = 0.55f;
    const glm::vec4 c =
        litColor(shade::makeLighting({}, {}, glm::mat4(1.0f)), m, {0, 0, -1}, {0, 0, 1});
    EXPECT_FLOAT_EQ(c.r, 1.0f);
    EXPECT_FLOAT_EQ(c.a, 0.55f);
}

TEST(Lighting, WorldSpaceLightFollowsTheView) {
    // A world-space light at +X seen by a camera turned so that world +X is eye −Z... here the
    // view rotates world +X onto eye +Z (a rotation of −90° about Y), so the light shines on a
    // surface facing eye +Z head-on: c = 0.84 as in the default case.
    const glm::mat4 view =
        glm::mat4(glm::vec4(0, 0, 1, 0), glm::vec4(0, 1, 0, 0), glm::vec4(-1, 0, 0, 0),
                  glm::vec4(0, 0, 0, 1));  // columns: x → z, z → −x
    Light light;
    light.position = {1, 0, 0, 0};
    const shade::Lighting lighting = shade::makeLighting({light}, {}, view);
    EXPECT_NEAR(litColor(lighting, Material{}, {0, 0, -2}, {0, 0, 1}).r, 0.84f, kTolerance);
}

// Runs `check` once with every SIMD target this build has code for and this CPU runs forced
// as the one the dispatch picks (AVX-512, AVX2, SSE4, SSSE3 and the scalar fallback on x86),
// then gives the dispatch back its free choice.
template <class Check>
void onEverySimdTarget(Check&& check) {
    const std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
    ASSERT_GE(targets.size(), 2u) << "a build with SIMD code for one target only";
    for (const std::int64_t target : targets) {
        hwy::SetSupportedTargetsForTest(target);
        SCOPED_TRACE(hwy::TargetName(target));
        check();
    }
    hwy::SetSupportedTargetsForTest(0);
}

// The brass highlight worked out above, through the lanes: every fragment of the block at one
// corner of a triangle (weights 1, 0, 0), each target's lanes alike.
TEST(LightFragments, BrassBlinnHighlightOnEverySimdTarget) {
    Light light;
    light.position = {0, 1, 1, 0};
    const shade::Lighting lighting = lightingWith(light);
    const shade::SurfaceMaterial brass = shade::makeSurfaceMaterial(library("brass"), lighting);
    shade::PhongCorners corners;
    corners.position[0] = {0, 0, -3}, corners.position[1] = {1, 0, -3};
    corners.position[2] = {0, 1, -3};
    // the corners' normals lean apart; the first is the hand computation's (0, 0, 1) twice over
    // (renormalized)
    corners.normal[0] = {0, 0, 2}, corners.normal[1] = {1, 0, 0}, corners.normal[2] = {0, 1, 0};
    onEverySimdTarget([&] {
        shade::FragmentBlock block;
        const std::size_t count = 37;  // not a multiple of any target's lanes
        for (std::size_t i = 0; i < count; ++i)
            block.w0[i] = 1.0f, block.w1[i] = 0.0f, block.w2[i] = 0.0f;
        shade::lightFragments(lighting, brass, corners, block, count);
        for (std::size_t i = 0; i < count; ++i) {
            EXPECT_NEAR(block.r[i], 0.72668065f, kTolerance) << i;
            EXPECT_NEAR(block.g[i], 0.55016387f, kTolerance) << i;
            EXPECT_NEAR(block.b[i], 0.17463879f, kTolerance) << i;
        }
    });
}

// Lit in lanes, fragments get the colors PhongShader gives them one at a time, within the
// rounding of the highlight's power (exp·log against std::pow), on every target: point lights
// with attenuation, spots, directional lights, both viewers and highlight models, shininess 0,
// fractional and high, two-sided flips.
TEST(LightFragments, AgreeWithThePhongShaderOnEverySimdTarget) {
    std::mt19937 random(14);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f), weight(0.0f, 1.0f);
    auto direction = [&] {
        glm::vec3 v;
        do v = {unit(random), unit(random), unit(random)};
        while (glm::length(v) < 0.1f);
        return glm::normalize(v);
    };
    for (int scene = 0; scene < 24; ++scene) {
        std::vector<Light> lights(1 + scene % 3);
        for (std::size_t k = 0; k < lights.size(); ++k) {
            Light& l = lights[k];
            const bool positional = (scene + k) % 2 == 0;
            l.position = glm::vec4(direction() * (positional ? 4.0f : 1.0f), positional);
            l.ambient = {0.1f, 0.05f, 0.2f, 1};
            l.diffuse = {weight(random), weight(random), weight(random), 1};
            if (positional) l.linearAttenuation = 0.1f, l.quadraticAttenuation = 0.02f;
            if (scene % 4 == 1) {
                l.spotDirection = -glm::vec3(l.position);
                l.spotCutoff = 40.0f, l.spotExponent = 3.5f;
            }
        }
        LightModel model;
        model.localViewer = scene % 2 == 1;
        model.specular = scene % 3 == 2 ? SpecularModel::phong : SpecularModel::blinn;
        const shade::Lighting lighting = shade::makeLighting(lights, model, glm::mat4(1.0f));
        Material material = library(scene % 2 ? "gold" : "pewter");
        material.shininess = std::vector<float>{0.0f, 0.6f, 10.0f, 128.0f}[scene % 4];
        const shade::SurfaceMaterial surface = shade::makeSurfaceMaterial(material, lighting);

        shade::PhongCorners corners;
        for (int k = 0; k < 3; ++k) {
            corners.position[k] = direction() + glm::vec3(0, 0, -3);
            corners.normal[k] = direction();
        }
        corners.flip = scene % 5 == 0;
        const std::uint32_t material0 = 0;
        const shade::PhongShader shader{corners.position, corners.normal, &material0,
                                        &surface,         &lighting,      true};
        shade::FragmentBlock block;
        const std::size_t count = shade::FragmentBlock::kCapacity - scene;
        std::vector<glm::vec4> expected(count);
        for (std::size_t i = 0; i < count; ++i) {
            glm::vec3 w(weight(random), weight(random), weight(random));
            w /= w.x + w.y + w.z;
            block.w0[i] = w.x, block.w1[i] = w.y, block.w2[i] = w.z;
            expected[i] = shader.shade({{0, 1, 2}, w, 0, corners.flip});
        }
        SCOPED_TRACE("scene " + std::to_string(scene));
        onEverySimdTarget([&] {
            shade::FragmentBlock lit = block;
            shade::lightFragments(lighting, surface, corners, lit, count);
            for (std::size_t i = 0; i < count; ++i) {
                EXPECT_NEAR(lit.r[i], expected[i].r, kTolerance) << i;
                EXPECT_NEAR(lit.g[i], expected[i].g, kTolerance) << i;
                EXPECT_NEAR(lit.b[i], expected[i].b, kTolerance) << i;
            }
        });
    }
}

}  // namespace
}  // namespace facet
