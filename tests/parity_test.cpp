// OpenGL parity: facet's images against Mesa's llvmpipe drawing the same scene — fixed-function
// lighting for flat and gouraud, the equation in a GLSL fragment shader for phong. The bars, on
// the drawn surface: per-channel mean |Δ| ≤ 0.02/255, ≥ 99.9% of pixels within 1/255, at most 4
// pixels over 2/255, and for the smooth modes no pixel over 2/255.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>

#include <unistd.h>

#include <glm/ext/matrix_transform.hpp>

#include <facet/facet.hpp>

#include "gl_reference.hpp"
#include "reference_mesh.hpp"
#include "test_scenes.hpp"

namespace facet {
namespace {

constexpr int kWidth = 640, kHeight = 480;

// What OpenGL draws in place of each mesh facet loads or makes: the same file read by the
// reference's own loader with its own normals (reference_mesh.hpp), so that facet's loader and
// normals are under test too.
std::map<const Mesh*, std::shared_ptr<const Mesh>>& referenceMeshes() {
    static std::map<const Mesh*, std::shared_ptr<const Mesh>> meshes;
    return meshes;
}

std::shared_ptr<const Mesh> loadPrepared(const std::string& path) {
    static std::map<std::string, std::shared_ptr<const Mesh>> loaded;  // each file once
    std::shared_ptr<const Mesh>& mesh = loaded[path];
    if (!mesh) {
        Mesh m = loadMesh(path);
        prepareNormals(m, {});
        mesh = std::make_shared<const Mesh>(std::move(m));
        referenceMeshes()[mesh.get()] = testing::loadReferenceMesh(path);
    }
    return mesh;
}

std::shared_ptr<const Mesh> sphere() {
    static const auto mesh = [] {
        auto m = std::make_shared<const Mesh>(makeSphere(4));
        referenceMeshes()[m.get()] = testing::withSphereNormals(*m);
        return m;
    }();
    return mesh;
}

// The scene as the reference draws it: each mesh facet loaded or made replaced by its own.
Scene referenceScene(Scene scene) {
    for (Instance& instance : scene.instances) {
        const auto it = referenceMeshes().find(instance.mesh.get());
        if (it != referenceMeshes().end()) instance.mesh = it->second;
    }
    return scene;
}

Light directional(glm::vec3 toward, glm::vec3 diffuse = glm::vec3(1),
                  glm::vec3 specular = glm::vec3(1)) {
    Light l;
    l.position = glm::vec4(toward, 0);
    l.diffuse = glm::vec4(diffuse, 1);
    l.specular = glm::vec4(specular, 1);
    return l;
}

Light point(glm::vec3 at, glm::vec3 attenuation = {1, 0, 0}) {
    Light l;
    l.position = glm::vec4(at, 1);
    l.constantAttenuation = attenuation.x;
    l.linearAttenuation = attenuation.y;
    l.quadraticAttenuation = attenuation.z;
    return l;
}

Scene framedScene(std::shared_ptr<const Mesh> mesh, std::optional<Material> material, float azimuth,
                  float elevation, Projection projection = Projection::perspective) {
    return testing::framedScene(std::move(mesh), azimuth, elevation, float(kWidth) / kHeight,
                                projection, std::move(material));
}

struct ParityCase {
    const char* name;
    std::function<Scene()> scene;
    RenderMode mode;
    bool cull = false;
};

std::string models(const char* relative) {
    return std::string(ASSIMP_MODELS) + "/" + relative;
}

Scene bunnyGold() {
    Scene s =
        framedScene(loadPrepared(FACET_SOURCE_DIR "/data/bunny.ply"), findMaterial("gold"), 30, 20);
    s.lights = {directional({1, 1, 1})};
    return s;
}

Scene wusonBrassLocal() {
    // Wuson (OBJ with its own normals), a bright point light with attenuation, the local viewer.
    Scene s = framedScene(loadPrepared(models("OBJ/WusonOBJ.obj")), findMaterial("brass"), -40, 10);
    const glm::vec3 c = s.bounds().center();
    s.lights = {point(c + glm::vec3(2, 2, 3), {0.6f, 0.1f, 0.02f})};
    s.lights[0].diffuse = {2.5f, 2.2f, 2.0f, 1};  // brighter than 1, which GL does not clamp
    s.lightModel.localViewer = true;
    return s;
}

Scene spiderFileMaterials() {
    // The spider with the six materials of its MTL, two colored lights, scene ambient 0.3.
    Scene s = framedScene(loadPrepared(models("OBJ/spider.obj")), std::nullopt, 20, 35);
    s.lights = {directional({-1, 2, 1}, {0.9f, 0.8f, 0.7f}, {1, 1, 1}),
                directional({1, 0.5f, -1}, {0.2f, 0.3f, 0.6f})};
    s.lights[1].ambient = {0.1f, 0.1f, 0.1f, 1};
    s.lightModel.ambient = {0.3f, 0.3f, 0.3f, 1};
    return s;
}

Scene sphereChromeHeadlight() {
    return framedScene(sphere(), findMaterial("chrome"), 0, 0);  // GL's default LIGHT0
}

Scene sphereDirectionalSpots() {
    // GL applies a spot cone to directional lights too: the first is inside its cone
    // (5.7° off a 8° cutoff, so dimmed by cos^20 = 0.905), the second outside (dark).
    Scene s = framedScene(sphere(), findMaterial("polished_gold"), 0, 0);
    Light inside = directional({0, 0, 1});
    inside.spotDirection = {0.1f, 0, -1};
    inside.spotCutoff = 8;
    inside.spotExponent = 20;
    Light outside = directional({1, 1, 0}, {0, 0, 1});
    outside.spotDirection = {0, 0, -1};
    outside.spotCutoff = 30;
    s.lights = {inside, outside};
    return s;
}

Scene backOfAPlaneShininessZero() {
    // A square seen from behind, lit from behind it, with shininess 0: n·L > 0 but n·H < 0,
    // where GL takes (n⊙H)^0 as 1. Half of it is a second material with shininess 5 (dark).
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = {{-1, -1, 0}, {-1, 1, 0}, {1, -1, 0}, {1, 1, 0}};
    mesh->normals.assign(4, {0, 0, -1});
    mesh->triangles = {{0, 1, 2}, {2, 1, 3}};  // clockwise from the camera: facing away
    mesh->triangleMaterials = {0, 1};
    Material glossless;
    glossless.specular = {0.9f, 0.8f, 0.7f, 1};
    glossless.shininess = 0;
    Material glossy = glossless;
    glossy.shininess = 5;
    mesh->materials = {glossless, glossy};
    Scene s = framedScene(mesh, std::nullopt, 0, 0);
    s.lights = {directional({0, 0.6f, -0.8f})};
    return s;
}

Scene stlCopperOrtho() {
    // Binary STL: corners welded, normals computed; orthographic camera.
    Scene s = framedScene(loadPrepared(models("STL/Spider_binary.stl")), findMaterial("copper"), 60,
                          25, Projection::orthographic);
    s.lights = {directional({0.3f, 1, 0.6f})};
    return s;
}

Scene felsTwoSided() {
    // A 3DS terrain piece (an open surface), seen from both sides, with two-sided lighting.
    Scene s = framedScene(loadPrepared(models("3DS/fels.3ds")), findMaterial("pewter"), 150, 30);
    s.lights = {directional({0, 1, 1})};
    s.lightModel.twoSided = true;
    return s;
}

Scene planeThroughTheEye() {
    // A floor 40 units long that passes under and behind the camera: the near plane cuts it.
    // Lit by a spotlight (cutoff 25°, exponent 8) and a sphere standing on it.
    auto floor = std::make_shared<Mesh>();
    const int n = 40;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            floor->positions.push_back({-20.0f + i, 0, -20.0f + j});
            floor->normals.push_back({0, 1, 0});
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
            floor->triangles.push_back({a, c, b});
            floor->triangles.push_back({b, c, d});
        }
    floor->triangleMaterials.assign(floor->triangles.size(), 0);
    floor->materials = {*findMaterial("jade")};
    Scene s;
    s.instances.push_back({floor, glm::mat4(1.0f), std::nullopt});
    Instance ball;
    ball.mesh = sphere();
    ball.model = glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, -3));
    ball.material = findMaterial("ruby");
    s.instances.push_back(ball);
    s.camera.eye = {0, 1.5f, 4};
    s.camera.target = {0, 0.8f, -3};
    s.camera.fovY = 60;
    s.camera.near = 0.5f;
    s.camera.far = 60;
    Light spot = point({0, 5, 0});
    spot.spotDirection = {0, -1, -0.4f};
    spot.spotCutoff = 25;
    spot.spotExponent = 8;
    s.lights = {spot, directional({0, 1, 2}, {0.3f, 0.3f, 0.3f}, {0.5f, 0.5f, 0.5f})};
    return s;
}

