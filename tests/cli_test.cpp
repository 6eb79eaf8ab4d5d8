// The CLI as a user drives it: outputs, reports, the chart's answer key, large images in bands.
#include <gtest/gtest.h>

#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <spng.h>
#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct Result {
    int exitCode;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

Result facet(const std::string& arguments) {
    const fs::path dir = fs::temp_directory_path();
    const fs::path out = dir / ("facet_cli_out_" + std::to_string(::getpid()));
    const fs::path err = dir / ("facet_cli_err_" + std::to_string(::getpid()));
    const std::string command = "timeout 120 " + std::string(FACET_CLI) + " " + arguments + " >" +
                                out.string() + " 2>" + err.string();
    const int status = std::system(command.c_str());
    Result r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
    fs::remove(out);
    fs::remove(err);
    return r;
}

const std::string kBunny = std::string(FACET_SOURCE_DIR) + "/data/bunny.ply";

// PNG: 8-byte signature, then the IHDR chunk: length, "IHDR", width, height (big-endian), bit
// depth, color type (2 RGB, 6 RGBA).
struct PngHeader {
    bool valid;
    std::uint32_t width, height;
    int colorType;
};
PngHeader pngHeader(const std::string& bytes) {
    if (bytes.size() < 33 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 ||
        bytes.compare(12, 4, "IHDR") != 0)
        return {false, 0, 0, 0};
    auto be32 = [&](std::size_t at) {
        return std::uint32_t((unsigned char)bytes[at]) << 24 |
               std::uint32_t((unsigned char)bytes[at + 1]) << 16 |
               std::uint32_t((unsigned char)bytes[at + 2]) << 8 |
               std::uint32_t((unsigned char)bytes[at + 3]);
    };
    return {true, be32(16), be32(20), (unsigned char)bytes[25]};
}

TEST(Cli, RendersPngToStandardOutput) {
    const Result r = facet("render '" + kBunny + "' -o - --size 320x200");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const PngHeader h = pngHeader(r.out);
    ASSERT_TRUE(h.valid);
    EXPECT_EQ(h.width, 320u);
    EXPECT_EQ(h.height, 200u);
    EXPECT_EQ(h.colorType, 2);  // opaque background: RGB
}

TEST(Cli, TransparentBackgroundGivesRgba) {
    const Result r = facet("render '" + kBunny + "' -o - --size 64x64 --background 0,0,0,0");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(pngHeader(r.out).colorType, 6);
}

TEST(Cli, StatsLine) {
    const fs::path png = fs::temp_directory_path() / "facet_cli_stats.png";
    const Result r =
        facet("render '" + kBunny + "' -o " + png.string() + " --repeat 3 --stats --threads 2");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const nlohmann::json stats = nlohmann::json::parse(r.err);
    for (const char* key :
         {"load_ms", "prepare_ms", "render_ms_median", "render_ms_mean", "write_ms"})
        EXPECT_GE(stats.at(key).get<double>(), 0.0) << key;
    EXPECT_EQ(stats.at("triangles").get<int>(), 3674);  // the bunny's face count (its PLY header)
    const int cores = int(std::thread::hardware_concurrency());
    EXPECT_EQ(stats.at("threads").get<int>(), std::min(2, cores));
    EXPECT_EQ(stats.at("frames").get<int>(), 3);
    EXPECT_TRUE(fs::exists(png));
    fs::remove(png);
    // More threads than cores are not started, and the line says how many ran.
    const Result many = facet("render '" + kBunny + "' -o - --size 32x32 --stats --threads 64");
    EXPECT_LE(nlohmann::json::parse(many.err).at("threads").get<int>(), cores);
}

