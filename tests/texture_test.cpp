// Textures: a textured plane in perspective against its analytic image (the ray through each
// pixel center meets the plane; the texel is looked up there by the GL spec's rules, written
// here from the spec), trilinear filtering against OpenGL's own mipmaps on llvmpipe, glTF's
// BoxTextured in its three packagings against the coordinates its accessors hold, and every bad
// texture the loaders may meet.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include <spng.h>
#include <zlib.h>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <facet/error.hpp>
#include <facet/io.hpp>
#include <facet/names.hpp>
#include <facet/render.hpp>
#include <facet/texture.hpp>

#include "base64.hpp"
#include "gl_reference.hpp"
#include "test_scenes.hpp"

namespace facet {
namespace {

void writeFile(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

// A texture's texels as the test knows them: row j = 0 at t = 0 (GL's order), RGBA8.
struct Texels {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
    const std::uint8_t* at(int i, int j) const { return &rgba[(std::size_t(j) * width + i) * 4]; }
};

Texels randomTexels(int width, int height, unsigned seed) {
    Texels t{width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 4)};
    std::mt19937 random(seed);
    for (std::size_t i = 0; i < t.rgba.size(); ++i)
        t.rgba[i] = i % 4 == 3 ? 255 : std::uint8_t(random() % 256);
    return t;
}

// The texture facet is given: the same texels, top row first as an image file holds them.
std::shared_ptr<const Texture> textureOf(const Texels& t) {
    std::vector<std::uint8_t> topFirst(t.rgba.size());
    const std::size_t row = std::size_t(t.width) * 4;
    for (int j = 0; j < t.height; ++j)
        std::copy_n(&t.rgba[std::size_t(j) * row], row,
                    &topFirst[std::size_t(t.height - 1 - j) * row]);
    return makeTexture("test texels", t.width, t.height, topFirst);
}

// The first texture among the mesh's materials (an OBJ's first is Assimp's default), or null.
std::shared_ptr<const Texture> anyTexture(const Mesh& mesh) {
    for (const Material& m : mesh.materials)
        if (m.texture) return m.texture;
    return nullptr;
}

// The square [−1, 1]² at z = 0, facing +Z, its texture coordinates (s, t) = repeats·(x + 1)/2,
// repeats·(y + 1)/2, lit to exactly white (emission 1, nothing else): each pixel is its texel.
std::shared_ptr<Mesh> texturedSquare(std::shared_ptr<const Texture> texture, float repeats) {
    auto mesh = std::make_shared<Mesh>();
    mesh->positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    mesh->normals.assign(4, {0, 0, 1});
    for (const glm::vec3& p : mesh->positions)
        mesh->uvs.push_back(repeats * (glm::vec2(p) + 1.0f) / 2.0f);
    mesh->triangles = {{0, 1, 2}, {0, 2, 3}};
    mesh->triangleMaterials = {0, 0};
    Material white;
    white.ambient = white.diffuse = white.specular = {0, 0, 0, 1};
    white.emission = {1, 1, 1, 1};
    white.texture = std::move(texture);
    mesh->materials = {white};
    return mesh;
}

Scene perspectiveScene(std::shared_ptr<const Mesh> mesh, glm::vec3 eye) {
    Scene s;
    s.instances.push_back({std::move(mesh), glm::mat4(1.0f), std::nullopt});
    s.camera.eye = eye;
    s.camera.target = {0, 0.2f, 0};
    s.camera.up = {0, 0, 1};
    s.camera.fovY = 45;
    s.camera.near = 0.5f;
    s.camera.far = 20;
    return s;
}

// Where the ray through pixel (x, row)'s center (rows top down) meets the plane z = 0, by the
// camera's GL matrices (gluLookAt, gluPerspective) in double precision; false if it misses.
bool planePointAt(const Scene& s, int width, int height, int x, int row, glm::dvec2& point) {
    const Camera& c = s.camera;
    const glm::dmat4 view = glm::lookAt(glm::dvec3(c.eye), glm::dvec3(c.target), glm::dvec3(c.up));
    const glm::dmat4 projection = glm::perspective(
        glm::radians(double(c.fovY)), double(width) / height, double(c.near), double(c.far));
    const glm::dmat4 inverse = glm::inverse(projection * view);
    const double nx = (x + 0.5) / width * 2 - 1, ny = 1 - (row + 0.5) / height * 2;
    glm::dvec4 a = inverse * glm::dvec4(nx, ny, -1, 1), b = inverse * glm::dvec4(nx, ny, 1, 1);
    const glm::dvec3 from = glm::dvec3(a) / a.w, to = glm::dvec3(b) / b.w;
    if (std::abs(to.z - from.z) < 1e-12) return false;
    const double k = -from.z / (to.z - from.z);
    if (k < 0) return false;
    point = glm::dvec2(from + k * (to - from));
    return true;
}

int repeatIndex(long i, int size) {
    const long m = i % size;
    return int(m < 0 ? m + size : m);
}

// GL_NEAREST (spec 4.6 eq. 8.10 with GL_REPEAT): the texel ⌊u⌋, ⌊v⌋ with u = s·width.
glm::dvec4 nearestOf(const Texels& t, double s, double tt) {
    const std::uint8_t* p = t.at(repeatIndex(long(std::floor(s * t.width)), t.width),
                                 repeatIndex(long(std::floor(tt * t.height)), t.height));
    return glm::dvec4(p[0], p[1], p[2], p[3]);
}

// GL_LINEAR (eq. 8.11): i0 = ⌊u − ½⌋, α = frac(u − ½), the four texels weighted.
glm::dvec4 bilinearOf(const Texels& t, double s, double tt) {
    const double u = s * t.width - 0.5, v = tt * t.height - 0.5;
    const long i0 = long(std::floor(u)), j0 = long(std::floor(v));
    const double a = u - std::floor(u), b = v - std::floor(v);
    glm::dvec4 sum(0.0);
    for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di) {
            const std::uint8_t* p =
                t.at(repeatIndex(i0 + di, t.width), repeatIndex(j0 + dj, t.height));
            sum += (di ? a : 1 - a) * (dj ? b : 1 - b) * glm::dvec4(p[0], p[1], p[2], p[3]);
        }
    return sum;
}

struct Agreement {
    std::size_t compared = 0, within1 = 0;
    int maxAbs = 0;
};

// Each pixel well inside the square (and, for nearest, not within 1% of a texel from a texel
// boundary, where rounding may pick either) against `expected` at its plane point.
template <class Expected>
Agreement compareWithPlane(const Frame& frame, const Scene& s, float repeats, bool nearest,
                           Expected&& expected) {
    Agreement a;
    for (int row = 0; row < frame.height; ++row)
        for (int x = 0; x < frame.width; ++x) {
            glm::dvec2 p;
            if (!planePointAt(s, frame.width, frame.height, x, row, p)) continue;
            if (std::abs(p.x) > 0.95 || std::abs(p.y) > 0.95) continue;
            const double st[2] = {repeats * (p.x + 1) / 2, repeats * (p.y + 1) / 2};
            const glm::dvec4 want = expected(st[0], st[1]);
            if (want.a < 0) continue;  // (ambiguous)
            const std::uint8_t* got = &frame.rgba[(std::size_t(row) * frame.width + x) * 4];
            int worst = 0;
            for (int k = 0; k < 3; ++k)
                worst = std::max(worst, std::abs(int(got[k]) - int(std::lround(want[k]))));
            ++a.compared;
            a.within1 += worst <= 1;
            a.maxAbs = std::max(a.maxAbs, worst);
        }
    (void)nearest;
    return a;
}

RenderOptions textureOptions(int width, int height, Shading shading, TextureFilter filter) {
    RenderOptions o;
    o.width = width, o.height = height;
    o.shading = shading;
    o.textureFilter = filter;
    o.threads = 2;
    return o;
}

// A 7×5 texture (neither side a power of two), repeated 3 times, seen in perspective: nearest
// and bilinear texels exactly where the analytic ray meets the plane, in each shading mode and
// with 4 samples (the texel taken at the pixel center).
TEST(TexturedPlane, NearestAndBilinearTexelsAreThoseOfTheRayThroughEachPixelCenter) {
    const Texels texels = randomTexels(7, 5, 11);
    const float repeats = 3;
    const Scene s =
        perspectiveScene(texturedSquare(textureOf(texels), repeats), {0.3f, -2.6f, 1.7f});
    Renderer renderer;
    for (const Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        for (const int samples : {1, 4}) {
            SCOPED_TRACE(std::string(shading == Shading::flat      ? "flat"
                                     : shading == Shading::gouraud ? "gouraud"
                                                                   : "phong") +
                         " samples " + std::to_string(samples));
            RenderOptions o = textureOptions(221, 163, shading, TextureFilter::nearest);
            o.samples = samples;
            const Frame nearest = renderer.render(s, o);
            const Agreement n =
                compareWithPlane(nearest, s, repeats, true, [&](double ss, double tt) {
                    const double u = ss * texels.width, v = tt * texels.height;
                    const double du = u - std::floor(u), dv = v - std::floor(v);
                    if (std::min({du, 1 - du, dv, 1 - dv}) < 0.01) return glm::dvec4(-1);
                    return nearestOf(texels, ss, tt);
                });
            o.textureFilter = TextureFilter::linear;
            const Frame linear = renderer.render(s, o);
            const Agreement l =
                compareWithPlane(linear, s, repeats, false,
                                 [&](double ss, double tt) { return bilinearOf(texels, ss, tt); });
            ASSERT_GT(n.compared, 5000u);
            ASSERT_GT(l.compared, 5000u);
            // Measured: nearest equal everywhere, bilinear within 1/255 (float weights).
            EXPECT_EQ(n.maxAbs, 0) << n.compared << " pixels compared";
            EXPECT_LE(l.maxAbs, 1) << l.compared << " pixels compared";
        }
    }
}

// Bilinear and trilinear filtering of a plane that recedes to a grazing angle (minified by up
// to some 30x) against OpenGL's GL_LINEAR and GL_LINEAR_MIPMAP_LINEAR on llvmpipe, its mipmaps
// made by its own glGenerateMipmap: gouraud against fixed-function GL_MODULATE, phong against
// the reference's fragment shader times texture2D.
TEST(TexturedPlane, BilinearAndTrilinearMatchOpenGl) {
    const Texels texels = randomTexels(64, 64, 5);
    const float repeats = 12;
    const Scene s =
        perspectiveScene(texturedSquare(textureOf(texels), repeats), {0.0f, -2.2f, 0.7f});
    testing::GlReference gl;
    Renderer renderer;
    for (const auto& [filter, shading] : {std::pair{TextureFilter::linear, Shading::gouraud},
                                          {TextureFilter::trilinear, Shading::gouraud},
                                          {TextureFilter::trilinear, Shading::phong}}) {
        SCOPED_TRACE(std::string(nameOf(filter)) + " " + std::string(nameOf(shading)));
        const RenderOptions o = textureOptions(256, 192, shading, filter);
        const Frame ours = renderer.render(s, o);
        const Frame theirs = gl.render(s, o);
        std::vector<bool> mask(std::size_t(o.width) * o.height, false);
        std::size_t drawn = 0;
        for (int row = 0; row < o.height; ++row)
            for (int x = 0; x < o.width; ++x) {
                glm::dvec2 p;
                if (planePointAt(s, o.width, o.height, x, row, p) && std::abs(p.x) < 0.97 &&
                    std::abs(p.y) < 0.97)
                    mask[std::size_t(row) * o.width + x] = true, ++drawn;
            }
        ASSERT_GT(drawn, 10000u);
        const testing::ImageDifference d = testing::compareRgb(ours, theirs, &mask);
        if (const char* dump = std::getenv("FACET_PARITY_DUMP"))
            for (const auto& [frame, name] : {std::pair{&ours, "facet"}, {&theirs, "gl"}}) {
                const std::vector<std::uint8_t> png = encodePng(*frame, false);
                writeFile(std::string(dump) + "/" + std::string(nameOf(filter)) + "_" +
                              std::string(nameOf(shading)) + "_" + name + ".png",
                          std::string(png.begin(), png.end()));
            }
        // Measured: linear mean 0.22/255, every pixel within 1; trilinear mean 0.34/255,
        // 99.93% within 2, max 3 (llvmpipe weighs texels and levels in 8 bits, facet in floats).
        EXPECT_LE(d.meanAbs, 0.5) << gl.renderer();
        EXPECT_GE(d.fractionWithin2, 0.995) << "max " << d.maxAbs;
        EXPECT_LE(d.maxAbs, 3);
    }
}

// Decodes a PNG file (libspng): RGBA8, top row first.
Texels readPng(const std::string& path, bool& ok) {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    Texels t;
    spng_ctx* ctx = spng_ctx_new(0);
    spng_set_png_buffer(ctx, bytes.data(), bytes.size());
    spng_ihdr header{};
    std::size_t size = 0;
    ok = spng_get_ihdr(ctx, &header) == 0 &&
         spng_decoded_image_size(ctx, SPNG_FMT_RGBA8, &size) == 0;
    if (ok) {
        t.width = int(header.width), t.height = int(header.height);
        t.rgba.resize(size);
        ok = spng_decode_image(ctx, t.rgba.data(), size, SPNG_FMT_RGBA8, 0) == 0;
    }
    spng_ctx_free(ctx);
    return t;
}

const std::string kBoxes = std::string(ASSIMP_MODELS) + "/glTF2/BoxTextured-glTF";

// BoxTextured's front face (world +Z, after its node's rotation) seen head-on: its texture as each
// file's accessors and sampler map it. Read from the files by hand (TEXCOORD_0 and POSITION at the
// four corners of the mesh's −Y face, which the node turns to +Z): u = 3.5 − x, v = 0.5 − y in
// glTF's convention (v = 0 the image's top row) in all three. BoxTextured.gltf samples with wrapS
// MIRRORED_REPEAT and wrapT CLAMP_TO_EDGE: the image upright and unmirrored, s = x + ½ from its
// left. Debian's binary and embedded copies say REPEAT for both: s = u − 3 = ½ − x, the image
// mirrored left to right (as every viewer that honours the sampler draws them).
TEST(GltfTextures, BoxTexturedShowsItsImageAsItsSamplerMapsItInEveryPackaging) {
    bool ok = false;
    const Texels logo = readPng(kBoxes + "/CesiumLogoFlat.png", ok);
    ASSERT_TRUE(ok);
    Renderer renderer;
    RenderOptions o;
    o.width = o.height = 240;
    o.shading = Shading::flat;  // one lit color over the face, times its texels
    for (const auto& [file, mirrored] : {std::pair{kBoxes + "/BoxTextured.gltf", false},
                                         {kBoxes + "-Binary/BoxTextured.glb", true},
                                         {kBoxes + "-Embedded/BoxTextured.gltf", true}}) {
        SCOPED_TRACE(file);
        LoadReport report;
        auto mesh = std::make_shared<Mesh>(loadMesh(file, &report));
        EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
        ASSERT_TRUE(anyTexture(*mesh));
        const Frame f = renderer.render(testing::headOnScene(mesh, 1.2f), o);
        // The face's color over the texel's, per channel: one lit color across it.
        std::vector<double> ratios[3];
        std::vector<std::pair<std::size_t, glm::dvec3>> expected;
        for (int row = 0; row < f.height; ++row)
            for (int x = 0; x < f.width; ++x) {
                const double wx = ((x + 0.5) / f.width - 0.5) * 1.2;
                const double wy = (0.5 - (row + 0.5) / f.height) * 1.2;
                if (std::abs(wx) > 0.48 || std::abs(wy) > 0.48) continue;
                const double s = mirrored ? 0.5 - wx : wx + 0.5, v = 0.5 - wy;
                const int i = std::clamp(int(s * logo.width), 0, logo.width - 1);
                const int j = std::clamp(int(v * logo.height), 0, logo.height - 1);  // (top down)
                const std::uint8_t* texel = logo.at(i, j);
                const std::size_t at = (std::size_t(row) * f.width + x) * 4;
                const glm::dvec3 t(texel[0], texel[1], texel[2]);
                expected.emplace_back(at, t);
                for (int k = 0; k < 3; ++k)
                    if (t[k] > 64) ratios[k].push_back(f.rgba[at + k] / t[k]);
            }
        glm::dvec3 lit;
        for (int k = 0; k < 3; ++k) {
            ASSERT_FALSE(ratios[k].empty());
            std::nth_element(ratios[k].begin(), ratios[k].begin() + ratios[k].size() / 2,
                             ratios[k].end());
            lit[k] = ratios[k][ratios[k].size() / 2];
        }
        std::size_t close = 0;
        for (const auto& [at, t] : expected) {
            double worst = 0;
            for (int k = 0; k < 3; ++k)
                worst = std::max(worst, std::abs(f.rgba[at + k] - lit[k] * t[k]));
            close += worst <= 6;  // (the image's own edges are filtered: a texel's width)
        }
        EXPECT_GT(double(close) / double(expected.size()), 0.95) << expected.size() << " pixels";
    }
}

// A temporary folder, removed with what it holds.
struct Folder {
    std::filesystem::path path;
    explicit Folder(const std::string& name)
        : path(std::filesystem::temp_directory_path() / (name + std::to_string(::getpid()))) {
        std::filesystem::create_directories(path);
    }
    ~Folder() { std::filesystem::remove_all(path); }
    std::string file(const std::string& name) const { return (path / name).string(); }
};

// An OBJ square with texture coordinates whose material's map_Kd is `image`.
std::string writeTexturedObj(const Folder& folder, const std::string& image) {
    writeFile(folder.file("square.mtl"), "newmtl paper\nKd 1 1 1\nmap_Kd " + image + "\n");
    writeFile(folder.file("square.obj"),
              "mtllib square.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
              "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl paper\nf 1/1 2/2 3/3 4/4\n");
    return folder.file("square.obj");
}

// A PNG of width × height texels of one color (RGBA8), through facet's own writer.
std::string solidPng(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    Frame frame;
    frame.width = width, frame.height = height;
    frame.rgba.resize(std::size_t(width) * height * 4);
    for (std::size_t i = 0; i < frame.rgba.size(); i += 4)
        frame.rgba[i] = r, frame.rgba[i + 1] = g, frame.rgba[i + 2] = b, frame.rgba[i + 3] = 255;
    const std::vector<std::uint8_t> png = encodePng(frame, false, 1);
    return std::string(png.begin(), png.end());
}

// The PNG with its header's width one more (facet writes no image that wide): its IHDR chunk's
// width and CRC rewritten.
std::string widenedPng(std::string png) {
    const std::size_t ihdr = 8 + 4;  // past the signature and the chunk's length
    std::uint32_t w = (std::uint32_t(std::uint8_t(png[ihdr + 4])) << 24) |
                      (std::uint32_t(std::uint8_t(png[ihdr + 5])) << 16) |
                      (std::uint32_t(std::uint8_t(png[ihdr + 6])) << 8) |
                      std::uint32_t(std::uint8_t(png[ihdr + 7]));
    ++w;
    for (int k = 0; k < 4; ++k) png[ihdr + 4 + k] = char(w >> (24 - 8 * k));
    const std::uint32_t crc =
        std::uint32_t(crc32(0, reinterpret_cast<const Bytef*>(&png[ihdr]), 4 + 13));
    for (int k = 0; k < 4; ++k) png[ihdr + 17 + k] = char(crc >> (24 - 8 * k));
    return png;
}

bool anyWarningNames(const LoadReport& report, const std::string& what) {
    return std::any_of(report.warnings.begin(), report.warnings.end(),
                       [&](const std::string& w) { return w.find(what) != std::string::npos; });
}

TEST(BadTextures, MissingTruncatedAndForeignImagesAreWarningsAndTheSurfaceIsUntextured) {
    const Folder folder("facet_bad_textures");
    const std::string png = solidPng(8, 8, 200, 100, 50);
    writeFile(folder.file("truncated.png"), png.substr(0, png.size() / 2));
    writeFile(folder.file("notes.png"), "these are not the texels you are looking for");
    writeFile(folder.file("empty.png"), "");
    for (const std::string image : {"missing.png", "truncated.png", "notes.png", "empty.png"}) {
        SCOPED_TRACE(image);
        LoadReport report;
        const Mesh mesh = loadMesh(writeTexturedObj(folder, image), &report);
        EXPECT_FALSE(anyTexture(mesh));
        EXPECT_TRUE(anyWarningNames(report, image)) << "no warning names " << image;
        EXPECT_FALSE(mesh.uvs.empty());
        RenderOptions o;
        o.width = o.height = 32;
        o.shading = Shading::flat;
        auto shared = std::make_shared<Mesh>(mesh);
        const Frame f = Renderer().render(testing::headOnScene(shared, 2.5f), o);
        EXPECT_GT(f.rgba[(16 * 32 + 16) * 4], 100);  // drawn, white-ish and lit
    }
    EXPECT_THROW(loadTexture(folder.file("truncated.png")), Error);
    EXPECT_THROW(loadTexture(folder.file("missing.png")), Error);
}

TEST(BadTextures, OneTexelNonPowerOfTwoAndTheLargestSizeAreDrawnAndALargerOneRefused) {
    const Folder folder("facet_texture_sizes");
    struct Case {
        int width, height;
        bool drawn;
    };
    for (const Case c : {Case{1, 1, true}, Case{3, 7, true}, Case{1, kMaxTextureSize, true},
                         Case{kMaxTextureSize + 1, 1, false}}) {
        SCOPED_TRACE(std::to_string(c.width) + "x" + std::to_string(c.height));
        writeFile(folder.file("image.png"),
                  c.width > kMaxTextureSize ? widenedPng(solidPng(kMaxTextureSize, 1, 40, 200, 90))
                                            : solidPng(c.width, c.height, 40, 200, 90));
        LoadReport report;
        auto mesh =
            std::make_shared<Mesh>(loadMesh(writeTexturedObj(folder, "image.png"), &report));
        ASSERT_EQ(bool(anyTexture(*mesh)), c.drawn);
        if (!c.drawn) {
            EXPECT_TRUE(anyWarningNames(report, std::to_string(kMaxTextureSize)));
            continue;
        }
        // A constant image under full white light: the lit color times (40, 200, 90)/255.
        RenderOptions o;
        o.width = o.height = 32;
        o.shading = Shading::flat;
        for (Material& m : mesh->materials) {
            m.ambient = m.diffuse = {0, 0, 0, 1};
            m.emission = {1, 1, 1, 1};
        }
        const Frame f = Renderer().render(testing::headOnScene(mesh, 2.5f), o);
        const std::uint8_t* p = &f.rgba[(16 * 32 + 16) * 4];
        EXPECT_EQ(int(p[0]), 40);
        EXPECT_EQ(int(p[1]), 200);
        EXPECT_EQ(int(p[2]), 90);
    }
}

// The largest texture a side may have, both sides at once: 16384² texels (1 GiB, and its
// mipmaps), decoded and drawn.
TEST(BadTextures, TheLargestSquareTextureIsDrawn) {
    const Folder folder("facet_texture_largest");
    writeFile(folder.file("large.png"), solidPng(kMaxTextureSize, kMaxTextureSize, 10, 20, 30));
    const std::shared_ptr<Texture> texture = loadTexture(folder.file("large.png"));
    ASSERT_EQ(texture->width(), kMaxTextureSize);
    ASSERT_EQ(texture->levels.size(), 15u);  // 16384 … 1
    EXPECT_EQ(int(texture->levels.back().rgba[1]), 20);
}

}  // namespace
}  // namespace facet