// The bundled bunny with a color at each vertex (its position across its box as red, green and
// blue), written here as a binary PLY of uchar colors: facet reads it with its own loader, the
// reference with Assimp's.
std::string coloredBunnyFile() {
    // (removed when the test program ends)
    struct TemporaryFile {
        std::string path;
        ~TemporaryFile() {
            std::error_code ignored;
            std::filesystem::remove(path, ignored);
        }
    };
    static const TemporaryFile made = [] {
        const Mesh bunny = loadMesh(FACET_SOURCE_DIR "/data/bunny.ply");
        const Bounds b = computeBounds(bunny);
        std::string out = "ply\nformat binary_little_endian 1.0\nelement vertex " +
                          std::to_string(bunny.positions.size()) +
                          "\nproperty float x\nproperty float y\nproperty float z\nproperty "
                          "uchar red\nproperty uchar green\nproperty uchar blue\nelement face " +
                          std::to_string(bunny.triangles.size()) +
                          "\nproperty list uchar int vertex_indices\nend_header\n";
        for (const glm::vec3& p : bunny.positions) {
            out.append(reinterpret_cast<const char*>(&p), sizeof p);
            const glm::vec3 f = (p - b.min) / (b.max - b.min);
            const std::uint8_t c[3] = {std::uint8_t(255 * f.x), std::uint8_t(255 * f.y),
                                       std::uint8_t(255 * (1 - f.z))};
            out.append(reinterpret_cast<const char*>(c), 3);
        }
        for (const glm::uvec3& t : bunny.triangles) {
            const std::uint8_t three = 3;
            const std::int32_t corners[3] = {std::int32_t(t.x), std::int32_t(t.y),
                                             std::int32_t(t.z)};
            out.append(reinterpret_cast<const char*>(&three), 1);
            out.append(reinterpret_cast<const char*>(corners), sizeof corners);
        }
        const std::string file = (std::filesystem::temp_directory_path() /
                                  ("facet_colored_bunny_" + std::to_string(::getpid()) + ".ply"))
                                     .string();
        writeFileAtomically(file, std::vector<std::uint8_t>(out.begin(), out.end()));
        return TemporaryFile{file};
    }();
    return made.path;
}

