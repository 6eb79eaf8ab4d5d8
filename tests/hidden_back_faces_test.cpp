// The back faces of closed surfaces that setup drops (pipeline/hidden_back_faces.hpp): dropped
// only where no eye can see them. Truth is analytic: the window depth a sphere's near or far
// side has at the image center (gluPerspective's depth, written out below), and for which meshes
// every part winds alike, built by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include <facet/facet.hpp>

#include "geometry/closed_surface.hpp"
#include "pipeline/hidden_back_faces.hpp"
#include "raster/vertex_stage.hpp"
#include "test_scenes.hpp"

namespace facet {
namespace {

constexpr int kSide = 64;

// GL's window depth of a point `distance` in front of a perspective camera (gluPerspective,
// glDepthRange(0, 1)): ndc z = (f + n)/(f − n) − 2fn / ((f − n)·distance).
float windowDepth(const Camera& c, float distance) {
    const float n = c.near, f = c.far;
    const float ndc = (f + n) / (f - n) - 2.0f * f * n / ((f - n) * distance);
    return 0.5f * ndc + 0.5f;
}

Scene sceneLookingAt(std::shared_ptr<const Mesh> mesh, glm::mat4 model, glm::vec3 eye,
                     glm::vec3 target, float near, float far) {
    Scene s;
    s.instances.push_back({std::move(mesh), model, std::nullopt});
    s.camera.eye = eye;
    s.camera.target = target;
    s.camera.near = near;
    s.camera.far = far;
    return s;
}

RenderOptions gouraud() {
    RenderOptions o;
    o.width = kSide, o.height = kSide;
    o.shading = Shading::gouraud;
    return o;
}

float centerDepth(const Scene& scene) {
    const Frame frame = render(scene, gouraud());
    return frame.depth[std::size_t(kSide / 2) * kSide + kSide / 2];
}

std::shared_ptr<Mesh> unitSphere() {
    auto mesh = std::make_shared<Mesh>(makeSphere(4));
    prepareNormals(*mesh, {});
    return mesh;
}

// The icosphere's faces lie within 0.3% inside the unit sphere toward the center pixel.
void expectDepthAtDistance(const Scene& scene, float distance, float slack) {
    const float d = centerDepth(scene);
    EXPECT_GE(d, windowDepth(scene.camera, distance - slack)) << "at distance " << distance;
    EXPECT_LE(d, windowDepth(scene.camera, distance + slack)) << "at distance " << distance;
}

TEST(HiddenBackFaces, ASphereCutOpenByTheNearPlaneShowsItsInside) {
    // The eye 1.05 from the center, the near plane 0.2 ahead: the cap toward the eye is cut
    // away, and through the hole the far side is seen from inside, its faces turned away.
    const Scene s =
        sceneLookingAt(unitSphere(), glm::mat4(1.0f), {0, 0, 1.05f}, {0, 0, 0}, 0.2f, 10.0f);
    expectDepthAtDistance(s, 2.05f, 0.01f);
}

TEST(HiddenBackFaces, AMirroredSphereShowsItsNearSide) {
    // Mirrored, its outside winds clockwise on screen: the faces dropped are GL's front faces.
    const glm::mat4 mirror = glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1));
    const Scene s = sceneLookingAt(unitSphere(), mirror, {0, 0, 4}, {0, 0, 0}, 1.0f, 10.0f);
    expectDepthAtDistance(s, 3.0f, 0.01f);
}

// A unit sphere wound outward at the origin and, apart from it, one of radius `radius` at
// `center` wound inside out: closed, with a positive volume on the whole.
std::shared_ptr<Mesh> sphereBesideInsideOutOne(glm::vec3 center, float radius) {
    auto mesh = std::make_shared<Mesh>(makeSphere(4));
    const Mesh small = makeSphere(4);
    const auto first = std::uint32_t(mesh->positions.size());
    for (const glm::vec3& p : small.positions) mesh->positions.push_back(center + radius * p);
    for (const glm::uvec3& t : small.triangles)
        mesh->triangles.push_back(glm::uvec3(t.x, t.z, t.y) + first);
    mesh->triangleMaterials.clear();
    mesh->normals.clear();
    prepareNormals(*mesh, {});
    return mesh;
}

TEST(HiddenBackFaces, APartWoundInsideOutBesideAnOutwardOneShowsItsNearSide) {
    // GL sees the small sphere's near side, whose faces wind clockwise: nothing of this mesh
    // may be dropped, though on the whole it is closed and wound outward.
    const auto mesh = sphereBesideInsideOutOne({3, 0, 0}, 0.5f);
    ASSERT_EQ(closureOf(*mesh), Closure::outward);
    const Scene s = sceneLookingAt(mesh, glm::mat4(1.0f), {3, 0, 4}, {3, 0, 0}, 1.0f, 10.0f);
    expectDepthAtDistance(s, 3.5f, 0.01f);
}

