// What the importers make of real and hand-written files beyond their geometry: materials as
// GL would light them, and the checks that refuse what Assimp lets through.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <glm/geometric.hpp>

#include <facet/error.hpp>
#include <facet/io.hpp>

#include "base64.hpp"
#include "folder_test.hpp"

namespace facet {
namespace {

namespace fs = std::filesystem;

class Import : public testing::FolderTest {
  protected:
    Import() : FolderTest("facet_import_") {}
};

const std::string kModels = ASSIMP_MODELS;

// A triangle of `material` from the file `mtl`.
std::string objWith(const std::string& mtl, const std::string& material) {
    return "mtllib " + mtl + "\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl " + material + "\nf 1 2 3\n";
}

using testing::base64;

// A glTF file of one tetrahedron, its faces counter-clockwise seen from outside, placed by a
// node with the given scale, of the material `material` (JSON; none when empty).
std::string tetrahedronGltf(const std::string& scale, const std::string& material = "") {
    const float positions[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const std::uint16_t indices[12] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
    std::string buffer(reinterpret_cast<const char*>(positions), sizeof positions);
    buffer.append(reinterpret_cast<const char*>(indices), sizeof indices);
    return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0, "scale": )" +
           scale + R"(}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1)" +
           std::string(material.empty() ? "" : R"(, "material": 0)") + R"(}]}],)" +
           (material.empty() ? "" : "\n      \"materials\": [" + material + "],") + R"(
      "buffers": [{"byteLength": 72, "uri": "data:application/octet-stream;base64,)" +
           base64(buffer) + R"("}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                      {"buffer": 0, "byteOffset": 48, "byteLength": 24}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                     "min": [0, 0, 0], "max": [1, 1, 1]},
                    {"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"}]})";
}

// Six times the signed volume the triangles enclose: positive when they wind counter-clockwise
// seen from outside.
double signedVolume6(const Mesh& m) {
    double v = 0;
    for (const glm::uvec3& t : m.triangles) {
        const glm::dvec3 a(m.positions[t.x]), b(m.positions[t.y]), c(m.positions[t.z]);
        v += glm::dot(a, glm::cross(b, c));
    }
    return v;
}

TEST_F(Import, SpecularWithoutShininessIsNoHighlight) {
    // Ks white with Ns 0, or no Ns at all: GL's (N·H)^0 = 1 would add white to every lit pixel.
    // With Ns 40 the file's Ks stays (clamped to GL's 0–128 it is 40).
    file("m.mtl",
         "newmtl zero\nKd 0.8 0 0\nKs 1 1 1\nNs 0\n"
         "newmtl none\nKd 0 0.8 0\nKs 1 1 1\n"
         "newmtl shiny\nKd 0 0 0.8\nKs 0.5 0.5 0.5\nNs 40\n");
    for (const char* name : {"zero", "none"}) {
        const Mesh m = loadMesh(file(std::string(name) + ".obj", objWith("m.mtl", name)));
        const Material& used = m.materials.at(m.triangleMaterials.at(0));
        EXPECT_EQ(used.name, name);
        EXPECT_EQ(used.specular, glm::vec4(0, 0, 0, 1)) << name;
    }
    const Mesh m = loadMesh(file("shiny.obj", objWith("m.mtl", "shiny")));
    const Material& shiny = m.materials.at(m.triangleMaterials.at(0));
    EXPECT_EQ(shiny.name, "shiny");
    EXPECT_EQ(shiny.specular, glm::vec4(0.5f, 0.5f, 0.5f, 1));
    EXPECT_EQ(shiny.shininess, 40.0f);
}

TEST_F(Import, RedCubeOfThe3dsTestModelsHasNoWhiteHighlight) {
    // The red cube of cubes_with_alpha.3DS has a specular color and no shininess: f3d draws it
    // red, GL's rule drew it light blue-white. Every material read keeps its diffuse color and
    // has no highlight.
    const Mesh m = loadMesh(kModels + "/3DS/cubes_with_alpha.3DS");
    ASSERT_FALSE(m.materials.empty());
    bool red = false;
    for (const Material& material : m.materials) {
        if (material.shininess == 0.0f)
            EXPECT_EQ(material.specular, glm::vec4(0, 0, 0, 1)) << material.name;
        red |= material.diffuse.r > 0.5f && material.diffuse.g < 0.2f && material.diffuse.b < 0.2f;
    }
    EXPECT_TRUE(red) << "the red cube's material";
}