Scene bunnyVertexColors() {
    // GL_COLOR_MATERIAL: the colors are the ambient and diffuse, the material's specular (white,
    // shininess 40) stays; two lights, one a colored point light.
    Material glossy;
    glossy.specular = {0.6f, 0.6f, 0.6f, 1};
    glossy.shininess = 40;
    Scene s = framedScene(loadPrepared(coloredBunnyFile()), glossy, -20, 15);
    s.lights = {directional({1, 1, 1}), point(s.bounds().center() + glm::vec3(0, 0.3f, 0.3f))};
    s.lights[1].diffuse = {0.4f, 0.3f, 0.8f, 1};
    s.lightModel.ambient = {0.3f, 0.3f, 0.3f, 1};
    return s;
}

Scene bunnyLectureSpecular() {
    Scene s = bunnyGold();
    s.lightModel.specular = SpecularModel::phong;
    return s;
}

void PrintTo(const ParityCase& c, std::ostream* out) {
    *out << c.name;
}

class Parity : public ::testing::TestWithParam<ParityCase> {
  protected:
    static testing::GlReference& gl() {
        static testing::GlReference reference;
        return reference;
    }
};

// What both renderers draw a case with, `samples` a pixel. The reference draws without
// GL_BLEND: the translucent library materials (ruby, jade) opaque.
RenderOptions optionsOf(const ParityCase& c, int samples = 1) {
    RenderOptions options;
    options.width = kWidth;
    options.height = kHeight;
    applyMode(options, c.mode);
    options.cullBackFaces = c.cull;
    options.background = {0.1f, 0.2f, 0.3f, 1};
    options.blending.enabled = false;
    options.samples = samples;
    // The spider's JPEG textures are not read by the reference's loader: these cases compare
    // the materials, texture_test the textures.
    options.textures = false;
    return options;
}