namespace facet {
namespace {

// A PLY's texture coordinates under each of their three spellings, with the image its
// `comment TextureFile` names beside it: drawn as that image (here a single color).
TEST(PlyTextures, CoordinatesUnderEachNameAndTheCommentsImageAreRead) {
    const Folder folder("facet_ply_textures");
    writeFile(folder.file("image.png"), solidPng(2, 2, 30, 160, 220));
    for (const auto& [u, v] : {std::pair{"u", "v"}, {"s", "t"}, {"texture_u", "texture_v"}}) {
        SCOPED_TRACE(u);
        writeFile(folder.file("square.ply"),
                  std::string("ply\nformat ascii 1.0\ncomment TextureFile image.png\n"
                              "element vertex 4\nproperty float x\nproperty float y\n"
                              "property float z\nproperty float ") +
                      u + "\nproperty float " + v +
                      "\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
                      "-1 -1 0 0 0\n1 -1 0 1 0\n1 1 0 1 1\n-1 1 0 0.25 0.75\n3 0 1 2\n3 0 2 3\n");
        LoadReport report;
        auto mesh = std::make_shared<Mesh>(loadMesh(folder.file("square.ply"), &report));
        ASSERT_EQ(mesh->uvs.size(), 4u);
        EXPECT_EQ(mesh->uvs[3], glm::vec2(0.25f, 0.75f));
        ASSERT_TRUE(anyTexture(*mesh));
        for (Material& m : mesh->materials) {
            m.ambient = m.diffuse = {0, 0, 0, 1};
            m.emission = {1, 1, 1, 1};
        }
        prepareNormals(*mesh, {});
        EXPECT_EQ(mesh->uvs.size(), mesh->positions.size());
        RenderOptions o;
        o.width = o.height = 32;
        o.shading = Shading::gouraud;
        const Frame f = Renderer().render(testing::headOnScene(mesh, 2.5f), o);
        const std::uint8_t* p = &f.rgba[(16 * 32 + 16) * 4];
        EXPECT_EQ(int(p[0]), 30);
        EXPECT_EQ(int(p[1]), 160);
        EXPECT_EQ(int(p[2]), 220);
        o.textures = false;  // --no-textures: the material alone, white
        const Frame plain = Renderer().render(testing::headOnScene(mesh, 2.5f), o);
        EXPECT_EQ(int(plain.rgba[(16 * 32 + 16) * 4]), 255);
    }
}

}  // namespace
}  // namespace facet

