// The native PLY reader: the three encodings, polygons, and agreement with Assimp's reader on
// real files; then mutated files, which must end in a mesh or a facet::Error, never a crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <facet/error.hpp>
#include <facet/io.hpp>

namespace facet {
namespace {

namespace fs = std::filesystem;

// Every file the tests write, removed when the test program ends.
struct TempFiles {
    std::vector<fs::path> paths;
    ~TempFiles() {
        for (const fs::path& p : paths) {
            std::error_code ignored;
            fs::remove(p, ignored);
        }
    }
} tempFiles;

std::string writeTemp(const std::string& name, const std::string& bytes) {
    const fs::path p =
        fs::temp_directory_path() / ("facet_ply_" + std::to_string(::getpid()) + "_" + name);
    std::ofstream(p, std::ios::binary) << bytes;
    if (std::find(tempFiles.paths.begin(), tempFiles.paths.end(), p) == tempFiles.paths.end())
        tempFiles.paths.push_back(p);
    return p.string();
}

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A unit square as one quad and a triangle beside it, in the given encoding.
std::string squareAndTriangle(const std::string& format) {
    std::string header =
        "ply\nformat " + format +
        " 1.0\ncomment a test\nelement vertex 5\nproperty float x\nproperty float y\n"
        "property float z\nproperty uchar red\nelement face 2\n"
        "property list uchar int vertex_indices\nend_header\n";
    const float xyz[5][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}};
    if (format == "ascii") {
        return header + "0 0 0 9\n1 0 0 9\n1 1 0 9\n0 1 0 9\n2 0 0 9\n4 0 1 2 3\n3 1 4 2\n";
    }
    const bool big = format == "binary_big_endian";
    auto put = [&](const void* p, std::size_t n) {
        std::string bytes(static_cast<const char*>(p), n);
        if (big) std::reverse(bytes.begin(), bytes.end());
        header += bytes;
    };
    for (const auto& v : xyz) {
        for (float c : v) put(&c, 4);
        const unsigned char red = 9;
        put(&red, 1);
    }
    const std::vector<std::vector<std::int32_t>> faces = {{0, 1, 2, 3}, {1, 4, 2}};
    for (const auto& f : faces) {
        const unsigned char n = static_cast<unsigned char>(f.size());
        put(&n, 1);
        for (std::int32_t i : f) put(&i, 4);
    }
    return header;
}

TEST(Ply, ReadsEveryEncoding) {
    for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
        const Mesh m = loadMesh(writeTemp(std::string(format) + ".ply", squareAndTriangle(format)));
        ASSERT_EQ(m.positions.size(), 5u) << format;
        ASSERT_EQ(m.triangles.size(), 3u) << format;  // the quad as a fan of two, and the triangle
        EXPECT_EQ(m.positions[m.triangles[2].y], glm::vec3(2, 0, 0)) << format;
        EXPECT_TRUE(m.normals.empty());
    }
}

TEST(Ply, TruncationAndBadCountsAreErrors) {
    const std::string good = squareAndTriangle("binary_little_endian");
    EXPECT_THROW(loadMesh(writeTemp("cut.ply", good.substr(0, good.size() - 3))), Error);
    std::string lying = good;
    lying.replace(lying.find("element face 2"), 14, "element face 9");
    EXPECT_THROW(loadMesh(writeTemp("lying.ply", lying)), Error);
    std::string noEnd = squareAndTriangle("ascii");
    noEnd.replace(noEnd.find("end_header"), 10, "end_headex");
    EXPECT_THROW(loadMesh(writeTemp("noend.ply", noEnd)), Error);
    std::string badIndex = squareAndTriangle("ascii");
    badIndex.replace(badIndex.find("3 1 4 2"), 7, "3 1 5 2");
    try {
        loadMesh(writeTemp("index.ply", badIndex));
        ADD_FAILURE() << "no error for an index out of range";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("vertex 5 of 5"), std::string::npos) << e.what();
    }
}