TEST_F(Import, MirroringNodeTurnsTheFacesAround) {
    // glTF 2.0 (3.7.4): a node whose transform has a negative determinant turns its mesh's
    // front faces around; the tetrahedron stays wound counter-clockwise seen from outside
    // (signed volume +1/6 · |det|), as it is unmirrored. Loaded without the mending of inside-out
    // parts, which would hide a mirroring node's winding left as it was.
    LoadOptions asTheNodesSay;
    asTheNodesSay.orient = false;
    for (const char* scale : {"[1, 1, 1]", "[-1, 1, 1]", "[2, -3, -1]", "[-1, -1, -1]"}) {
        const Mesh m =
            loadMesh(file("tetrahedron.gltf", tetrahedronGltf(scale)), nullptr, asTheNodesSay);
        ASSERT_EQ(m.triangles.size(), 4u) << scale;
        const double det = std::string(scale) == "[2, -3, -1]" ? 6.0 : 1.0;
        EXPECT_NEAR(signedVolume6(m), det, 1e-5) << scale;
    }
}

TEST_F(Import, TextureStatementBeforeAnyMaterialIsLeftOut) {
    // Assimp 5.2 crashed (SIGSEGV) on a texture statement before the MTL's first newmtl. The
    // statement is left out with a warning; the material after it is read.
    for (const char* statement : {"map_Kd t.png", "map_Ka t.png", "bump t.png", "map_Bump t.png",
                                  "disp t.png", "norm t.png", "map_Pr t.png", "MAP_KD t.png"}) {
        file("early.mtl", std::string(statement) + "\nnewmtl red\nKd 1 0 0\nmap_Kd t.png\n");
        LoadReport report;
        const Mesh m = loadMesh(file("early.obj", objWith("early.mtl", "red")), &report);
        ASSERT_EQ(m.triangles.size(), 1u) << statement;
        EXPECT_EQ(m.materials.at(m.triangleMaterials.at(0)).diffuse, glm::vec4(1, 0, 0, 1))
            << statement;
        // (and the red material's own map_Kd names an image that is not there: drawn plain)
        ASSERT_EQ(report.warnings.size(), 2u) << statement;
        EXPECT_NE(report.warnings[1].find("t.png: no such file"), std::string::npos)
            << report.warnings[1];
        EXPECT_NE(report.warnings[0].find("early.mtl: left out 1 statement of no material "
                                          "(before the first newmtl)"),
                  std::string::npos)
            << report.warnings[0];
    }
}

TEST_F(Import, MtlOfZeroBytesAndNoMaterialDoesNotCrash) {
    // Found by fuzz_obj_mtl (fuzz/corpus/obj_mtl/regression_mtl_zero_bytes.bin): an MTL of zero
    // bytes and statements before any newmtl crashed Assimp 5.2 (SIGSEGV). They are left out.
    file("zeros.mtl", std::string("\0\0\0\0\0\0a 0.1 0 0\nKd 0.8\n0 0\nKs  1 1 1\nNs  0400\n", 45));
    LoadReport report;
    const Mesh m = loadMesh(file("zeros.obj", objWith("zeros.mtl", "red")), &report);
    EXPECT_EQ(m.triangles.size(), 1u);
    ASSERT_FALSE(report.warnings.empty());
    EXPECT_NE(report.warnings[0].find("left out 5 statements"), std::string::npos)
        << report.warnings[0];
}

// The file's bytes.
std::string bytesOf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void putLittleEndian32(std::string& bytes, std::size_t at, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) bytes[at + k] = char(v >> (8 * k) & 0xFF);
}