namespace facet {
namespace {

// Normals smoothed within an angle across texture seams: a sphere whose every corner has texture
// coordinates of its own (as Wuson.ply, written unindexed) gets the normals it gets without them.
TEST(TextureSeams, SmoothingWithinAnAngleJoinsFacesAcrossTheirCoordinates) {
    const Mesh sphere = makeSphere(2);
    Mesh plain, seamed;
    for (const glm::uvec3& t : sphere.triangles)
        for (int k = 0; k < 3; ++k) {
            plain.positions.push_back(sphere.positions[t[k]]);
            seamed.uvs.emplace_back(float(plain.positions.size()), 0.0f);  // each its own
        }
    for (std::uint32_t i = 0; i < plain.positions.size(); i += 3)
        plain.triangles.push_back({i, i + 1, i + 2});
    plain.triangleMaterials.assign(plain.triangles.size(), 0);
    plain.materials = {Material{}};
    seamed.positions = plain.positions;
    seamed.triangles = plain.triangles;
    seamed.triangleMaterials = plain.triangleMaterials;
    seamed.materials = plain.materials;
    for (const float angle : {40.0f, 180.0f}) {
        Mesh a = plain, b = seamed;
        prepareNormals(a, {true, angle});
        prepareNormals(b, {true, angle});
        ASSERT_EQ(b.uvs.size(), b.positions.size());
        // Corner by corner, the same normal (the sphere's, within its facets' spread).
        for (std::size_t t = 0; t < a.triangles.size(); ++t)
            for (int k = 0; k < 3; ++k) {
                const glm::vec3 na = a.normals[a.triangles[t][k]],
                                nb = b.normals[b.triangles[t][k]];
                ASSERT_LT(glm::length(na - nb), 1e-6f) << "angle " << angle;
                ASSERT_GT(glm::dot(nb, glm::normalize(b.positions[b.triangles[t][k]])), 0.99f);
            }
        // and each corner keeps its own coordinates
        for (std::size_t t = 0; t < b.triangles.size(); ++t)
            EXPECT_EQ(b.uvs[b.triangles[t][0]].x, float(3 * t + 1));
    }
}

}  // namespace
}  // namespace facet