// Both images into $FACET_PARITY_DUMP, to look at a failure.
void dumpIfAsked(const std::string& name, const Frame& ours, const Frame& theirs) {
    const char* dump = std::getenv("FACET_PARITY_DUMP");
    if (!dump) return;
    writeFileAtomically(std::string(dump) + "/" + name + "_facet.png", encodePng(ours, false));
    writeFileAtomically(std::string(dump) + "/" + name + "_gl.png", encodePng(theirs, false));
}

TEST_P(Parity, MatchesOpenGL) {
    const ParityCase& c = GetParam();
    const Scene scene = c.scene();
    const RenderOptions options = optionsOf(c);
    const Frame ours = render(scene, options);
    const Frame theirs = gl().render(referenceScene(scene), options);
    const testing::ImageDifference d = testing::compareRgb(ours, theirs);
    // The drawn surface, by either renderer (theirs: not the background color), so that the
    // bars below are not diluted by background pixels that match trivially.
    const std::uint8_t background[3] = {26, 51, 76};  // 0.1, 0.2, 0.3 as unorm8
    std::vector<bool> surface(ours.depth.size());
    std::size_t drawn = 0;
    for (std::size_t i = 0; i < surface.size(); ++i)
        drawn += surface[i] =
            ours.depth[i] < 1.0f || std::memcmp(&theirs.rgba[4 * i], background, 3) != 0;
    const testing::ImageDifference onSurface = testing::compareRgb(ours, theirs, &surface);
    dumpIfAsked(c.name, ours, theirs);
    std::printf(
        "parity %-34s surface %4.1f%% of the image: mean |d| %.4f/255, within 1/255 %.4f%%, "
        "over 2/255 %zu px, max %d (image mean %.4f) [%s]\n",
        c.name, 100.0 * drawn / (kWidth * kHeight), onSurface.meanAbs,
        100.0 * onSurface.fractionWithin1, onSurface.over2, onSurface.maxAbs, d.meanAbs,
        gl().renderer().c_str());
    // Bars near what is measured (surface mean ≤ 0.0008/255, ≥ 99.998% within 1/255, at most
    // 1 pixel over 2/255 in a scene: a flat face's edge pixel given to its neighbour differs by
    // the faces' color step, 45/255 once on the bunny, hence no max for flat).
    EXPECT_GT(drawn, std::size_t(kWidth * kHeight / 50));
    EXPECT_LE(onSurface.meanAbs, 0.02);
    EXPECT_GE(onSurface.fractionWithin1, 0.999);
    EXPECT_LE(onSurface.over2, 4u);
    if (c.mode != RenderMode::flat) EXPECT_LE(onSurface.maxAbs, 2);
}