TEST(HiddenBackFaces, SolidClosureAsksEveryPartToWindAlike) {
    EXPECT_EQ(solidClosureOf(makeSphere(2)), Closure::outward);
    Mesh inward = makeSphere(2);
    for (glm::uvec3& t : inward.triangles) std::swap(t.y, t.z);
    EXPECT_EQ(solidClosureOf(inward), Closure::inward);
    EXPECT_EQ(solidClosureOf(*sphereBesideInsideOutOne({3, 0, 0}, 0.5f)), Closure::open);
    // A closed sheet of no volume (two triangles back to back) beside the sphere.
    Mesh sheet = makeSphere(2);
    const auto first = std::uint32_t(sheet.positions.size());
    for (const glm::vec3 p : {glm::vec3(3, 0, 0), glm::vec3(4, 0, 0), glm::vec3(3, 1, 0)})
        sheet.positions.push_back(p);
    sheet.triangles.push_back({first, first + 1, first + 2});
    sheet.triangles.push_back({first, first + 2, first + 1});
    EXPECT_EQ(closureOf(sheet), Closure::outward);
    EXPECT_EQ(solidClosureOf(sheet), Closure::open);
    Mesh holed = makeSphere(2);
    holed.triangles.pop_back();
    holed.triangleMaterials.pop_back();
    EXPECT_EQ(solidClosureOf(holed), Closure::open);
}

// What mark() leaves in the frame's dropFaces for a scene seen by its camera.
std::vector<std::uint8_t> marked(const Scene& scene) {
    raster::View view;
    view.view = scene.camera.viewMatrix();
    view.projection = scene.camera.projectionMatrix(1.0f);
    view.width = view.height = kSide;
    raster::DrawData draw;
    raster::runVertexStage(scene, view, gouraud(), draw);
    pipeline::HiddenBackFaces hidden;
    hidden.mark(scene, view.view, draw);
    return draw.dropFaces;
}

TEST(HiddenBackFaces, DropsTheFacesTurnedAwayOfASolidSeenWholeAndNoneElse) {
    const auto sphere = unitSphere();
    Scene s = sceneLookingAt(sphere, glm::mat4(1.0f), {0, 0, 4}, {0, 0, 0}, 1.0f, 10.0f);
    const std::vector<std::uint8_t> whole = marked(s);
    ASSERT_EQ(whole.size(), sphere->triangles.size());
    EXPECT_TRUE(std::all_of(whole.begin(), whole.end(),
                            [](std::uint8_t d) { return d == raster::kDropBackFacing; }));
    s.camera.near = 3.5f;  // cut open
    EXPECT_TRUE(marked(s).empty());
    s.camera.near = 1.0f;
    s.lightModel.twoSided = true;  // faces turned away are lit as GL lights them
    EXPECT_TRUE(marked(s).empty());
    s.lightModel.twoSided = false;
    Material glass = *findMaterial("gold");
    glass.diffuse.a = 0.5f;  // translucent: what is behind shows through
    s.instances[0].material = glass;
    EXPECT_TRUE(marked(s).empty());
    auto open = std::make_shared<Mesh>(*sphere);
    open->triangles.pop_back();
    open->triangleMaterials.pop_back();
    EXPECT_TRUE(marked(sceneLookingAt(open, glm::mat4(1.0f), {0, 0, 4}, {0, 0, 0}, 1, 10)).empty());
}

TEST(HiddenBackFaces, CornersApartByRoundingAloneCloseASolid) {
    // Neither pole's row shares a vertex index, and the south one's points are 1e-16 apart: a
    // hole no float image shows (2^-19 of the extent is the grid corners snap to).
    const Mesh rounded = testing::uvSphere(24, 13, M_PI);
    ASSERT_NE(rounded.positions[12 * 24 + 1], rounded.positions[12 * 24 + 7]);
    EXPECT_EQ(solidClosureOf(rounded), Closure::outward);
    // A hole 1e-3 across at the south pole, and one a hundred grid steps across: open.
    EXPECT_EQ(solidClosureOf(testing::uvSphere(24, 13, M_PI - 1e-3)), Closure::open);
    EXPECT_EQ(solidClosureOf(testing::uvSphere(24, 13, M_PI - 100.0 / (1 << 19))), Closure::open);
    auto mesh = std::make_shared<Mesh>(rounded);
    prepareNormals(*mesh, {});
    const std::vector<std::uint8_t> whole =
        marked(sceneLookingAt(mesh, glm::mat4(1.0f), {0, 0, 4}, {0, 0, 0}, 1.0f, 10.0f));
    ASSERT_EQ(whole.size(), mesh->triangles.size());
    EXPECT_TRUE(std::all_of(whole.begin(), whole.end(),
                            [](std::uint8_t d) { return d == raster::kDropBackFacing; }));
}

}  // namespace
}  // namespace facet