namespace facet {
namespace {

// A texture's alpha as its material's alpha mode takes it, over a red square behind: its left
// half's texels are blue at alpha 100/255, its right half's green and opaque. BLEND mixes the
// blue over the red by that alpha; OPAQUE ignores it (blue); MASK (cutoff 0.5) leaves out what
// is below the cutoff (red shows) and draws the rest opaque.
TEST(TextureAlpha, EachAlphaModeTakesTheTexelsAlphaAsGltfSays) {
    std::vector<std::uint8_t> rgba;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x)
            rgba.insert(rgba.end(), x == 0 ? std::initializer_list<std::uint8_t>{0, 0, 255, 100}
                                           : std::initializer_list<std::uint8_t>{0, 255, 0, 255});
    const auto texture = makeTexture("halves", 2, 2, rgba);
    EXPECT_FALSE(texture->opaque);
    auto red = std::make_shared<Mesh>(*texturedSquare(nullptr, 1));
    red->materials[0].emission = {1, 0, 0, 1};
    for (glm::vec3& p : red->positions) p.z = -0.5f;
    struct Case {
        AlphaMode mode;
        glm::vec3 left;  // expected, 0–255
    };
    const float a = 100.0f / 255.0f;
    for (const Case c :
         {Case{AlphaMode::blend, {255 * (1 - a), 0, 255 * a}}, Case{AlphaMode::opaque, {0, 0, 255}},
          Case{AlphaMode::mask, {255, 0, 0}}}) {
        SCOPED_TRACE(int(c.mode));
        auto front = texturedSquare(texture, 1);
        front->materials[0].alphaMode = c.mode;
        Scene s = testing::headOnScene(front, 2.5f);
        s.instances.push_back({red, glm::mat4(1.0f), std::nullopt});
        RenderOptions o;
        o.width = o.height = 40;
        o.shading = Shading::flat;
        o.textureFilter = TextureFilter::nearest;
        const Frame f = Renderer().render(s, o);
        const std::uint8_t* left = &f.rgba[(20 * 40 + 12) * 4];
        const std::uint8_t* right = &f.rgba[(20 * 40 + 28) * 4];
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(left[k], c.left[k], 1.0) << "channel " << k;
        EXPECT_EQ(int(right[0]), 0);
        EXPECT_EQ(int(right[1]), 255);
        EXPECT_EQ(int(right[2]), 0);
    }
}

}  // namespace
}  // namespace facet