// Fuzz findings (issue 11): each once hung or was undefined behaviour.
TEST(Ply, ElementOfNoPropertiesReadsNothing) {
    // 2^64 − 1 instances of nothing: a minimum size of 0 bytes skipped the count check and the
    // reader looped 2^64 times. Nothing to read, whatever the count: the mesh loads.
    std::string file = squareAndTriangle("ascii");
    file.replace(file.find("end_header"), 10, "element junk 18446744073709551615\nend_header");
    const Mesh m = loadMesh(writeTemp("junk.ply", file));
    EXPECT_EQ(m.positions.size(), 5u);
    EXPECT_EQ(m.triangles.size(), 3u);
}

TEST(Ply, FloatFaceIndicesOutOfRangeAreErrors) {
    // Indices stored as floats: 1e30 and NaN were cast to int64 (undefined; reported as
    // "vertex -9223372036854775808"), 1.5 truncated.
    for (const auto& [index, said] : {std::pair<std::string, std::string>{"1e30", "vertex 1e+30"},
                                      {"nan", "vertex nan"},
                                      {"-1", "vertex -1"},
                                      {"1.5", "vertex 1.5"}}) {
        std::string file = squareAndTriangle("ascii");
        file.replace(file.find("uchar int vertex_indices"), 24, "uchar float vertex_indices");
        file.replace(file.find("3 1 4 2"), 7, "3 1 " + index + " 2");
        try {
            loadMesh(writeTemp("float_index.ply", file));
            ADD_FAILURE() << "no error for index " << index;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("face 1 refers to " + said), std::string::npos)
                << e.what();
        }
    }
}

// Binary faces, read three 32-bit indices at a time: a negative one (as int) or one past the
// vertices is named as the ASCII reader names it; a list longer than the file is refused.
TEST(Ply, BinaryFaceIndicesOutOfRangeAreErrors) {
    const std::string good = squareAndTriangle("binary_little_endian");
    // The triangle's corners (1, 4, 2) are the file's last 12 bytes.
    auto withCorner = [&](std::int32_t v) {
        std::string file = good;
        std::memcpy(&file[file.size() - 8], &v, 4);
        return file;
    };
    for (const auto& [index, said] :
         {std::pair<std::int32_t, std::string>{-1, "face 1 refers to vertex -1"},
          {-2147483647, "face 1 refers to vertex -2147483647"},
          {5, "vertex 5 of 5"}}) {
        try {
            loadMesh(writeTemp("binary_index.ply", withCorner(index)));
            ADD_FAILURE() << "no error for index " << index;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(said), std::string::npos) << e.what();
        }
    }
    std::string longList = good;
    longList[longList.size() - 13] = char(200);  // the triangle's count: 200 corners
    try {
        loadMesh(writeTemp("long_list.ply", longList));
        ADD_FAILURE() << "no error for a list past the file's end";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("more than the file holds"), std::string::npos)
            << e.what();
    }
}

// Triangles as rotation-independent triples of corner positions, for comparing two readers.
std::vector<std::array<float, 9>> triangleSet(const std::vector<glm::vec3>& p,
                                              const std::vector<glm::uvec3>& t) {
    std::vector<std::array<float, 9>> out;
    for (const glm::uvec3& tri : t) {
        std::array<std::array<float, 9>, 3> rotations;
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k)
                for (int c = 0; c < 3; ++c) rotations[r][3 * k + c] = p[tri[(k + r) % 3]][c];
        out.push_back(*std::min_element(rotations.begin(), rotations.end()));
    }
    std::sort(out.begin(), out.end());
    return out;
}