const ParityCase kCases[] = {
    {"bunny_gold_flat", bunnyGold, RenderMode::flat},
    {"bunny_gold_gouraud", bunnyGold, RenderMode::gouraud},
    {"bunny_gold_phong", bunnyGold, RenderMode::phong},
    {"bunny_lecture_specular_phong", bunnyLectureSpecular, RenderMode::phong},
    {"wuson_brass_local_flat", wusonBrassLocal, RenderMode::flat},
    {"wuson_brass_local_gouraud", wusonBrassLocal, RenderMode::gouraud},
    {"wuson_brass_local_phong", wusonBrassLocal, RenderMode::phong},
    {"spider_mtl_flat", spiderFileMaterials, RenderMode::flat},
    {"spider_mtl_gouraud", spiderFileMaterials, RenderMode::gouraud},
    {"spider_mtl_phong", spiderFileMaterials, RenderMode::phong},
    {"sphere_chrome_gouraud", sphereChromeHeadlight, RenderMode::gouraud},
    {"sphere_chrome_phong", sphereChromeHeadlight, RenderMode::phong},
    {"sphere_directional_spots_gouraud", sphereDirectionalSpots, RenderMode::gouraud},
    {"sphere_directional_spots_phong", sphereDirectionalSpots, RenderMode::phong},
    {"back_of_plane_shininess_0_flat", backOfAPlaneShininessZero, RenderMode::flat},
    {"back_of_plane_shininess_0_gouraud", backOfAPlaneShininessZero, RenderMode::gouraud},
    {"back_of_plane_shininess_0_phong", backOfAPlaneShininessZero, RenderMode::phong},
    {"stl_copper_ortho_flat", stlCopperOrtho, RenderMode::flat},
    {"stl_copper_ortho_gouraud", stlCopperOrtho, RenderMode::gouraud},
    {"stl_copper_ortho_phong_cull", stlCopperOrtho, RenderMode::phong, true},
    {"fels_two_sided_gouraud", felsTwoSided, RenderMode::gouraud},
    {"fels_two_sided_phong", felsTwoSided, RenderMode::phong},
    {"fels_two_sided_flat", felsTwoSided, RenderMode::flat},
    {"plane_through_eye_gouraud", planeThroughTheEye, RenderMode::gouraud},
    {"plane_through_eye_phong", planeThroughTheEye, RenderMode::phong},
    {"plane_through_eye_flat_cull", planeThroughTheEye, RenderMode::flat, true},
    {"bunny_vertex_colors_flat", bunnyVertexColors, RenderMode::flat},
    {"bunny_vertex_colors_gouraud", bunnyVertexColors, RenderMode::gouraud},
    {"bunny_vertex_colors_phong", bunnyVertexColors, RenderMode::phong},
};

TEST(FillRule, TiesOnPixelCentersMatchLlvmpipeExactly) {
    // A grid whose every vertex lies exactly on a pixel center, seen orthographically: edges run
    // through rows and columns of centers, so each of those pixels is decided by the tie rule
    // alone. Three emissive materials in turn make any pixel given to the wrong triangle show.
    // Shifted by a quarter pixel, no center lies on an edge: a control.
    static testing::GlReference gl;
    for (float offset : {0.5f, 0.0f, 0.25f}) {
        auto mesh = std::make_shared<Mesh>();
        const int n = 8;
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) {
                mesh->positions.push_back(
                    {-28.0f + offset + 7.0f * i, -28.0f + offset + 7.0f * j, 0});
                mesh->normals.push_back({0, 0, 1});
            }
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
                if ((i + j) % 2) {
                    mesh->triangles.push_back({a, b, d});
                    mesh->triangles.push_back({a, d, c});
                } else {
                    mesh->triangles.push_back({a, b, c});
                    mesh->triangles.push_back({b, d, c});
                }
            }
        for (std::size_t t = 0; t < mesh->triangles.size(); ++t)
            mesh->triangleMaterials.push_back(t % 3);
        mesh->materials.resize(3);
        for (int m = 0; m < 3; ++m) {
            mesh->materials[m].ambient = mesh->materials[m].diffuse = {0, 0, 0, 1};
            mesh->materials[m].emission = {m == 0, m == 1, m == 2, 1};
        }
        Scene s;
        s.instances.push_back({mesh, glm::mat4(1.0f), std::nullopt});
        s.camera.projection = Projection::orthographic;
        s.camera.eye = {0, 0, 5};
        s.camera.orthoHeight = 64;  // one world unit per pixel; centers at x.5
        s.camera.near = 1;
        s.camera.far = 10;
        RenderOptions o;
        o.width = o.height = 64;
        applyMode(o, RenderMode::flat);
        const Frame ours = render(s, o), theirs = gl.render(s, o);
        int differing = 0;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x)
                differing += std::memcmp(ours.pixel(x, y), theirs.pixel(x, y), 3) != 0;
        EXPECT_EQ(differing, 0) << "offset " << offset;
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Parity, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<ParityCase>& info) {
                             return info.param.name;
                         });

