// Bad input through the CLI as a user meets it: one clear message on stderr that names the file
// or flag, exit code 1 (2 for usage errors), no output file left behind, no crash, no hang.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "folder_test.hpp"

namespace {

namespace fs = std::filesystem;

struct Outcome {
    int exitCode = -1;
    std::string stderrText;
};

class BadInput : public facet::testing::FolderTest {
  protected:
    BadInput() : FolderTest("facet_bad_input_") {}
    std::string output() const { return (dir_ / "out.png").string(); }

    // facet with `arguments`; `prefix` goes before it (setpriv, to run as another user).
    Outcome run(const std::string& arguments, const std::string& facet = FACET_CLI,
                const std::string& prefix = "") {
        const std::string errPath = (dir_ / "stderr.txt").string();
        const std::string command =
            prefix + "timeout 60 " + facet + " " + arguments + " 2>" + errPath + " >/dev/null";
        const int status = std::system(command.c_str());
        Outcome o;
        o.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        std::ifstream err(errPath);
        std::stringstream text;
        text << err.rdbuf();
        o.stderrText = text.str();
        return o;
    }

    // Runs facet render on `model` and checks the failure is clean.
    void expectRenderFails(const std::string& model, const std::string& mentions, int code = 1,
                           const std::string& extra = "") {
        const Outcome o = run("render '" + model + "' -o '" + output() + "' " + extra);
        EXPECT_EQ(o.exitCode, code) << model << "\n" << o.stderrText;
        EXPECT_NE(o.stderrText.find("facet: error: "), std::string::npos) << o.stderrText;
        EXPECT_NE(o.stderrText.find(mentions), std::string::npos)
            << "message should mention '" << mentions << "': " << o.stderrText;
        // One message: a single error line.
        std::size_t lines = 0;
        for (char c : o.stderrText) lines += c == '\n';
        EXPECT_EQ(lines, 1u) << o.stderrText;
        EXPECT_FALSE(fs::exists(output())) << "an output file was left behind";
        for (const auto& entry : fs::directory_iterator(dir_))
            EXPECT_EQ(entry.path().filename().string().find(".out.png"), std::string::npos)
                << "a temporary file was left behind";
    }
};

const std::string kModels = ASSIMP_MODELS;

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

TEST_F(BadInput, MissingFile) {
    expectRenderFails((dir_ / "nope.obj").string(), "nope.obj: no such file");
}

TEST_F(BadInput, Directory) {
    expectRenderFails(dir_.string(), "is a directory");
}

TEST_F(BadInput, EmptyFile) {
    expectRenderFails(file("empty.ply", ""), "empty.ply: is empty");
}

TEST_F(BadInput, UnreadableFile) {
    // A file without read permission; root reads those, so as root a path through a regular
    // file, which nobody can open.
    std::string path;
    if (::geteuid() == 0) {
        path = file("plain.txt", "v 0 0 0\n") + "/secret.obj";
    } else {
        path = file("secret.obj", "v 0 0 0\n");
        fs::permissions(path, fs::perms::none);
    }
    expectRenderFails(path, "secret.obj");
}

TEST_F(BadInput, AssimpInvalidModels) {
    for (const char* name : {"empty.obj", "empty.off", "empty.ply", "empty.3ds", "empty.x",
                             "malformed.obj", "OutOfMemory.off", "empty.ase", "empty.smd",
                             "empty.lwo", "empty.md5mesh", "empty.raw", "emptyIrrMesh.xml"})
        expectRenderFails(kModels + "/invalid/" + name, name);
}

TEST_F(BadInput, RefusalsSayWhatIsWrongInFacetsWords) {
    // Assimp's words were its internals ("aiScene::mNumMeshes is 0", "A node of the scene-graph
    // is nullptr") or another reader's ("BLEND: BLENDER magic bytes are missing" for VRML).
    const std::pair<const char*, const char*> cases[] = {
        {"WRL/Wuson.wrl", "is VRML 97, a format facet cannot read"},
        {"M3D/WusonBlitz1.m3d", "is Model 3D, a format facet cannot read"},
        {"IRR/box.irr", "is UTF-16 text, which Assimp's readers cannot parse (save it as UTF-8)"},
        {"OpenGEX/light_issue1262.ogex", "has no triangles"},
        {"OpenGEX/camera.ogex", "has a broken scene graph"},
        {"TER/RealisticTerrain.ter", "ends in the middle of its data (truncated or corrupt)"},
        {"MDL/MDL (HL1)/man01.mdl", "is a Half-Life sequence file"},
        {"AMF/README", "is not a model file facet can read"},
        {"glTF2/wrongTypes/badArray.gltf", "is not valid glTF"},
        {"invalid/malformed.obj", "has a face that refers to a vertex it does not have"},
    };
    for (const auto& [name, says] : cases) {
        expectRenderFails(kModels + "/" + name, std::string(name) + ": " + says);
        for (const char* internal : {"aiScene", "nullptr", "BLEND:", "No suitable reader"})
            EXPECT_EQ(run("render '" + kModels + "/" + name + "' -o '" + output() + "'")
                          .stderrText.find(internal),
                      std::string::npos)
                << name;
    }
}

TEST_F(BadInput, OutOfMemoryOffFailsAtOnce) {
    // It declares 353,535,235,358 vertices in 309 bytes: refused from the header, not after
    // Assimp has tried to reserve them.
    expectRenderFails(kModels + "/invalid/OutOfMemory.off", "declares 353535235358 vertices");
}

TEST_F(BadInput, MissingMaterialStillRenders) {
    // malformed2.obj names a material its MTL lacks: the geometry is fine, GL's default is used.
    const Outcome o = run("render '" + kModels + "/invalid/malformed2.obj' -o '" + output() + "'");
    EXPECT_EQ(o.exitCode, 0) << o.stderrText;
    EXPECT_TRUE(fs::exists(output()));
}

TEST_F(BadInput, TruncatedBinaryStl) {
    std::ifstream in(kModels + "/STL/Spider_binary.stl", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 1000u);
    expectRenderFails(file("truncated.stl", bytes.substr(0, bytes.size() / 2)), "truncated.stl");
}

TEST_F(BadInput, TruncatedPly) {
    std::ifstream in(kModels + "/PLY/cube_binary.ply", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    expectRenderFails(file("truncated.ply", bytes.substr(0, bytes.size() - 40)), "truncated.ply");
}

TEST_F(BadInput, UnsupportedFormat) {
    expectRenderFails(file("notes.txt", "these are not the triangles you are looking for\n"),
                      "notes.txt");
    expectRenderFails(file("image.obj", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16)),
                      "image.obj");
}

TEST_F(BadInput, PointsAndLinesOnly) {
    expectRenderFails(kModels + "/OBJ/testpoints.obj", "no triangles");
    expectRenderFails(kModels + "/OBJ/testline.obj", "no triangles");
    expectRenderFails(kModels + "/PLY/points.ply", "no triangles");
}

TEST_F(BadInput, IndexOutOfRange) {
    expectRenderFails(file("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"), "range.obj");
    expectRenderFails(
        file(
            "range.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
            "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
        "range.ply");
}

TEST_F(BadInput, NonFiniteCoordinates) {
    // Every triangle broken: an error. Some broken: they are skipped with a warning, and the
    // image is written.
    expectRenderFails(file("nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "nan.obj");
    expectRenderFails(
        file(
            "inf.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
            "inf 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
        "inf.ply");
    const std::string some =
        file("some_nan.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
    const Outcome o = run("render '" + some + "' -o '" + output() + "'");
    EXPECT_EQ(o.exitCode, 0) << o.stderrText;
    EXPECT_NE(o.stderrText.find("skipped 1 triangles"), std::string::npos) << o.stderrText;
    EXPECT_TRUE(fs::exists(output()));
}

TEST_F(BadInput, ModelsTooLargeOrTooSmallForFloatAreDrawnRescaledWithAWarning) {
    // A triangle 8.5e38 units across, and one 1.4e-40 across (denormal coordinates): each once
    // a blank image ("covers no pixel"). Drawn rescaled to 2 units about its center, each is the
    // very image of the same triangle at unit size (the framing does not depend on the scale).
    auto triangle = [&](const std::string& name, const std::string& s) {
        return file(name,
                    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                    "property float y\nproperty float z\nelement face 1\n"
                    "property list uchar int vertex_indices\nend_header\n-" +
                        s + " -" + s + " 0\n" + s + " -" + s + " 0\n0 " + s + " 0\n3 0 1 2\n");
    };
    const std::string unit = (dir_ / "unit.png").string();
    ASSERT_EQ(
        run("render '" + triangle("unit.ply", "1") + "' -o '" + unit + "' --size 64x48").exitCode,
        0);
    for (const std::string scale : {"3e38", "1e-40", "1e-9", "1e20"}) {
        const Outcome o = run("render '" + triangle("scaled.ply", scale) + "' -o '" + output() +
                              "' --size 64x48");
        EXPECT_EQ(o.exitCode, 0) << o.stderrText;
        EXPECT_NE(o.stderrText.find("units across, beyond what facet's single-precision"),
                  std::string::npos)
            << scale << ": " << o.stderrText;
        EXPECT_EQ(o.stderrText.find("the image is empty"), std::string::npos) << o.stderrText;
        EXPECT_EQ(slurp(output()), slurp(unit)) << scale;
    }
    // Sizes float frames are left as they are, without a word.
    const Outcome plain =
        run("render '" + triangle("plain.ply", "1e5") + "' -o '" + output() + "' --size 64x48");
    EXPECT_TRUE(plain.stderrText.empty()) << plain.stderrText;
}

TEST_F(BadInput, AbsurdSizeFailsAtOnce) {
    const std::string model = std::string(FACET_SOURCE_DIR) + "/data/bunny.ply";
    expectRenderFails(model, "--size", 2, "--size 100000x100000");
    expectRenderFails(model, "--size", 2, "--size 0x10");
    expectRenderFails(model, "--size", 2, "--size banana");
}

TEST_F(BadInput, UsageErrors) {
    const std::string model = std::string(FACET_SOURCE_DIR) + "/data/bunny.ply";
    expectRenderFails(model, "--bogus", 2, "--bogus");
    expectRenderFails(model, "--mode", 2, "--mode cartoon");
    expectRenderFails(model, "unobtainium", 2, "--material unobtainium");
    expectRenderFails(model, "--eye", 2, "--eye 1,2");
    expectRenderFails(model, "--light-diffuse", 2, "--light-diffuse 1,0,0");
    expectRenderFails(model, "--kd", 2, "--kd 1,0");
    expectRenderFails(model, "--background", 2, "--background 2,0,0");
    expectRenderFails(model, "--threads", 2, "--threads 0");
    expectRenderFails(model, "--png-level", 2, "--png-level 10");
    expectRenderFails(model, "--line-width", 2, "--mode hidden-line --line-width 0");
    expectRenderFails(model, "--line-color", 2, "--mode outline --line-color 2,0,0");
    expectRenderFails(model, "--line-color", 2, "--mode outline --line-color 1,0");
    expectRenderFails(model, "--crease-angle", 2, "--mode outline --crease-angle 200");
    expectRenderFails(model, "--edges", 2, "--edges some");
    expectRenderFails(model, "--edges", 2, "--mode outline --edges all");
    expectRenderFails(model, "--hidden", 2, "--mode wireframe --hidden dashed");
    expectRenderFails(model, "--hidden", 2, "--hidden faint");
    expectRenderFails(model, "--intersections", 2, "--mode wireframe --intersections");
    const Outcome o = run("render");
    EXPECT_EQ(o.exitCode, 2);
    EXPECT_FALSE(run("frobnicate").exitCode == 0);
}

TEST_F(BadInput, BlendFlagsThatMeanNothingAreUsageErrors) {
    const std::string model = std::string(FACET_SOURCE_DIR) + "/data/bunny.ply";
    expectRenderFails(model, "--opaque: applies to shaded modes", 2, "--mode outline --opaque");
    expectRenderFails(model, "--alpha-mode: applies to shaded modes", 2,
                      "--mode wireframe --alpha-mode gl");
    expectRenderFails(model, "--alpha-mode", 2, "--alpha-mode premultiplied");
    expectRenderFails(model, "--alpha-mode: has nothing to write with --opaque", 2,
                      "--opaque --alpha-mode gl");
    expectRenderFails(model, "--alpha", 2, "--alpha 1.5");
    expectRenderFails(model, "--alpha", 2, "--alpha nan");
    EXPECT_EQ(run("render '" + model + "' -o '" + output() +
                  "' --size 64x48 --material ruby --alpha-mode gl --background 1,1,1,0")
                  .exitCode,
              0);
}

TEST_F(BadInput, SampleCountsThatAreNoPatternAreUsageErrors) {
    const std::string model = std::string(FACET_SOURCE_DIR) + "/data/bunny.ply";
    expectRenderFails(model, "--samples", 2, "--samples 3");
    expectRenderFails(model, "--samples", 2, "--samples 0");
    expectRenderFails(model, "--samples", 2, "--samples four");
    expectRenderFails(model, "--samples: applies to shaded modes", 2,
                      "--mode hidden-line --samples 4");
    expectRenderFails(model, "--samples: does not combine with --shadows", 2,
                      "--shadows --samples 4");
    expectRenderFails(model, "--no-vertex-colors: applies to shaded modes", 2,
                      "--mode wireframe --no-vertex-colors");
}

// --texture names the image to use: one that is missing or is no image is the user's error
// (unlike an image a model names, which is a warning).
TEST_F(BadInput, TextureFlagsThatCannotBeMetAreUsageErrors) {
    const std::string model = std::string(FACET_SOURCE_DIR) + "/data/bunny.ply";
    const std::string junk = (dir_ / "junk.png").string();
    std::ofstream(junk) << "not an image";
    expectRenderFails(model, "--texture: " + (dir_ / "gone.png").string() + ": no such file", 2,
                      "--texture '" + (dir_ / "gone.png").string() + "'");
    expectRenderFails(model, "not a PNG or JPEG image", 2, "--texture '" + junk + "'");
    expectRenderFails(model, "--texture-filter", 2, "--texture-filter bilinear");
    expectRenderFails(model, "--no-textures: applies to shaded modes", 2,
                      "--mode outline --no-textures");
}

TEST_F(BadInput, ShadowFlagsThatMeanNothingAreUsageErrors) {
    const std::string model = std::string(FACET_SOURCE_DIR) + "/data/bunny.ply";
    expectRenderFails(model, "--shadows: needs a shaded mode", 2, "--mode outline --shadows");
    expectRenderFails(model, "--shadows: needs a shaded mode", 2,
                      "--mode wireframe --shadows exact");
    expectRenderFails(model, "--shadows: 'soft' is not one of off, map or exact", 2,
                      "--shadows soft");
    expectRenderFails(model, "--shadow-size", 2, "--shadows --shadow-size 0");
    expectRenderFails(model, "--shadow-size", 2, "--shadows --shadow-size 100000");
    expectRenderFails(model, "--shadow-size: applies to shadows; give --shadows too", 2,
                      "--shadow-size 512");
    expectRenderFails(model, "--shadow-softness", 2, "--shadows --shadow-softness nan");
    expectRenderFails(model, "--shadow-softness", 2, "--shadows --shadow-softness 40");
    expectRenderFails(model, "--shadow-size: applies to shadow maps, not to --shadows exact", 2,
                      "--shadows exact --shadow-size 512");
    expectRenderFails(model, "--no-shadow-light: there is no light 2 (the scene has 1)", 2,
                      "--shadows --light 1,1,1,0 --no-shadow-light 2");
    EXPECT_EQ(run("render '" + model + "' -o '" + output() +
                  "' --size 64x48 --shadows --light 1,1,1,0 --no-shadow-light 1")
                  .exitCode,
              0);
}

TEST_F(BadInput, NumbersThatAreNotFiniteAreUsageErrors) {
    // NaN passed CLI11's range checks (black images, exit 0; or exit 1 with the library's
    // words for --line-width); an infinity printed as 309 digits.
    const std::string model = std::string(FACET_SOURCE_DIR) + "/data/bunny.ply";
    for (const char* flag : {"--near", "--far", "--azimuth", "--elevation", "--fov", "--shininess",
                             "--smooth-angle"}) {
        expectRenderFails(model, std::string(flag) + ": 'nan' is not a finite number", 2,
                          std::string(flag) + " nan --size 64x48");
        expectRenderFails(model, std::string(flag) + ": 'inf' is not a finite number", 2,
                          std::string(flag) + " inf --size 64x48");
    }
    expectRenderFails(model, "--line-width: 'nan' is not a finite number", 2,
                      "--mode outline --line-width nan");
    expectRenderFails(model, "--line-width: '100' is outside [0.05, 64] pixels", 2,
                      "--mode outline --line-width 100");
    expectRenderFails(model, "--crease-angle: 'nan' is not a finite number", 2,
                      "--mode outline --crease-angle nan");
    expectRenderFails(model, "--far: '1e300' is beyond 1e30", 2, "--far 1e300");
}

TEST_F(BadInput, DepthRangeTheDepthBufferCannotResolveIsRefused) {
    // --near 1e-9 put every surface at window depth 1.0 (the cleared depth): a silent black
    // image, and hidden lines let through. The bound is a far/near ratio of 10^6.
    const std::string model = std::string(FACET_SOURCE_DIR) + "/data/bunny.ply";
    expectRenderFails(model, "--near: the far plane is", 2, "--near 1e-9");
    expectRenderFails(model, "--far: the far plane is", 2, "--far 1e8 --size 64x48");
    EXPECT_EQ(
        run("render '" + model + "' -o '" + output() + "' --near 0.001 --far 900 --size 64x48")
            .exitCode,
        0);
}

TEST_F(BadInput, KeepWindingKeepsTheFilesWindingWithoutAWord) {
    const std::string wuson = kModels + "/OFF/Wuson.off";
    const Outcome mended = run("render '" + wuson + "' -o '" + output() + "' --size 64x48");
    EXPECT_EQ(mended.exitCode, 0);
    EXPECT_NE(mended.stderrText.find("turned 3420 triangles the right way round"),
              std::string::npos)
        << mended.stderrText;
    const Outcome kept =
        run("render '" + wuson + "' -o '" + output() + "' --size 64x48 --keep-winding");
    EXPECT_EQ(kept.exitCode, 0);
    EXPECT_TRUE(kept.stderrText.empty()) << kept.stderrText;
}

TEST_F(BadInput, MoreThreadsThanCoresSayNothing) {
    // TBB warned on stderr (even with --quiet) when asked for more workers than it has.
    const std::string model = std::string(FACET_SOURCE_DIR) + "/data/bunny.ply";
    const Outcome o = run("render '" + model + "' -o '" + output() + "' --size 64x48 --threads 64");
    EXPECT_EQ(o.exitCode, 0);
    EXPECT_TRUE(o.stderrText.empty()) << o.stderrText;
}

TEST_F(BadInput, SvgOfAShadedModeIsRefused) {
    const std::string model = std::string(FACET_SOURCE_DIR) + "/data/bunny.ply";
    const fs::path svg = dir_ / "shaded.svg";
    const Outcome o = run("render '" + model + "' -o '" + svg.string() + "' --mode phong");
    EXPECT_EQ(o.exitCode, 2);
    EXPECT_NE(o.stderrText.find("SVG"), std::string::npos) << o.stderrText;
    EXPECT_FALSE(fs::exists(svg));
    const Outcome other = run("render '" + model + "' -o '" + (dir_ / "x.jpg").string() + "'");
    EXPECT_EQ(other.exitCode, 2);
    EXPECT_NE(other.stderrText.find(".svg"), std::string::npos) << other.stderrText;
}

TEST_F(BadInput, TruncatedModelInALineModeFailsCleanly) {
    std::ifstream in(kModels + "/PLY/cube_binary.ply", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    expectRenderFails(file("cut.ply", bytes.substr(0, bytes.size() - 40)), "cut.ply", 1,
                      "--mode hidden-line --size 64x48");
}

TEST_F(BadInput, IntersectionsOfACrowdedFanAreRefusedAtOnce) {
    // 40,000 slivers around one vertex: 800 million pairs of triangles in one neighborhood.
    std::string obj = "v 0 0 0\n";
    const int n = 40000;
    for (int i = 0; i < n; ++i) {
        const double a = 6.283185307179586 * i / n;
        obj += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " " +
               std::to_string(0.3 * std::sin(7 * a)) + "\n";
    }
    for (int i = 0; i < n; ++i)
        obj += "f 1 " + std::to_string(i + 2) + " " + std::to_string((i + 1) % n + 2) + "\n";
    const std::string fan = file("fan.obj", obj);
    expectRenderFails(fan, "--intersections", 1, "--mode outline --intersections --size 64x48");
    // Without the option the same mesh draws.
    EXPECT_EQ(
        run("render '" + fan + "' -o '" + output() + "' --mode outline --size 64x48").exitCode, 0);
}

TEST_F(BadInput, UnwritableOutputLeavesNothing) {
    const std::string model = std::string(FACET_SOURCE_DIR) + "/data/bunny.ply";
    const Outcome o =
        run("render '" + model + "' -o '" + (dir_ / "no/such/dir/out.png").string() + "'");
    EXPECT_EQ(o.exitCode, 1);
    EXPECT_NE(o.stderrText.find("out.png"), std::string::npos) << o.stderrText;
}

// The output's first bytes, or "" when it cannot be read.
std::string headOf(const fs::path& p, std::size_t n) {
    std::ifstream in(p, std::ios::binary);
    std::string bytes(n, '\0');
    in.read(bytes.data(), std::streamsize(n));
    return in ? bytes : std::string();
}

const std::string kPngMagic = "\x89PNG";

TEST_F(BadInput, OutputThroughASymlinkWritesItsTarget) {
    // The rename put a regular file in the link's place.
    const std::string model = std::string(FACET_SOURCE_DIR) + "/data/bunny.ply";
    const fs::path real = dir_ / "real.png", link = dir_ / "link.png";
    file("real.png", "old bytes");
    fs::create_symlink("real.png", link);
    const Outcome o = run("render '" + model + "' -o '" + link.string() + "' --size 64x48");
    EXPECT_EQ(o.exitCode, 0) << o.stderrText;
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(headOf(real, 4), kPngMagic);
    // A link to a file not there yet makes it.
    fs::remove(real);
    EXPECT_EQ(run("render '" + model + "' -o '" + link.string() + "' --size 64x48").exitCode, 0);
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(headOf(real, 4), kPngMagic);
}

TEST_F(BadInput, ReplacedOutputKeepsItsMode) {
    // Every output was reset to 0644.
    const std::string model = std::string(FACET_SOURCE_DIR) + "/data/bunny.ply";
    file("out.png", "old bytes");
    fs::permissions(output(),
                    fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    EXPECT_EQ(run("render '" + model + "' -o '" + output() + "' --size 64x48").exitCode, 0);
    EXPECT_EQ(fs::status(output()).permissions(),
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    EXPECT_EQ(headOf(output(), 4), kPngMagic);
}

TEST_F(BadInput, ReadOnlyOutputIsRefused) {
    // A file its user may not write was replaced all the same (the folder allowed the rename).
    // Root may write any file: as root, facet runs as nobody here (setpriv, from util-linux),
    // from a copy beside the model, in a folder nobody may write.
    fs::copy_file(std::string(FACET_SOURCE_DIR) + "/data/bunny.ply", dir_ / "bunny.ply");
    std::string facet = FACET_CLI, prefix;
    if (::getuid() == 0) {
        constexpr const char* kAsNobody = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
        if (std::system((std::string(kAsNobody) + "true").c_str()) != 0)
            GTEST_SKIP() << "root, and setpriv cannot run a command as nobody here";
        fs::copy_file(FACET_CLI, dir_ / "facet");
        facet = (dir_ / "facet").string();
        prefix = kAsNobody;
        fs::permissions(dir_, fs::perms::all);
    }
    file("out.png", "keep me");
    fs::permissions(output(),
                    fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    const Outcome o = run("render bunny.ply -o out.png --size 64x48", facet,
                          "cd '" + dir_.string() + "' && " + prefix);
    EXPECT_EQ(o.exitCode, 1) << o.stderrText;
    EXPECT_NE(o.stderrText.find("out.png: cannot be written: Permission denied"), std::string::npos)
        << o.stderrText;
    EXPECT_EQ(headOf(output(), 7), "keep me");
}

TEST_F(BadInput, OutputLinkedToADeviceIsWrittenIntoNotReplaced) {
    // Followed blindly, a link to /dev/null would have had facet rename a file over the device.
    const std::string model = std::string(FACET_SOURCE_DIR) + "/data/bunny.ply";
    const fs::path link = dir_ / "null.png";
    fs::create_symlink("/dev/null", link);
    const Outcome o = run("render '" + model + "' -o '" + link.string() + "' --size 64x48");
    EXPECT_EQ(o.exitCode, 0) << o.stderrText;
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
    EXPECT_TRUE(fs::is_symlink(link));
}

TEST_F(BadInput, GoodInputStillWorks) {
    const std::string model = std::string(FACET_SOURCE_DIR) + "/data/bunny.ply";
    const Outcome o = run("render '" + model + "' -o '" + output() + "' --size 64x48");
    EXPECT_EQ(o.exitCode, 0) << o.stderrText;
    EXPECT_TRUE(fs::exists(output()));
    EXPECT_TRUE(o.stderrText.empty()) << o.stderrText;
}

}  // namespace
