// Translucent surfaces against OpenGL (Mesa's llvmpipe): disjoint translucent spheres over an
// opaque floor, drawn by GL the Red Book's way (the opaque first, then every translucent
// triangle from the farthest to the nearest, blended, depth read-only), and by facet from its
// triangles in shuffled orders. Where no two surfaces pass through each other the sorted
// drawing is the exact composite, so facet's must match it: within 2/255 on 99.5% of the
// pixels, mean under 0.5/255 (GL rounds to 8 bits after each layer; facet once).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <glm/ext/matrix_transform.hpp>

#include <facet/facet.hpp>

#include "gl_reference.hpp"
#include "reference_mesh.hpp"
#include "test_scenes.hpp"

namespace facet {
namespace {

// A sphere of `material` at `center`, its triangles in the order `rng` shuffles them (no
// shuffle: none given), and the same sphere as the reference draws it: GL's own normals.
struct Ball {
    std::shared_ptr<const Mesh> ours, theirs;
};

Ball ball(std::mt19937* rng) {
    Mesh m = makeSphere(4);
    if (rng) std::shuffle(m.triangles.begin(), m.triangles.end(), *rng);
    auto ours = std::make_shared<const Mesh>(m);
    return {ours, testing::withSphereNormals(*ours)};
}

Light directionalLight(glm::vec3 toward, float strength) {
    Light l;
    l.position = glm::vec4(glm::normalize(toward), 0.0f);
    l.diffuse = l.specular = glm::vec4(glm::vec3(strength), 1.0f);
    return l;
}

std::shared_ptr<const Mesh> floorQuad() {
    auto m = std::make_shared<Mesh>();
    m->positions = {{-4, -1.2f, -4}, {4, -1.2f, -4}, {4, -1.2f, 4}, {-4, -1.2f, 4}};
    m->normals.assign(4, {0, 1, 0});
    m->triangles = {{0, 2, 1}, {0, 3, 2}};
    m->materials = {*findMaterial("pewter")};
    return m;
}

struct Gem {
    glm::vec3 center;
    const char* material;
};

// The scene facet draws (its spheres' triangles shuffled) and the one GL draws (the same
// shuffles, GL's normals): the floor and three gem spheres seen from `eye`, under two lights.
struct ScenePair {
    Scene ours, theirs;
};

ScenePair gemsOnTheFloor(const Gem (&gems)[3], glm::vec3 eye, glm::vec3 target, float fov,
                         std::mt19937& rng) {
    ScenePair p;
    const auto floor = floorQuad();
    p.ours.instances.push_back({floor, glm::mat4(1.0f), std::nullopt});
    p.theirs.instances.push_back(p.ours.instances.back());
    for (const Gem& g : gems) {
        const Ball shuffled = ball(&rng);
        const glm::mat4 at = glm::translate(glm::mat4(1.0f), g.center);
        p.ours.instances.push_back({shuffled.ours, at, findMaterial(g.material)});
        p.theirs.instances.push_back({shuffled.theirs, at, findMaterial(g.material)});
    }
    for (Scene* s : {&p.ours, &p.theirs}) {
        s->camera.eye = eye;
        s->camera.target = target;
        s->camera.fovY = fov;
        s->camera.near = 1;
        s->camera.far = 20;
        s->lights = {directionalLight({1, 2, 3}, 0.8f), directionalLight({-2, 1, 1}, 0.4f)};
    }
    return p;
}

RenderOptions optionsFor(Shading shading) {
    RenderOptions options;
    options.width = 480;
    options.height = 360;
    options.shading = shading;
    options.background = {0.1f, 0.2f, 0.3f, 1};
    return options;
}

// The bars: within 2/255 on 99.5% of the pixels, mean under 0.5/255.
testing::ImageDifference expectWithinTheBars(const Frame& ours, const Frame& theirs) {
    const testing::ImageDifference d = testing::compareRgb(ours, theirs);
    EXPECT_GE(d.fractionWithin2, 0.995) << "max " << d.maxAbs << ", over 2/255: " << d.over2;
    EXPECT_LE(d.meanAbs, 0.5);
    return d;
}

TEST(BlendParity, DisjointTranslucentSpheresMatchOpenGLsSortedBlending) {
    testing::GlReference gl;
    std::mt19937 rng(11);
    const Gem gems[3] = {
        {{-0.7f, 0, -1.5f}, "emerald"}, {{0.6f, 0.1f, 0}, "ruby"}, {{0, -0.4f, 1.6f}, "turquoise"}};
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        SCOPED_TRACE(int(shading));
        const auto [ours, theirs] = gemsOnTheFloor(gems, {0.5f, 1.2f, 6}, {0, -0.2f, 0}, 45, rng);
        const RenderOptions options = optionsFor(shading);
        const Frame a = render(ours, options);
        const Frame b = gl.render(theirs, options, testing::GlBlending::sortedBackToFront);
        expectWithinTheBars(a, b);
        // And the spheres are translucent there: GL without blending draws another image.
        const Frame opaque = gl.render(theirs, options);
        EXPECT_LT(testing::compareRgb(a, opaque).fractionWithin2, 0.9);
    }
}

// Spheres that pass through each other: no order of triangles composites them right, so GL
// peels the layers (depth peeling: pass k keeps each pixel's k-th nearest translucent surface)
// and blends them back to front. facet, from shuffled triangles, must match that: within
// 2/255 on 99.5% of the pixels, mean under 0.5/255 (measured: 99.999%, 0.11), and on 99% of
// the pixels where GL's sorted drawing differs from its peeled one (measured: 99.8% of 448).
TEST(BlendParity, IntersectingTranslucentSpheresMatchOpenGLsDepthPeeling) {
    testing::GlReference gl;
    std::mt19937 rng(5);
    const Gem gems[3] = {{{-0.45f, 0, 0}, "emerald"},
                         {{0.45f, 0.15f, 0.1f}, "ruby"},
                         {{0, -0.35f, 0.5f}, "turquoise"}};
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        SCOPED_TRACE(int(shading));
        const auto [ours, theirs] = gemsOnTheFloor(gems, {0.3f, 1.0f, 5}, {0, -0.1f, 0}, 40, rng);
        const RenderOptions options = optionsFor(shading);
        const Frame a = render(ours, options);
        const Frame b = gl.render(theirs, options, testing::GlBlending::depthPeeling);
        expectWithinTheBars(a, b);
        // Where the spheres pass through each other no order of triangles draws them right:
        // there GL's sorted image is another, and facet's is the peeled one.
        const Frame sorted = gl.render(theirs, options, testing::GlBlending::sortedBackToFront);
        std::vector<bool> crossing(b.rgba.size() / 4);
        std::size_t crossings = 0;
        for (std::size_t i = 0; i < crossing.size(); ++i)
            for (int k = 0; k < 3; ++k)
                if (std::abs(int(b.rgba[4 * i + k]) - int(sorted.rgba[4 * i + k])) > 2)
                    crossing[i] = true;
        for (bool c : crossing) crossings += c;
        EXPECT_GT(crossings, 300u);
        const testing::ImageDifference there = testing::compareRgb(a, b, &crossing);
        EXPECT_GE(there.fractionWithin2, 0.99) << crossings << " pixels";
    }
}