// Expects loading `path` to throw an Error whose text holds `says`.
void expectRefused(const std::string& path, const std::string& says) {
    try {
        loadMesh(path);
        ADD_FAILURE() << path << " loaded";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
}

TEST_F(Import, MalformedMtlStatementsAreNotHandedToAssimp) {
    // Found by fuzz_obj_mtl: after a newmtl, "N{ 40", "map_Kdap_1 0 0" and "Kd g" crashed
    // Assimp 5.2 (SIGSEGV) under an OBJ of no faces. Assimp gets a canonical MTL: the material,
    // its well-formed numbers, nothing else.
    file("junk.mtl",
         "newmtl red\nKa 0.1 0 0\nKd 0.8 0 0\nKs 1 1 1\nN{ 40\nd 1\nmap_Kdap_1 0 0\nKd g\n");
    expectRefused(file("junk.obj", "mtllib junk.mtl\nv 0 0 0\nv 1 0 0\nv"), "has no triangles");
    LoadReport report;
    const Mesh m = loadMesh(file("junk2.obj", objWith("junk.mtl", "red")), &report);
    const Material& red = m.materials.at(m.triangleMaterials.at(0));
    EXPECT_EQ(red.diffuse, glm::vec4(0.8f, 0, 0, 1));  // the good Kd, not the bad one after it
    ASSERT_EQ(report.warnings.size(), 1u);
    EXPECT_NE(report.warnings[0].find("left out 1 statement"), std::string::npos)
        << report.warnings[0];
}

TEST_F(Import, GlbSizesBeyondTheFileAreRefused) {
    // A 1,924-byte GLB whose JSON chunk claims 0xFFFFFFF0 bytes: Assimp allocated and zeroed
    // 4 GB (7 s) and then said "No suitable reader found".
    const std::string engine =
        bytesOf(kModels + "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
    ASSERT_GT(engine.size(), 2000u);
    std::string cut = engine.substr(0, 1924);
    putLittleEndian32(cut, 8, 1924);  // the total length, true
    putLittleEndian32(cut, 12, 0xFFFFFFF0u);
    expectRefused(file("huge_chunk.glb", cut), "declares a chunk of 4294967280 bytes at byte 12");
    // The header's total length beyond the file: truncated.
    expectRefused(file("truncated.glb", engine.substr(0, engine.size() / 2)),
                  "declares " + std::to_string(engine.size()) + " bytes of binary glTF");
    // The whole file still loads.
    EXPECT_GT(loadMesh(file("whole.glb", engine)).triangles.size(), 100000u);
}

TEST_F(Import, BinaryStlTriangleCountBeyondTheFileIsRefused) {
    // 80 bytes of header, a count, 50 bytes a triangle: a count of 10^9 in a 134-byte file.
    std::string stl(84 + 50, '\0');
    putLittleEndian32(stl, 80, 1000000000u);
    expectRefused(file("count.stl", stl), "declares 1000000000 triangles");
}

TEST_F(Import, OffPolygonsAreFansAndEveryIndexIsChecked) {
    // Assimp's OFF reader dropped faces of more than 9 corners and let indices beyond the
    // vertices (or negative) through as some other vertex; the native reader keeps every
    // polygon (n − 2 triangles) and refuses a bad index, naming its line.
    std::string off = "OFF\n12 1 0\n";
    for (int i = 0; i < 12; ++i)
        off += std::to_string(std::cos(i * 0.5235987755982988)) + " " +
               std::to_string(std::sin(i * 0.5235987755982988)) + " 0\n";
    off += "12 0 1 2 3 4 5 6 7 8 9 10 11\n";
    const Mesh dodecagon = loadMesh(file("twelve.off", off));
    EXPECT_EQ(dodecagon.triangles.size(), 10u);
    const std::string square = "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
    expectRefused(file("beyond.off", square + "4 0 1 2 7\n"),
                  "line 7: face 0 refers to vertex 7 of 4");
    expectRefused(file("negative.off", square + "4 0 1 -1 3\n"),
                  "line 7: face 0 refers to vertex -1 of 4");
    expectRefused(file("short.off", square + "4 0 1 2\n"),
                  "line 7: face 0 has 3 of the 4 corners it declares");
    expectRefused(file("cut.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n"),
                  "ends after 2 of its 3 vertices (truncated)");
    expectRefused(file("binary.off", "OFF BINARY\n"), "binary OFF is a layout facet cannot read");
}

TEST_F(Import, OffVariantsCommentsAndCountsOnTheKeywordLine) {
    // NOFF: normals after the position; 4OFF: homogeneous, divided by w; COFF: colors ignored;
    // comments anywhere; the counts on the keyword's line.
    const Mesh n = loadMesh(
        file("n.off", "NOFF 3 1 0 # a comment\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n"));
    ASSERT_EQ(n.normals.size(), 3u);
    EXPECT_EQ(n.normals[1], glm::vec3(0, 0, 1));
    const Mesh h = loadMesh(file("h.off", "4OFF\n3 1 0\n0 0 0 1\n2 0 0 2\n0 4 0 2\n3 0 1 2\n"));
    ASSERT_EQ(h.positions.size(), 3u);
    EXPECT_EQ(h.positions[2], glm::vec3(0, 2, 0));
    const Mesh c = loadMesh(file(
        "c.off",
        "# leading\nCOFF\n3 1 0\n\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n3 0 1 2 9 9 9\n"));
    EXPECT_EQ(c.triangles.size(), 1u);
}

TEST_F(Import, InsideOutWusonIsTurnedTheRightWayRound) {
    // OFF/Wuson.off winds its body clockwise seen from outside (a signed volume of −6.8/6): lit
    // from within, drawn black. Its body is turned (the open horns and tail tip are left), with
    // a warning, and the whole then encloses a positive volume.
    LoadReport report;
    const Mesh m = loadMesh(kModels + "/OFF/Wuson.off", &report);
    EXPECT_EQ(m.triangles.size(), 3732u);
    EXPECT_GT(signedVolume6(m), 6.0);
    ASSERT_EQ(report.warnings.size(), 1u);
    EXPECT_NE(report.warnings[0].find("turned 3420 triangles the right way round"),
              std::string::npos)
        << report.warnings[0];
    // Asked to keep the file's winding, it is drawn as GL would draw the file.
    LoadOptions keep;
    keep.orient = false;
    LoadReport kept;
    EXPECT_LT(signedVolume6(loadMesh(kModels + "/OFF/Wuson.off", &kept, keep)), 0.0);
    EXPECT_TRUE(kept.warnings.empty());
    // A closed outward model is left as it is, without a word.
    LoadReport quiet;
    const Mesh cube = loadMesh(kModels + "/OFF/Cube.off", &quiet);
    EXPECT_TRUE(quiet.warnings.empty());
    EXPECT_GT(signedVolume6(cube), 0.0);
}

TEST_F(Import, NormalsPointingIntoTheSurfaceAreTurned) {
    // minigun.MDL's normals point against its faces' winding (lit only with --two-sided).
    LoadReport report;
    const Mesh m = loadMesh(kModels + "/MDL/MDL3 (3DGS A4)/minigun.MDL", &report);
    ASSERT_FALSE(m.normals.empty());
    double agreement = 0;
    for (const glm::uvec3& t : m.triangles) {
        const glm::dvec3 a(m.positions[t.x]), b(m.positions[t.y]), c(m.positions[t.z]);
        agreement += glm::dot(glm::cross(b - a, c - a),
                              glm::dvec3(m.normals[t.x] + m.normals[t.y] + m.normals[t.z]));
    }
    EXPECT_GT(agreement, 0.0);
    ASSERT_EQ(report.warnings.size(), 1u);
    EXPECT_NE(report.warnings[0].find("normals point against its faces' winding"),
              std::string::npos);
}

TEST_F(Import, GltfTrianglesWithIndicesOutOfRangeAreRefused) {
    // Assimp drops them without a word: 11 of IndexOutOfRange.gltf's 12 triangles were drawn.
    expectRefused(kModels + "/glTF2/IndexOutOfRange/IndexOutOfRange.gltf",
                  "1 of its 12 triangles refer to vertices their meshes do not have");
    // Good files are counted alike, GLB and glTF, and load.
    EXPECT_GT(loadMesh(kModels + "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb")
                  .triangles.size(),
              100000u);
    EXPECT_EQ(loadMesh(file("tetrahedron.gltf", tetrahedronGltf("[1, 1, 1]"))).triangles.size(),
              4u);
}

TEST_F(Import, AlphaComesFromMtlDAndTrAndFromGltfsBaseColorAsItsAlphaModeSays) {
    // MTL: d is the opacity, Tr its complement (1 − d).
    file("m.mtl", "newmtl d\nKd 1 0 0\nd 0.4\nnewmtl tr\nKd 0 1 0\nTr 0.25\n");
    const float expected[] = {0.4f, 0.75f};
    const char* names[] = {"d", "tr"};
    for (int k = 0; k < 2; ++k) {
        const Mesh m = loadMesh(file(std::string(names[k]) + ".obj", objWith("m.mtl", names[k])));
        const Material& used = m.materials.at(m.triangleMaterials.at(0));
        EXPECT_FLOAT_EQ(used.diffuse.a, expected[k]) << names[k];
        EXPECT_EQ(used.alphaMode, AlphaMode::blend) << names[k];
    }
    // glTF: the base color's alpha, blended, masked at the cutoff, or ignored (OPAQUE, the
    // default).
    const struct {
        const char* material;
        AlphaMode mode;
        float cutoff;
    } cases[] = {
        {R"({"pbrMetallicRoughness": {"baseColorFactor": [1, 0, 0, 0.5]}, "alphaMode": "BLEND"})",
         AlphaMode::blend, 0.5f},
        {R"({"pbrMetallicRoughness": {"baseColorFactor": [1, 0, 0, 0.5]}, "alphaMode": "MASK",
             "alphaCutoff": 0.6})",
         AlphaMode::mask, 0.6f},
        {R"({"pbrMetallicRoughness": {"baseColorFactor": [1, 0, 0, 0.5]}, "alphaMode": "MASK"})",
         AlphaMode::mask, 0.5f},
        {R"({"pbrMetallicRoughness": {"baseColorFactor": [1, 0, 0, 0.5]}})", AlphaMode::opaque,
         0.5f},
    };
    for (const auto& c : cases) {
        const Mesh m = loadMesh(file("t.gltf", tetrahedronGltf("[1, 1, 1]", c.material)));
        const Material& used = m.materials.at(m.triangleMaterials.at(0));
        EXPECT_FLOAT_EQ(used.diffuse.a, 0.5f) << c.material;
        EXPECT_EQ(used.alphaMode, c.mode) << c.material;
        EXPECT_FLOAT_EQ(used.alphaCutoff, c.cutoff) << c.material;
    }
}