namespace facet {
namespace {

// glTF's KHR_texture_transform, baked into the coordinates: TextureTransformTest's "Rotation"
// and "All" squares (read from the file by hand: each a unit square at its node's translation,
// (−1.1, −0.55) and (1.1, −0.55), raw TEXCOORD_0 (1, 1) at its lower-right corner; rotation
// 0.3927, and offset (−0.2, −0.1), rotation 0.3, scale 1.5). In glTF's coordinates the
// transform is uv' = offset + R·(scale·uv) with R = [[cos, sin], [−sin, cos]], the sense in
// which the sample's arrows point at its green marks (looked at); facet's t is 1 − v.
TEST(GltfTextures, TextureTransformsAreAppliedAsTheSampleModelShows) {
    const Mesh m =
        loadMesh(std::string(ASSIMP_MODELS) + "/glTF2/textureTransform/TextureTransformTest.gltf");
    auto expected = [](glm::vec2 uv, glm::vec2 offset, float rotation, float scale) {
        const float c = std::cos(rotation), s = std::sin(rotation);
        uv *= scale;
        const glm::vec2 g = offset + glm::vec2(c * uv.x + s * uv.y, -s * uv.x + c * uv.y);
        return glm::vec2(g.x, 1.0f - g.y);
    };
    struct Corner {
        glm::vec3 position;
        glm::vec2 uv;
    };
    for (const Corner c :
         {Corner{{-0.6f, -1.05f, 0}, expected({1, 1}, {0, 0}, 0.39269908f, 1.0f)},
          Corner{{1.6f, -1.05f, 0}, expected({1, 1}, {-0.2f, -0.1f}, 0.3f, 1.5f)}}) {
        bool found = false;
        for (std::size_t v = 0; v < m.positions.size(); ++v)
            if (glm::length(m.positions[v] - c.position) < 1e-4f) {
                found = true;
                EXPECT_NEAR(m.uvs[v].x, c.uv.x, 1e-4f);
                EXPECT_NEAR(m.uvs[v].y, c.uv.y, 1e-4f);
            }
        EXPECT_TRUE(found) << c.position.x;
    }
}

}  // namespace
}  // namespace facet

