// What the importers make of real and hand-written files beyond their geometry: materials as
// GL would light them, and the checks that refuse what Assimp lets through.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <facet/error.hpp>
#include <facet/io.hpp>

namespace facet {
namespace {

namespace fs = std::filesystem;

class Import : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("facet_import_" + std::to_string(::getpid()));
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string file(const std::string& name, const std::string& content) {
        const fs::path p = dir_ / name;
        std::ofstream(p, std::ios::binary) << content;
        return p.string();
    }

    fs::path dir_;
};

const std::string kModels = ASSIMP_MODELS;

// A triangle of `material` from the file `mtl`.
std::string objWith(const std::string& mtl, const std::string& material) {
    return "mtllib " + mtl + "\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl " + material + "\nf 1 2 3\n";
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

}  // namespace
}  // namespace facet
