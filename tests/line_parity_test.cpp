// Line drawings against OpenGL: facet's wire frame and hidden-line images beside the same
// drawings made by GL programs' usual means on Mesa's llvmpipe (GL_LINES; for hidden lines the
// depth-only fill pushed back by glPolygonOffset(1, 1), then the lines with GL_LEQUAL).
// GL's lines are aliased, one pixel per column (or row); facet's are antialiased, so a facet
// line pixel is one with at least half the line's ink. The bar, both ways within 1 pixel
// (Chebyshev): ≥ 97% of facet's line pixels near GL's, ≥ 95% of GL's near facet's (the
// polygon-offset trick itself drops and leaks lines, which is what the lower figure allows).
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <memory>

#include <facet/facet.hpp>

#include "gl_reference.hpp"
#include "line_metrics.hpp"
#include "test_scenes.hpp"

namespace facet {
namespace {

constexpr int kWidth = 640, kHeight = 480;

std::shared_ptr<const Mesh> load(const std::string& path) {
    return std::make_shared<const Mesh>(loadMesh(path));
}

std::string models(const char* relative) {
    return std::string(ASSIMP_MODELS) + "/" + relative;
}

Scene framed(std::shared_ptr<const Mesh> mesh, float azimuth, float elevation,
             Projection projection = Projection::perspective) {
    return testing::framedScene(std::move(mesh), azimuth, elevation, float(kWidth) / kHeight,
                                projection);
}

// The mesh with every triangle wound the other way: a closed surface turned inside out, as
// some files store theirs.
std::shared_ptr<const Mesh> insideOut(std::shared_ptr<const Mesh> mesh) {
    Mesh flipped = *mesh;
    for (glm::uvec3& t : flipped.triangles) std::swap(t.y, t.z);
    flipped.normals.clear();
    return std::make_shared<const Mesh>(std::move(flipped));
}

Scene mirrored(Scene scene) {
    scene.instances[0].model = glm::mat4(glm::vec4(-1, 0, 0, 0), glm::vec4(0, 1, 0, 0),
                                         glm::vec4(0, 0, 1, 0), glm::vec4(0, 0, 0, 1));
    return scene;
}

struct LineCase {
    const char* name;
    std::function<Scene()> scene;
};

const LineCase kCases[] = {
    {"bunny", [] { return framed(load(FACET_SOURCE_DIR "/data/bunny.ply"), 30, 20); }},
    {"bunny_back", [] { return framed(load(FACET_SOURCE_DIR "/data/bunny.ply"), 200, -10); }},
    {"wuson", [] { return framed(load(models("OBJ/WusonOBJ.obj")), -40, 10); }},
    {"spider_obj", [] { return framed(load(models("OBJ/spider.obj")), 20, 35); }},
    {"spider_stl_ortho",
     [] {
         return framed(load(models("STL/Spider_binary.stl")), 60, 25, Projection::orthographic);
     }},
    {"sphere", [] { return framed(std::make_shared<const Mesh>(makeSphere(3)), 10, 20); }},
    // CAD tessellation: long slivers seen edge-on along every cylinder; a visibility margin
    // grown from the slopes of a line's own faces once let hidden lines through here.
    {"engine",
     [] {
         return framed(load(models("glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb")), 250,
                       25);
     }},
    {"terrain_3ds", [] { return framed(load(models("3DS/fels.3ds")), 150, 30); }},
    // Winding not to be trusted: closed meshes wound clockwise (which once drew their hidden
    // edges: the shortcut for the back of closed pieces took the winding's word for which
    // side is out), a mirroring instance transform, and a file's mirroring nodes.
    {"bunny_inside_out",
     [] { return framed(insideOut(load(FACET_SOURCE_DIR "/data/bunny.ply")), 30, 20); }},
    // (Assimp's OFF reader read this one inside out; facet's own reads it as the file says.)
    {"wuson_off", [] { return framed(load(models("OFF/Wuson.off")), 120, 30); }},
    {"sphere_mirrored",
     [] { return mirrored(framed(std::make_shared<const Mesh>(makeSphere(3)), 10, 20)); }},
    {"bunny_mirrored_inside_out",
     [] { return mirrored(framed(insideOut(load(FACET_SOURCE_DIR "/data/bunny.ply")), 0, 20)); }},
    {"fbx_mirroring_nodes",
     [] { return framed(load(models("FBX/cubes_with_mirroring_and_pivot.fbx")), 20, 30); }},
    {"boxes_3ds", [] { return framed(load(models("3DS/test1.3ds")), 15, 25); }},
};

testing::GlReference& gl() {
    static testing::GlReference reference;
    return reference;
}

struct Agreement {
    double facetNearGl, glNearFacet;  // within 1 pixel
    double facetOnGl, glOnFacet;      // on the very pixel, for the record
    std::size_t facetPixels, glPixels;
};

Agreement compare(const Scene& scene, RenderMode mode, RenderMode glMode) {
    const RenderOptions options = testing::lineDrawingOptions(mode, kWidth, kHeight);
    const Frame mine = render(scene, options);
    const Frame theirs = gl().renderLines(scene, options, glMode != RenderMode::wireframe);
    const auto a = testing::inkMask(mine, options.background, options.lines.color, 0.5);
    const auto b = testing::inkMask(theirs, options.background, options.lines.color, 0.5);
    return {testing::fractionNear(a, b, kWidth, kHeight),
            testing::fractionNear(b, a, kWidth, kHeight),
            testing::fractionNear(a, b, kWidth, kHeight, 0),
            testing::fractionNear(b, a, kWidth, kHeight, 0),
            testing::countSet(a),
            testing::countSet(b)};
}

class LineParity : public ::testing::TestWithParam<LineCase> {};

void print(const char* what, const char* name, const Agreement& r) {
    std::printf(
        "[ %-6s ] %-18s within 1 px: facet near GL %.4f, GL near facet %.4f; same pixel: "
        "%.3f, %.3f (%zu / %zu pixels)\n",
        what, name, r.facetNearGl, r.glNearFacet, r.facetOnGl, r.glOnFacet, r.facetPixels,
        r.glPixels);
}

// The bar, for a drawing facet and GL both make.
void expectAgreement(const char* what, const LineCase& c, RenderMode mode) {
    const Agreement r = compare(c.scene(), mode, mode);
    print(what, c.name, r);
    EXPECT_GE(r.facetNearGl, 0.97);
    EXPECT_GE(r.glNearFacet, 0.95);
    EXPECT_GT(r.facetPixels, 1000u);
}

TEST_P(LineParity, WireframeMatchesGlLines) {
    expectAgreement("wire", GetParam(), RenderMode::wireframe);
}

TEST_P(LineParity, HiddenLineMatchesGlTwoPass) {
    expectAgreement("hidden", GetParam(), RenderMode::hiddenLine);
}

// The comparison tells drawings apart: a wire frame is far from GL's hidden-line image.
TEST_P(LineParity, MeasureSeesHiddenLines) {
    const Agreement r = compare(GetParam().scene(), RenderMode::wireframe, RenderMode::hiddenLine);
    print("w vs h", GetParam().name, r);
    EXPECT_LT(r.facetNearGl, 0.9);
}

INSTANTIATE_TEST_SUITE_P(Scenes, LineParity, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace facet