namespace facet {
namespace {

using testing::base64;

// A PNG of width × 1 texels, each given.
std::string rowPng(const std::vector<std::array<std::uint8_t, 3>>& texels) {
    Frame frame;
    frame.width = int(texels.size()), frame.height = 1;
    for (const auto& t : texels) frame.rgba.insert(frame.rgba.end(), {t[0], t[1], t[2], 255});
    const std::vector<std::uint8_t> png = encodePng(frame, false, 1);
    return std::string(png.begin(), png.end());
}

// glTF's emissiveTexture: a square whose emissive factor (1, 0.5, 0) is multiplied by its
// emissive image (white on the left, black on the right) and added to the rest of the lit
// color, which its base color image (50% gray) multiplies. Black metal (base color factor 0,
// metallic 1: no diffuse, no specular) lights to its emission alone: the left half shows the
// emission whole, undimmed by the base image (GL_MODULATE would halve it), the right half black.
TEST(GltfTextures, EmissiveImagesMultiplyTheEmissionAndAreAddedToTheRest) {
    const Folder folder("facet_emissive");
    std::string geometry;
    auto put = [&](const auto& values) {
        geometry.append(reinterpret_cast<const char*>(values.data()),
                        values.size() * sizeof(values[0]));
    };
    put(std::array<float, 12>{-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0});
    put(std::array<float, 8>{0, 1, 1, 1, 1, 0, 0, 0});  // (glTF's v down: the image upright)
    put(std::array<std::uint16_t, 6>{0, 1, 2, 0, 2, 3});
    const std::string json =
        R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2,
                              "material": 0}]}],
  "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1], "metallicFactor": 1,
                                          "baseColorTexture": {"index": 0}},
                 "emissiveFactor": [1, 0.5, 0], "emissiveTexture": {"index": 1}}],
  "textures": [{"source": 0}, {"source": 1}],
  "images": [{"uri": "data:image/png;base64,)" +
        base64(rowPng({{128, 128, 128}, {128, 128, 128}})) + R"("},
             {"uri": "data:image/png;base64,)" +
        base64(rowPng({{255, 255, 255}, {0, 0, 0}})) + R"("}],
  "buffers": [{"byteLength": )" +
        std::to_string(geometry.size()) + R"(, "uri": "data:application/octet-stream;base64,)" +
        base64(geometry) + R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                  {"buffer": 0, "byteOffset": 48, "byteLength": 32},
                  {"buffer": 0, "byteOffset": 80, "byteLength": 12}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                 "min": [-1, -1, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
                {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}]})";
    writeFile(folder.file("emissive.gltf"), json);
    LoadReport report;
    auto mesh = std::make_shared<Mesh>(loadMesh(folder.file("emissive.gltf"), &report));
    EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
    ASSERT_TRUE(anyTexture(*mesh));
    bool emissive = false;
    for (const Material& m : mesh->materials) emissive |= bool(m.emissionTexture);
    ASSERT_TRUE(emissive);
    prepareNormals(*mesh, {});
    for (const Shading shading : {Shading::flat, Shading::gouraud, Shading::phong}) {
        SCOPED_TRACE(int(shading));
        RenderOptions o;
        o.width = o.height = 40;
        o.shading = shading;
        o.textureFilter = TextureFilter::nearest;
        const Frame f = Renderer().render(testing::headOnScene(mesh, 2.5f), o);
        const std::uint8_t* left = &f.rgba[(20 * 40 + 12) * 4];
        const std::uint8_t* right = &f.rgba[(20 * 40 + 28) * 4];
        EXPECT_EQ(int(left[0]), 255);
        EXPECT_EQ(int(left[1]), 128);
        EXPECT_EQ(int(left[2]), 0);
        EXPECT_EQ(int(right[0]) + int(right[1]) + int(right[2]), 0);
    }
}

}  // namespace
}  // namespace facet