// A real model with glass: Assimp's regr01.obj, a house whose windows are translucent in its MTL
// (d 0.5), loaded by facet and by the reference's own loader (with its own normals), seen
// through its windows. facet draws its triangles shuffled, GL peels the layers: the same bars as
// for the spheres (measured: 99.82–99.996% within 2/255, mean ≤ 0.007). Most of what differs is
// a side wall's shading, where the two loaders' normals differ and which differs as much with
// blending off; blending adds at most 0.01% of the pixels to it (measured: 13 pixels, where
// faces of the windows meet and GL's peeling, which keeps one of two surfaces within a step of
// its 24-bit depth, drops the other).
TEST(BlendParity, AHouseWithGlassWindowsMatchesOpenGLsDepthPeeling) {
    testing::GlReference gl;
    const std::string path = std::string(ASSIMP_MODELS) + "/OBJ/regr01.obj";
    Mesh m = loadMesh(path);
    prepareNormals(m, {});
    ASSERT_TRUE(std::any_of(m.materials.begin(), m.materials.end(),
                            [](const Material& x) { return x.diffuse.a == 0.5f; }));
    std::mt19937 rng(7);
    std::vector<std::size_t> order(m.triangles.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    Mesh shuffled = m;
    for (std::size_t i = 0; i < order.size(); ++i) {
        shuffled.triangles[i] = m.triangles[order[i]];
        shuffled.triangleMaterials[i] = m.triangleMaterials[order[i]];
    }
    const float aspect = 4.0f / 3.0f;
    Scene ours = testing::framedScene(std::make_shared<const Mesh>(shuffled), 200, 15, aspect);
    Scene theirs = testing::framedScene(testing::loadReferenceMesh(path), 200, 15, aspect);
    for (Scene* s : {&ours, &theirs}) {
        // The house stands on z: the orbit turned from about y to about z.
        const glm::vec3 d = s->camera.eye - s->camera.target;
        s->camera.eye = s->camera.target + glm::vec3(d.x, -d.z, d.y);
        s->camera.up = {0, 0, 1};
        s->lights = {directionalLight({-1, -2, 3}, 0.8f), directionalLight({2, -1, 1}, 0.3f)};
    }
    for (Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        SCOPED_TRACE(int(shading));
        RenderOptions options = optionsFor(shading);
        options.width = 640, options.height = 480;
        const Frame a = render(ours, options);
        const Frame b = gl.render(theirs, options, testing::GlBlending::depthPeeling);
        const testing::ImageDifference d = expectWithinTheBars(a, b);
        RenderOptions unblended = options;
        unblended.blending.enabled = false;
        const Frame opaque = gl.render(theirs, options);
        const std::size_t normals = testing::compareRgb(render(ours, unblended), opaque).over2;
        EXPECT_LE(d.over2, normals + 31) << normals << " without blending";
        // The windows are translucent there: GL without blending draws another image.
        EXPECT_GT(testing::compareRgb(a, opaque).over2, 1000u);
    }
}

}  // namespace
}  // namespace facet