TEST_F(Import, VertexColorsComeFromGltfsColor0AndObjsVertexLines) {
    // glTF: COLOR_0 as four floats a vertex.
    const float positions[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const float colors[3][4] = {{1, 0, 0, 1}, {0, 1, 0, 0.5f}, {0, 0, 1, 1}};
    std::string buffer(reinterpret_cast<const char*>(positions), sizeof positions);
    buffer.append(reinterpret_cast<const char*>(colors), sizeof colors);
    const std::string gltf = R"({"asset": {"version": "2.0"}, "scene": 0,
      "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "COLOR_0": 1}}]}],
      "buffers": [{"byteLength": 84, "uri": "data:application/octet-stream;base64,)" +
                             base64(buffer) + R"("}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                      {"buffer": 0, "byteOffset": 36, "byteLength": 48}],
      "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                     "min": [0, 0, 0], "max": [1, 1, 0]},
                    {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC4"}]})";
    const Mesh m = loadMesh(file("colored.gltf", gltf));
    ASSERT_EQ(m.colors.size(), 3u);
    ASSERT_EQ(m.triangles.size(), 1u);
    // (each corner's color stays with its corner)
    for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = m.triangles[0][k];
        const glm::vec3 p = m.positions[v];
        const int source = p.x > 0.5f ? 1 : p.y > 0.5f ? 2 : 0;
        EXPECT_EQ(m.colors[v], glm::vec4(colors[source][0], colors[source][1], colors[source][2],
                                         colors[source][3]))
            << k;
    }
    // OBJ's `v x y z r g b` (an extension that Assimp reads): alpha 1.
    const Mesh obj =
        loadMesh(file("colored.obj", "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n"));
    ASSERT_EQ(obj.colors.size(), 3u);
    EXPECT_EQ(obj.colors[obj.triangles[0][1]], glm::vec4(0, 1, 0, 1));
}

TEST_F(Import, GltfPhysicallyBasedMaterialsBecomeGlMaterialsByTheDocumentedMapping) {
    // metallic/roughness (import_assimp.cpp's fromPhysicallyBased), worked by hand:
    // base (0.8, 0.4, 0.2), metallic 0.5, roughness 0.5 → diffuse = base·(1 − 0.125) =
    // (0.7, 0.35, 0.175); specular = 0.04 + (base − 0.04)·0.5 = (0.42, 0.22, 0.12); α = 0.25,
    // shininess = 2/0.0625 − 2 = 30; ambient = 0.2·diffuse.
    {
        const Mesh m = loadMesh(
            file("half.gltf",
                 tetrahedronGltf("[1, 1, 1]", R"({"pbrMetallicRoughness": {"baseColorFactor":
                [0.8, 0.4, 0.2, 1], "metallicFactor": 0.5, "roughnessFactor": 0.5},
                "emissiveFactor": [0.1, 0.2, 0.3]})")));
        const Material& used = m.materials.at(m.triangleMaterials.at(0));
        const glm::vec4 diffuse(0.7f, 0.35f, 0.175f, 1), specular(0.42f, 0.22f, 0.12f, 1);
        for (int k = 0; k < 4; ++k) {
            EXPECT_NEAR(used.diffuse[k], diffuse[k], 1e-6) << k;
            EXPECT_NEAR(used.specular[k], specular[k], 1e-6) << k;
            EXPECT_NEAR(used.ambient[k], k < 3 ? 0.2f * diffuse[k] : 1.0f, 1e-6) << k;
            EXPECT_NEAR(used.emission[k], glm::vec4(0.1f, 0.2f, 0.3f, 1)[k], 1e-6) << k;
        }
        EXPECT_NEAR(used.shininess, 30.0f, 1e-4);
    }
    // glTF's defaults (metallic 1, roughness 1): a rough metal, its color mostly diffuse, its
    // specular its color, the broadest highlight GL has (1, not 0: 0 lights every face).
    {
        const Mesh m = loadMesh(
            file("default.gltf",
                 tetrahedronGltf("[1, 1, 1]", R"({"pbrMetallicRoughness": {"baseColorFactor":
                [0.2, 0.4, 0.8, 1]}})")));
        const Material& used = m.materials.at(m.triangleMaterials.at(0));
        EXPECT_NEAR(used.diffuse.b, 0.6f, 1e-6);
        EXPECT_NEAR(used.specular.b, 0.8f, 1e-6);
        EXPECT_FLOAT_EQ(used.shininess, 1.0f);
    }
    // KHR_materials_pbrSpecularGlossiness (the Khronos test box): diffuse (1, 1, 1) and specular
    // 0.2 as the file gives them; glossiness 1 is roughness 0, the sharpest GL highlight, 128.
    {
        const Mesh m = loadMesh(std::string(ASSIMP_MODELS) +
                                "/glTF2/BoxTextured-glTF-pbrSpecularGlossiness/BoxTextured.gltf");
        const Material& used = m.materials.at(m.triangleMaterials.at(0));
        EXPECT_NEAR(used.specular.r, 0.2f, 1e-6);
        EXPECT_NEAR(used.diffuse.g, 1.0f, 1e-6);
        EXPECT_FLOAT_EQ(used.shininess, 128.0f);
    }
}

}  // namespace
}  // namespace facet