// GL_MULTISAMPLE with 4 samples a pixel, resolved by glBlitFramebuffer, against facet's
// RenderOptions::samples = 4. The bars, over the pixels either renderer drew: mean |Δ| ≤
// 0.5/255 and ≥ 99.5% of pixels within 2/255 (issue 15's), on the edges too.
class MultisampleParity : public Parity {};

TEST_P(MultisampleParity, MatchesOpenGL) {
    const ParityCase& c = GetParam();
    const Scene scene = c.scene();
    const RenderOptions options = optionsOf(c, 4);
    const Frame ours = render(scene, options);
    const Frame theirs = gl().render(referenceScene(scene), options);
    const std::uint8_t background[3] = {26, 51, 76};
    std::vector<bool> surface(ours.depth.size());
    std::size_t drawn = 0, edges = 0;
    for (std::size_t i = 0; i < surface.size(); ++i) {
        const bool ourBackground = std::memcmp(&ours.rgba[4 * i], background, 3) == 0;
        const bool theirBackground = std::memcmp(&theirs.rgba[4 * i], background, 3) == 0;
        drawn += surface[i] = !ourBackground || !theirBackground;
        // a silhouette's pixel: partly covered, its center outside (antialiasing at work)
        edges += !ourBackground && ours.depth[i] == 1.0f;
    }
    const testing::ImageDifference d = testing::compareRgb(ours, theirs, &surface);
    dumpIfAsked(std::string(c.name) + "_msaa4", ours, theirs);
    std::printf(
        "msaa4 %-34s surface %4.1f%%, %zu edge px: mean |d| %.4f/255, within 1/255 %.4f%%, "
        "within 2/255 %.4f%%, over 2/255 %zu px, max %d\n",
        c.name, 100.0 * drawn / (kWidth * kHeight), edges, d.meanAbs, 100.0 * d.fractionWithin1,
        100.0 * d.fractionWithin2, d.over2, d.maxAbs);
    EXPECT_GT(edges, std::size_t(100));  // there are edges to antialias
    EXPECT_LE(d.meanAbs, 0.5);
    EXPECT_GE(d.fractionWithin2, 0.995);
}

const ParityCase kMultisampleCases[] = {
    {"bunny_gold_flat", bunnyGold, RenderMode::flat},
    {"bunny_gold_gouraud", bunnyGold, RenderMode::gouraud},
    {"wuson_brass_local_phong", wusonBrassLocal, RenderMode::phong},
    {"spider_mtl_gouraud", spiderFileMaterials, RenderMode::gouraud},
    {"stl_copper_ortho_phong_cull", stlCopperOrtho, RenderMode::phong, true},
    {"fels_two_sided_flat", felsTwoSided, RenderMode::flat},
    {"plane_through_eye_gouraud", planeThroughTheEye, RenderMode::gouraud},
    {"bunny_vertex_colors_phong", bunnyVertexColors, RenderMode::phong},
};

INSTANTIATE_TEST_SUITE_P(Scenes, MultisampleParity, ::testing::ValuesIn(kMultisampleCases),
                         [](const ::testing::TestParamInfo<ParityCase>& info) {
                             return info.param.name;
                         });

}  // namespace
}  // namespace facet