TEST(Ply, AgreesWithAssimpOnRealFiles) {
    for (const std::string path : {std::string(FACET_SOURCE_DIR) + "/data/bunny.ply",
                                   std::string(ASSIMP_MODELS) + "/PLY/cube.ply",
                                   std::string(ASSIMP_MODELS) + "/PLY/cube_binary.ply",
                                   std::string(ASSIMP_MODELS) + "/PLY/Wuson.ply"}) {
        const Mesh ours = loadMesh(path);
        Assimp::Importer importer;
        const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate);
        ASSERT_TRUE(scene) << path;
        std::vector<glm::vec3> positions;
        std::vector<glm::uvec3> triangles;
        for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
            const aiMesh& mesh = *scene->mMeshes[m];
            const std::uint32_t first = std::uint32_t(positions.size());
            for (unsigned v = 0; v < mesh.mNumVertices; ++v)
                positions.emplace_back(mesh.mVertices[v].x, mesh.mVertices[v].y,
                                       mesh.mVertices[v].z);
            for (unsigned f = 0; f < mesh.mNumFaces; ++f)
                if (mesh.mFaces[f].mNumIndices == 3)
                    triangles.push_back({first + mesh.mFaces[f].mIndices[0],
                                         first + mesh.mFaces[f].mIndices[1],
                                         first + mesh.mFaces[f].mIndices[2]});
        }
        // Assimp's number parser is not correctly rounded (ours is): compare to 1e-6.
        const auto a = triangleSet(ours.positions, ours.triangles),
                   b = triangleSet(positions, triangles);
        ASSERT_EQ(a.size(), b.size()) << path;
        for (std::size_t t = 0; t < a.size(); ++t)
            for (int c = 0; c < 9; ++c)
                ASSERT_NEAR(a[t][c], b[t][c], 1e-6f * (1 + std::abs(b[t][c]))) << path;
    }
}

TEST(Ply, VertexColorsAreReadAsFractionsOfTheirTypesLargest) {
    // uchar as n/255 (alpha 1 when the file has none), ushort as n/65535, floats as they are;
    // MeshLab's diffuse_ names too.
    const std::string face = "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const Mesh bytes = loadMesh(
        writeTemp("uchar.ply",
                  "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float "
                  "y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty "
                  "uchar blue\n" +
                      face + "0 0 0 255 0 51\n1 0 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2\n"));
    ASSERT_EQ(bytes.colors.size(), 3u);
    EXPECT_FLOAT_EQ(bytes.colors[0].r, 1.0f);
    EXPECT_FLOAT_EQ(bytes.colors[0].b, 0.2f);  // 51/255
    EXPECT_FLOAT_EQ(bytes.colors[0].a, 1.0f);
    EXPECT_FLOAT_EQ(bytes.colors[1].g, 1.0f);
    const Mesh shorts = loadMesh(
        writeTemp("ushort.ply",
                  "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty "
                  "float y\nproperty float z\nproperty ushort diffuse_red\nproperty ushort "
                  "diffuse_green\nproperty ushort diffuse_blue\nproperty ushort "
                  "diffuse_alpha\n" +
                      face +
                      "0 0 0 65535 0 13107 32768\n1 0 0 0 0 0 0\n0 1 0 0 0 0 65535\n3 0 "
                      "1 2\n"));
    ASSERT_EQ(shorts.colors.size(), 3u);
    EXPECT_FLOAT_EQ(shorts.colors[0].r, 1.0f);
    EXPECT_FLOAT_EQ(shorts.colors[0].b, 0.2f);  // 13107/65535
    EXPECT_NEAR(shorts.colors[0].a, 32768.0 / 65535.0, 1e-7);
    // The test models' float colors with alpha, read as they are (and in binary records).
    const Mesh floats = loadMesh(std::string(ASSIMP_MODELS) + "/PLY/float-color.ply");
    ASSERT_EQ(floats.colors.size(), 3u);
    EXPECT_EQ(floats.colors[0], glm::vec4(0, 0, 1, 1));
    std::string binary =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty "
        "float x\nproperty float y\nproperty float z\nproperty uchar "
        "red\nproperty uchar green\nproperty uchar blue\nproperty uchar "
        "alpha\n" +
        face;
    for (int v = 0; v < 3; ++v) {
        const float p[3] = {float(v == 1), float(v == 2), 0};
        binary.append(reinterpret_cast<const char*>(p), sizeof p);
        const unsigned char c[4] = {10, 20, 30, std::uint8_t(v == 0 ? 0 : 255)};
        binary.append(reinterpret_cast<const char*>(c), 4);
    }
    const unsigned char count = 3;
    const std::int32_t corners[3] = {0, 1, 2};
    binary.append(reinterpret_cast<const char*>(&count), 1);
    binary.append(reinterpret_cast<const char*>(corners), sizeof corners);
    const Mesh records = loadMesh(writeTemp("binary.ply", binary));
    ASSERT_EQ(records.colors.size(), 3u);
    EXPECT_FLOAT_EQ(records.colors[2].g, 20.0f / 255.0f);
    EXPECT_FLOAT_EQ(records.colors[0].a, 0.0f);
    EXPECT_FLOAT_EQ(records.colors[1].a, 1.0f);
    // Each channel by its own type: a ushort green among uchar channels.
    const Mesh mixed = loadMesh(writeTemp(
        "mixed.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty "
                     "float y\nproperty float z\nproperty uchar red\nproperty ushort "
                     "green\nproperty uchar blue\n" +
                         face + "0 0 0 255 32768 0\n1 0 0 0 0 0\n0 1 0 0 0 0\n3 0 1 2\n"));
    ASSERT_EQ(mixed.colors.size(), 3u);
    EXPECT_NEAR(mixed.colors[0].g, 32768.0 / 65535.0, 1e-7);
    EXPECT_FLOAT_EQ(mixed.colors[0].r, 1.0f);
    // Without all three of red, green and blue: no colors.
    const Mesh partial =
        loadMesh(writeTemp("partial.ply",
                           "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty "
                           "float y\nproperty float z\nproperty uchar red\n" +
                               face + "0 0 0 1\n1 0 0 2\n0 1 0 3\n3 0 1 2\n"));
    EXPECT_TRUE(partial.colors.empty());
}