TEST(Cli, Info) {
    const Result r = facet("info '" + kBunny + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("triangles:  3674"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("vertices:   1839"), std::string::npos) << r.out;  // "element vertex 1839"
    EXPECT_NE(r.out.find("format:     ply"), std::string::npos) << r.out;
    // A closed surface of genus 0: every edge has two faces, so E = 3F/2 = 5511, and Euler's
    // V − E + F = 1839 − 5511 + 3674 = 2 agrees.
    EXPECT_NE(r.out.find("edges:      5511 (0 borders"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("1 connected piece, 1 closed"), std::string::npos) << r.out;
}

TEST(Cli, InfoTellsTheTexturesColorsAndCoordinatesAFileHas) {
    const std::string models = ASSIMP_MODELS;
    auto info = [&](const std::string& path) {
        const Result r = facet("info '" + path + "'");
        EXPECT_EQ(r.exitCode, 0) << path << r.err;
        return r.out;
    };
    const std::string bunny = info(kBunny);
    EXPECT_NE(bunny.find("colors:     none"), std::string::npos) << bunny;
    EXPECT_NE(bunny.find("texturing:  no texture coordinates, 0 images"), std::string::npos)
        << bunny;
    // glTF: the image beside the file, or inside the GLB
    const std::string gltf = info(models + "/glTF2/BoxTextured-glTF/BoxTextured.gltf");
    EXPECT_NE(gltf.find("texturing:  texture coordinates, 1 image"), std::string::npos) << gltf;
    EXPECT_NE(gltf.find("CesiumLogoFlat.png: found beside the model"), std::string::npos) << gltf;
    const std::string glb = info(models + "/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb");
    EXPECT_NE(glb.find("embedded in the file"), std::string::npos) << glb;
    // OBJ: each map_Kd once, Windows paths found; a missing one said so
    const std::string spider = info(models + "/OBJ/spider.obj");
    EXPECT_NE(spider.find("5 images"), std::string::npos) << spider;
    EXPECT_NE(spider.find(".\\SpiderTex.jpg: found beside the model"), std::string::npos) << spider;
    const std::string dir =
        (fs::temp_directory_path() / ("facet_cli_info_" + std::to_string(::getpid()))).string();
    fs::create_directories(dir);
    std::ofstream(dir + "/t.mtl") << "newmtl m\nKd 1 1 1\nmap_Kd missing.png\n";
    std::ofstream(dir + "/t.obj") << "mtllib t.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 "
                                     "0\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3\n";
    const std::string obj = info(dir + "/t.obj");
    EXPECT_NE(obj.find("missing.png: not found beside the model"), std::string::npos) << obj;
    EXPECT_NE(obj.find("texturing:  texture coordinates"), std::string::npos) << obj;
    // PLY: s, t coordinates; vertex colors
    const std::string ply = info(models + "/PLY/cube_uv.ply");
    EXPECT_NE(ply.find("texturing:  texture coordinates"), std::string::npos) << ply;
    const std::string colored = info(models + "/PLY/float-color.ply");
    EXPECT_NE(colored.find("colors:     a color at each vertex"), std::string::npos) << colored;
    fs::remove_all(dir);
}

TEST(Cli, MaterialsList) {
    const Result r = facet("materials --list");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::size_t lines = 0;
    for (char c : r.out) lines += c == '\n';
    EXPECT_EQ(lines, 1u + 21u);  // header + the 21 rows of data/materials.csv
    EXPECT_NE(r.out.find("polished_silver  6"), std::string::npos) << r.out;
}

TEST(Cli, QuizPrintsTheAnswerKeyInTheDemoOrder) {
    const fs::path png = fs::temp_directory_path() / "facet_cli_quiz.png";
    const Result r = facet("materials --quiz -o " + png.string() + " --size 500x216");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // The lecture's demo: 1 bronze, 2 black plastic, 3 brass, 4 pewter, 5 silver, 6 polished
    // silver, 7 gold, 8 chrome, 9 copper, 10 slate.
    EXPECT_EQ(r.out,
              "1 bronze\n2 black plastic\n3 brass\n4 pewter\n5 silver\n6 polished silver\n7 "
              "gold\n8 chrome\n"
              "9 copper\n10 slate\n");
    const PngHeader h = pngHeader(slurp(png));
    EXPECT_TRUE(h.valid);
    EXPECT_EQ(h.width, 500u);
    fs::remove(png);
}

TEST(Cli, ChartLabelsAreDrawn) {
    // The labelled chart and the quiz differ only by the names under the spheres.
    const Result labelled = facet("materials -o - --size 500x216");
    const Result quiz = facet("materials --quiz -o - --size 500x216");
    ASSERT_EQ(labelled.exitCode, 0);
    ASSERT_EQ(quiz.exitCode, 0);
    EXPECT_NE(labelled.out, quiz.out);
    EXPECT_NE(quiz.err.find("10 slate"),
              std::string::npos);  // key on stderr when the PNG is on stdout
}

TEST(Cli, VersionAndHelp) {
    const Result v = facet("--version");
    EXPECT_EQ(v.exitCode, 0);
    EXPECT_NE(v.out.find("facet "), std::string::npos);
    for (const char* command : {"render", "info", "materials"}) {
        const Result h = facet(std::string(command) + " --help");
        EXPECT_EQ(h.exitCode, 0) << command;
        EXPECT_NE(h.out.find("Usage"), std::string::npos) << command;
    }
}

TEST(Cli, LineDrawingAsSvg) {
    const fs::path svg =
        fs::temp_directory_path() / ("facet_cli_" + std::to_string(::getpid()) + ".svg");
    const Result r =
        facet("render '" + kBunny + "' -o '" + svg.string() +
              "' --mode outline --hidden dashed --line-width 1.5 --line-color 0.2,0.3,0.9");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string text = slurp(svg);
    fs::remove(svg);
    EXPECT_EQ(text.rfind("<?xml", 0), 0u);
    EXPECT_NE(text.find("<polyline"), std::string::npos);
    EXPECT_NE(text.find("stroke-width=\"1.50\""), std::string::npos);
    EXPECT_NE(text.find("stroke=\"#334ce6\""), std::string::npos);  // 0.2, 0.3, 0.9 of 255
    EXPECT_NE(text.find("stroke-dasharray"), std::string::npos);
    EXPECT_NE(text.find("fill=\"#ffffff\""), std::string::npos);  // drawings default to white
}

TEST(Cli, FlatModelSeenEdgeOnIsViewedFromAboveOrSaysWhyItIsBlank) {
    // concave_polygon.obj lies in the y = 0 plane: the default view, from the horizon, saw it
    // exactly edge-on and wrote a blank image with exit 0 and no word. Not asked for a view,
    // facet now looks from 30° above; asked for that very view, it says why the image is empty.
    const std::string flat = std::string(ASSIMP_MODELS) + "/OBJ/concave_polygon.obj";
    const Result shown = facet("render '" + flat + "' -o - --size 64x48");
    EXPECT_EQ(shown.exitCode, 0);
    EXPECT_EQ(shown.err.find("the image is empty"), std::string::npos) << shown.err;
    const Result edgeOn = facet("render '" + flat + "' -o - --size 64x48 --elevation 0");
    EXPECT_EQ(edgeOn.exitCode, 0);
    EXPECT_NE(edgeOn.err.find("the image is empty: the model covers no pixel"), std::string::npos)
        << edgeOn.err;
    EXPECT_NE(shown.out, edgeOn.out);
    // Drawn in the background's own color, it says that instead.
    const Result black =
        facet("render '" + kBunny +
              "' -o - --size 64x48 --kd 0,0,0 --ka 0,0,0 --ks 0,0,0 --ambient 0,0,0");
    EXPECT_NE(black.err.find("drawn in the background's color"), std::string::npos) << black.err;
    // And quiet is quiet.
    EXPECT_TRUE(facet("render '" + flat + "' -o - --size 64x48 --elevation 0 -q").err.empty());
}

TEST(Cli, EdgesOverShadingDarkenThePicture) {
    // The same phong image with and without feature edges: the edges add dark pixels.
    auto darkPixels = [](const std::string& extra) {
        const Result r = facet("render '" + kBunny + "' -o - --size 320x240 --mode phong " +
                               "--png-level 0 --background 1,1,1" + extra);
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return r.out;
    };
    const std::string plain = darkPixels(""), edged = darkPixels(" --edges feature");
    EXPECT_TRUE(pngHeader(plain).valid && pngHeader(edged).valid);
    EXPECT_NE(plain, edged);
}

}  // namespace

namespace {

// RGBA8 pixels of a PNG (empty if it does not decode).
std::vector<std::uint8_t> decodePng(const std::string& bytes) {
    std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)> ctx(spng_ctx_new(0), spng_ctx_free);
    std::size_t size = 0;
    if (spng_set_png_buffer(ctx.get(), bytes.data(), bytes.size()) != 0 ||
        spng_decoded_image_size(ctx.get(), SPNG_FMT_RGBA8, &size) != 0)
        return {};
    std::vector<std::uint8_t> pixels(size);
    if (spng_decode_image(ctx.get(), pixels.data(), size, SPNG_FMT_RGBA8, 0) != 0) return {};
    return pixels;
}

// The peak resident memory (kB) of facet run with these arguments, and its exit code.
std::pair<long, int> peakMemory(std::vector<std::string> arguments) {
    arguments.insert(arguments.begin(), FACET_CLI);
    std::vector<char*> argv;
    for (std::string& a : arguments) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    if (posix_spawn(&pid, FACET_CLI, nullptr, nullptr, argv.data(), environ) != 0) return {0, -1};
    int status = 0;
    struct rusage usage {};
    ::wait4(pid, &status, 0, &usage);
    return {usage.ru_maxrss, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

}  // namespace

TEST(Cli, AnImageDrawnInBandsIsTheImageDrawnWhole) {
    // --band-rows as a small image's bands: each band streamed into the PNG as it is drawn.
    // Truth: the image drawn as one frame; a band's projection may round a corner otherwise
    // (bands_test), by at most one step of a channel.
    for (const std::string mode : {"phong", "hidden-line"}) {
        const std::string args = "render '" + kBunny + "' -o - --size 301x207 --mode " + mode;
        const Result whole = facet(args);
        const Result banded = facet(args + " --band-rows 19");
        ASSERT_EQ(banded.exitCode, 0) << banded.err;
        const std::vector<std::uint8_t> a = decodePng(whole.out), b = decodePng(banded.out);
        ASSERT_EQ(a.size(), std::size_t(301) * 207 * 4);
        ASSERT_EQ(b.size(), a.size());
        int most = 0;
        for (std::size_t i = 0; i < a.size(); ++i) most = std::max(most, std::abs(a[i] - b[i]));
        EXPECT_LE(most, 1) << mode;
    }
}

TEST(Cli, AMultisampledImageDrawnInBandsIsTheImageDrawnWhole) {
    // --samples 4 in bands: the samples are the band's, and the image is the same.
    const std::string args = "render '" + kBunny + "' -o - --size 301x207 --samples 4";
    const Result whole = facet(args);
    const Result banded = facet(args + " --band-rows 19");
    ASSERT_EQ(whole.exitCode, 0) << whole.err;
    ASSERT_EQ(banded.exitCode, 0) << banded.err;
    const std::vector<std::uint8_t> a = decodePng(whole.out), b = decodePng(banded.out);
    ASSERT_EQ(b.size(), a.size());
    int most = 0;
    for (std::size_t i = 0; i < a.size(); ++i) most = std::max(most, std::abs(a[i] - b[i]));
    EXPECT_LE(most, 1);
    EXPECT_NE(a, decodePng(facet("render '" + kBunny + "' -o - --size 301x207").out));
}

#if !defined(__SANITIZE_ADDRESS__)  // the sanitizers' own memory would be measured
TEST(Cli, ALargeImageNeedsTheMemoryOfABand) {
    // 16384×2048 outline: drawn whole it would hold 33.5 M pixels × 16 bytes (color, depth,
    // item buffer) = 537 MB; in bands of 16.8 M pixels (1,024 rows) half that, and no image
    // is kept whole. Measured: 281 MB peak (the whole frame, --band-rows 2048: 542 MB).
    const std::string out =
        (fs::temp_directory_path() / ("facet_cli_large_" + std::to_string(::getpid()) + ".png"))
            .string();
    const auto [kilobytes, exitCode] = peakMemory(
        {"render", kBunny, "-o", out, "--size", "16384x2048", "--mode", "outline", "-q"});
    EXPECT_EQ(exitCode, 0);
    EXPECT_LT(kilobytes, 400 * 1024);
    EXPECT_EQ(pngHeader(slurp(out)).height, 2048u);
    fs::remove(out);
}
#endif

namespace {

const std::string kCubeUv = std::string(ASSIMP_MODELS) + "/PLY/cube_uv.ply";
const std::string kLogo = std::string(ASSIMP_MODELS) + "/glTF2/BoxTextured-glTF/CesiumLogoFlat.png";

// --texture maps an image by a PLY's s,t (the cube's faces take the logo's colors: its blue sky
// and green hills, none of which the cube's gray material has); --no-textures and a filter of
// each name render; the three filters differ where the image is minified.
TEST(Cli, TextureFlagsMapAnImageByTheModelsCoordinates) {
    const std::string view = " -o - --size 96x96 --azimuth 30 --elevation 20";
    const Result plain = facet("render '" + kCubeUv + "'" + view);
    const Result textured = facet("render '" + kCubeUv + "' --texture '" + kLogo + "'" + view);
    const Result off =
        facet("render '" + kCubeUv + "' --texture '" + kLogo + "' --no-textures" + view);
    ASSERT_EQ(textured.exitCode, 0) << textured.err;
    EXPECT_TRUE(textured.err.empty()) << textured.err;
    const std::vector<std::uint8_t> a = decodePng(plain.out), b = decodePng(textured.out);
    ASSERT_FALSE(a.empty());
    ASSERT_EQ(a.size(), b.size());
    std::size_t colored = 0;  // pixels far from gray: the logo's
    for (std::size_t i = 0; i < b.size(); i += 4)
        colored +=
            std::abs(int(b[i + 2]) - int(b[i])) > 40 || std::abs(int(b[i + 1]) - int(b[i])) > 40;
    EXPECT_GT(colored, 500u);          // (979 of the 9216)
    EXPECT_EQ(decodePng(off.out), a);  // the image given, and turned off
    std::vector<std::vector<std::uint8_t>> filtered;
    for (const char* filter : {"nearest", "linear", "trilinear"}) {
        const Result r = facet("render '" + kCubeUv + "' --texture '" + kLogo +
                               "' --texture-filter " + filter + " -o - --size 48x48");
        ASSERT_EQ(r.exitCode, 0) << filter << ": " << r.err;
        filtered.push_back(decodePng(r.out));
    }
    EXPECT_NE(filtered[0], filtered[1]);
    EXPECT_NE(filtered[1], filtered[2]);  // (at 48x48 the 211x211 logo is minified)
}

// A model whose material names an image that is not there renders, with one warning naming it.
TEST(Cli, AMissingTextureIsAWarningAndTheModelIsDrawn) {
    const fs::path dir =
        fs::temp_directory_path() / ("facet_cli_tex_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "a.mtl") << "newmtl paper\nKd 1 1 1\nmap_Kd gone.png\n";
    std::ofstream(dir / "a.obj") << "mtllib a.mtl\nv -1 -1 0\nv 1 -1 0\nv 0 1 0\nvt 0 0\nvt 1 0\n"
                                    "vt 0 1\nusemtl paper\nf 1/1 2/2 3/3\n";
    const Result r = facet("render '" + (dir / "a.obj").string() + "' -o - --size 32x32");
    fs::remove_all(dir);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_FALSE(decodePng(r.out).empty());
    EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("gone.png: no such file; drawn untextured"), std::string::npos) << r.err;
}

// A .npy file's values (after its header: magic, version, header length, the header).
template <class T>
std::vector<T> npyValues(const std::string& bytes) {
    const std::size_t header = 10 + (unsigned char)bytes[8] + 256 * (unsigned char)bytes[9];
    std::vector<T> values((bytes.size() - header) / sizeof(T));
    std::memcpy(values.data(), bytes.data() + header, values.size() * sizeof(T));
    return values;
}

// --depth-out, --normals-out, --ids-out: the .exr files hold what the .npy files hold (read
// back by OpenEXR's own reader), each file in NumPy's layout; a bad name is refused before
// anything is drawn, and a failed run leaves none of them behind.
TEST(Cli, SurfaceBuffersAsNpyAndExr) {
    const fs::path dir =
        fs::temp_directory_path() / ("facet_cli_aov_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string args = "render '" + kBunny + "' --size 64x48 --mode phong --samples 4 -o '" +
                             (dir / "bunny.png").string() + "'";
    const Result npy =
        facet(args + " --depth-out '" + (dir / "d.npy").string() + "' --normals-out '" +
              (dir / "n.npy").string() + "' --ids-out '" + (dir / "i.npy").string() + "'");
    ASSERT_EQ(npy.exitCode, 0) << npy.err;
    const Result exr = facet(args + " --depth-out '" + (dir / "d.exr").string() +
                             "' --normals-out '" + (dir / "n.exr").string() + "'");
    ASSERT_EQ(exr.exitCode, 0) << exr.err;

    const std::string depthNpy = slurp(dir / "d.npy");
    EXPECT_EQ(depthNpy.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
    EXPECT_NE(depthNpy.find("'descr': '<f4', 'fortran_order': False, 'shape': (48, 64), }"),
              std::string::npos);
    EXPECT_EQ((10 + depthNpy.find('\n') - 9) % 64, 0u);  // the header padded to 64 bytes
    EXPECT_NE(slurp(dir / "i.npy")
                  .find("'descr': '<i4', 'fortran_order': False, 'shape': (48, 64, 2), }"),
              std::string::npos);
    const std::vector<float> depth = npyValues<float>(depthNpy);
    const std::vector<float> normals = npyValues<float>(slurp(dir / "n.npy"));
    const std::vector<std::int32_t> ids = npyValues<std::int32_t>(slurp(dir / "i.npy"));
    ASSERT_EQ(depth.size(), 64u * 48);
    ASSERT_EQ(normals.size(), 3u * 64 * 48);
    ASSERT_EQ(ids.size(), 2u * 64 * 48);
    std::size_t drawn = 0;
    for (std::size_t i = 0; i < depth.size(); ++i) {
        drawn += ids[2 * i] == 0;
        EXPECT_EQ(ids[2 * i] == 0, depth[i] > 0) << i;
        EXPECT_EQ(ids[2 * i] == -1, ids[2 * i + 1] == -1) << i;
    }
    EXPECT_GT(drawn, 300u);

    Imf::InputFile depthExr((dir / "d.exr").c_str());
    const Imath::Box2i window = depthExr.header().dataWindow();
    ASSERT_EQ(window.max.x - window.min.x + 1, 64);
    ASSERT_EQ(window.max.y - window.min.y + 1, 48);
    std::vector<float> z(depth.size()), xyz(normals.size());
    Imf::FrameBuffer zBuffer;
    zBuffer.insert("Z", Imf::Slice(Imf::FLOAT, (char*)z.data(), sizeof(float), 64 * sizeof(float)));
    depthExr.setFrameBuffer(zBuffer);
    depthExr.readPixels(0, 47);
    EXPECT_EQ(z, depth);
    Imf::InputFile normalsExr((dir / "n.exr").c_str());
    Imf::FrameBuffer rgb;
    for (int c = 0; c < 3; ++c)
        rgb.insert(std::string(1, "RGB"[c]), Imf::Slice(Imf::FLOAT, (char*)(xyz.data() + c),
                                                        3 * sizeof(float), 3 * 64 * sizeof(float)));
    normalsExr.setFrameBuffer(rgb);
    normalsExr.readPixels(0, 47);
    EXPECT_EQ(xyz, normals);

    const Result wrong = facet(args + " --depth-out '" + (dir / "d.png").string() + "'");
    EXPECT_EQ(wrong.exitCode, 2);
    EXPECT_NE(
        wrong.err.find("--depth-out: '" + (dir / "d.png").string() + "': writes .npy or .exr"),
        std::string::npos)
        << wrong.err;
    fs::remove_all(dir);
    fs::create_directories(dir);
    const Result missing =
        facet("render /no/such.ply -o '" + (dir / "x.png").string() + "' --depth-out '" +
              (dir / "x.npy").string() + "' --ids-out '" + (dir / "x_ids.png").string() + "'");
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(fs::is_empty(dir)) << "a failed run left files behind";
    fs::remove_all(dir);
}

// A turntable's frames are the single renders at their azimuths, and a batch runs its good jobs
// among bad ones on two threads, each output the single render's bytes (here also under the
// sanitizers: the writer threads, the batch's workers and their shared mesh cache).
TEST(Cli, TurntableAndBatch) {
    const fs::path dir =
        fs::temp_directory_path() / ("facet_cli_batch_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const Result turn = facet("render '" + kBunny + "' --turntable 4 --size 48x36 -o '" +
                              (dir / "t" / "f_%d.png").string() + "'");
    ASSERT_EQ(turn.exitCode, 0) << turn.err;
    const Result single = facet("render '" + kBunny + "' --azimuth 90 --size 48x36 -o -");
    EXPECT_EQ(slurp(dir / "t" / "f_1.png"), single.out);

    std::ofstream jobs(dir / "jobs.jsonl");
    for (int k = 0; k < 6; ++k)
        jobs << "{\"model\": \"" << kBunny << "\", \"output\": \"" << (dir / "b" / "").string() << k
             << ".png\", \"size\": \"48x36\", \"azimuth\": " << 30 * k << "}\n";
    jobs << "{\"model\": \"/no/such.ply\", \"output\": \"" << (dir / "b" / "x.png").string()
         << "\"}\n";
    jobs << "{\"model\": \"" << kBunny << "\", \"output\": \"" << (dir / "b" / "y.png").string()
         << "\", \"samples\": 3}\n";
    jobs.close();
    const Result batch =
        facet("batch '" + (dir / "jobs.jsonl").string() + "' --jobs 2 --progress plain");
    EXPECT_EQ(batch.exitCode, 1) << batch.err;
    EXPECT_NE(batch.err.find("line 7: failed: /no/such.ply: no such file"), std::string::npos)
        << batch.err;
    EXPECT_NE(batch.err.find("line 8: failed: samples"), std::string::npos) << batch.err;
    EXPECT_NE(batch.err.find("2 of 8 jobs failed"), std::string::npos) << batch.err;
    EXPECT_EQ(slurp(dir / "b" / "3.png"),
              facet("render '" + kBunny + "' --azimuth 90 --size 48x36 -o -").out);
    EXPECT_FALSE(fs::exists(dir / "b" / "x.png"));
    EXPECT_FALSE(fs::exists(dir / "b" / "y.png"));
    fs::remove_all(dir);
}

}  // namespace