TEST(Ply, MutatedFilesNeverCrash) {
    // Byte flips, deletions, insertions and cuts of real files, the kind that crashed or hung
    // Assimp's PLY importer; each must give a mesh or one facet::Error.
    const std::vector<std::string> seeds = {
        readAll(std::string(FACET_SOURCE_DIR) + "/data/bunny.ply"),
        readAll(std::string(ASSIMP_MODELS) + "/PLY/cube_binary.ply"), squareAndTriangle("ascii"),
        squareAndTriangle("binary_big_endian")};
    std::mt19937 rng(12);
    int meshes = 0, errors = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        std::string bytes = seeds[trial % seeds.size()];
        const int edits = 1 + int(rng() % 8);
        for (int e = 0; e < edits && !bytes.empty(); ++e) {
            // Aim half of the edits at the header, where the counts and types live.
            const std::size_t at = (rng() % 2 ? rng() % std::min<std::size_t>(bytes.size(), 300)
                                              : rng() % bytes.size());
            switch (rng() % 4) {
                case 0:
                    bytes[at] = char(rng());
                    break;
                case 1:
                    bytes.erase(at, 1 + rng() % 16);
                    break;
                case 2:
                    bytes.insert(at, std::string(1 + rng() % 4, char('0' + rng() % 10)));
                    break;
                default:
                    bytes.resize(at);
                    break;
            }
        }
        const std::string path = writeTemp("mutant.ply", bytes);
        try {
            const Mesh m = loadMesh(path);
            EXPECT_FALSE(m.triangles.empty());
            ++meshes;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
            ++errors;
        }
    }
    EXPECT_GT(meshes, 0);
    EXPECT_GT(errors, 0);
    std::printf("mutated PLY files: %d read, %d refused with a message\n", meshes, errors);
}

}  // namespace
}  // namespace facet
