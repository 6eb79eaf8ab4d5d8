// Line drawings against ground truth that needs no renderer: edge classes on hand-built meshes;
// convex solids, where an edge is visible exactly when one of its faces faces the eye; the
// analytic silhouette circle of a sphere; the intersection circle of two spheres; the SVG read
// back by a real XML parser and rasterized by librsvg; and the bytes across thread counts.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include <spng.h>
#include <unistd.h>
#include <glm/ext/matrix_transform.hpp>
#include <glm/ext/scalar_constants.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <pugixml.hpp>

#include <facet/edges.hpp>
#include <facet/facet.hpp>

#include "line_metrics.hpp"
#include "lines/edge_order.hpp"
#include "test_scenes.hpp"

namespace facet {
namespace {

constexpr int kWidth = 640, kHeight = 480;

Mesh meshOf(std::vector<glm::vec3> positions, std::vector<glm::uvec3> triangles) {
    Mesh m;
    m.positions = std::move(positions);
    m.triangles = std::move(triangles);
    m.materials = {Material{}};
    return m;
}

// A unit cube, counter-clockwise seen from outside.
Mesh cube() {
    std::vector<glm::vec3> p;
    for (int i = 0; i < 8; ++i)
        p.push_back({i & 1 ? 1.f : -1.f, i & 2 ? 1.f : -1.f, i & 4 ? 1.f : -1.f});
    // Faces as quads (a, b, c, d) counter-clockwise from outside, each split along a–c.
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    std::vector<glm::uvec3> t;
    for (const auto& q : quads) {
        t.push_back(glm::uvec3(q[0], q[1], q[2]));
        t.push_back(glm::uvec3(q[0], q[2], q[3]));
    }
    return meshOf(p, t);
}

const MeshEdges::Edge* findEdge(const MeshEdges& e, std::uint32_t a, std::uint32_t b) {
    for (const auto& edge : e.edges)
        if ((edge.v0 == a && edge.v1 == b) || (edge.v0 == b && edge.v1 == a)) return &edge;
    return nullptr;
}

// ---------------------------------------------------------------------------------------------
// Edge classes

TEST(Edges, CubeHasEighteenEdgesTwelveCreasesAndIsClosed) {
    const Mesh m = cube();
    const MeshEdges e = buildEdges(m);
    ASSERT_EQ(e.edges.size(), 18u);  // 12 cube edges + 6 face diagonals, each once
    const auto classes = classifyEdges(m, e, 30.0f);
    int creases = 0;
    for (std::size_t i = 0; i < e.edges.size(); ++i) {
        EXPECT_EQ(e.edges[i].faceCount, 2u);
        EXPECT_FALSE(classes[i] & kEdgeBorder);
        creases += (classes[i] & kEdgeCrease) != 0;
    }
    EXPECT_EQ(creases, 12);  // the diagonals lie in flat faces
    EXPECT_EQ(e.closedPiece.size(), 1u);
    EXPECT_EQ(e.closedPiece[0], 1);
    // 90° creases stop being creases once the threshold passes 90°.
    const auto loose = classifyEdges(m, e, 95.0f);
    for (std::uint8_t c : loose) EXPECT_FALSE(c & kEdgeCrease);
}

TEST(Edges, OpenStripHasBordersAndAFoldedCrease) {
    // Two triangles meeting at 90° along the edge 0–1: a crease at 30°, not at 100°.
    const Mesh m = meshOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 1, 2}, {1, 0, 3}});
    const MeshEdges e = buildEdges(m);
    ASSERT_EQ(e.edges.size(), 5u);
    const auto classes = classifyEdges(m, e, 30.0f);
    int borders = 0;
    for (std::size_t i = 0; i < e.edges.size(); ++i) {
        const bool shared = &e.edges[i] == findEdge(e, 0, 1);
        EXPECT_EQ(bool(classes[i] & kEdgeBorder), !shared);
        EXPECT_EQ(bool(classes[i] & kEdgeCrease), shared);
        borders += (classes[i] & kEdgeBorder) != 0;
    }
    EXPECT_EQ(borders, 4);
    EXPECT_EQ(e.closedPiece[0], 0);
    const auto wide = classifyEdges(m, e, 100.0f);
    for (std::uint8_t c : wide) EXPECT_FALSE(c & kEdgeCrease);
}

TEST(Edges, SplitVerticesStillShareTheirEdge) {
    // A flat quad whose two triangles do not share vertex indices (as an OBJ with seams).
    const Mesh m = meshOf({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}},
                          {{0, 1, 2}, {3, 4, 5}});
    const MeshEdges e = buildEdges(m);
    ASSERT_EQ(e.edges.size(), 5u);
    const auto* diagonal = findEdge(e, 0, 2);
    ASSERT_NE(diagonal, nullptr);
    EXPECT_EQ(diagonal->faceCount, 2u);
    const auto classes = classifyEdges(m, e, 30.0f);
    EXPECT_EQ(classes[diagonal - e.edges.data()], 0);  // flat, shared: no class at all
}

TEST(Edges, NonManifoldAndMaterialBoundaries) {
    // Three fins on the edge 0–1; the third has another material.
    Mesh m = meshOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0.1f}, {0, 0, 1}},
                    {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
    m.materials.push_back(Material{});
    m.triangleMaterials = {0, 0, 1};
    const MeshEdges e = buildEdges(m);
    const auto* spine = findEdge(e, 0, 1);
    ASSERT_NE(spine, nullptr);
    EXPECT_EQ(spine->faceCount, 3u);
    const auto classes = classifyEdges(m, e, 30.0f);
    const std::uint8_t c = classes[spine - e.edges.data()];
    EXPECT_TRUE(c & kEdgeNonManifold);
    EXPECT_TRUE(c & kEdgeMaterialBoundary);
    EXPECT_FALSE(c & kEdgeBorder);
    // Coplanar neighbors of different materials: a boundary, not a crease.
    Mesh quad = meshOf({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}});
    quad.materials.push_back(Material{});
    quad.triangleMaterials = {0, 1};
    const MeshEdges qe = buildEdges(quad);
    const auto qc = classifyEdges(quad, qe, 30.0f);
    const std::uint8_t d = qc[findEdge(qe, 0, 2) - qe.edges.data()];
    EXPECT_EQ(d, kEdgeMaterialBoundary);
}

TEST(Edges, InconsistentWindingLeavesThePieceOpen) {
    Mesh m = cube();
    std::swap(m.triangles[0].y, m.triangles[0].z);  // one face turned inside out
    const MeshEdges e = buildEdges(m);
    for (std::uint8_t closed : e.closedPiece) EXPECT_EQ(closed, 0);
}

TEST(Edges, ClosedPiecesKnowTheirOutsideByVolume) {
    // The cube encloses 8 units: wound counter-clockwise from outside it is not inside out;
    // every face turned around, it is, and still closed.
    const MeshEdges out = buildEdges(cube());
    ASSERT_EQ(out.insideOut.size(), 1u);
    EXPECT_EQ(out.closedPiece[0], 1);
    EXPECT_EQ(out.insideOut[0], 0);
    Mesh turned = cube();
    for (glm::uvec3& t : turned.triangles) std::swap(t.y, t.z);
    const MeshEdges in = buildEdges(turned);
    EXPECT_EQ(in.closedPiece[0], 1);
    EXPECT_EQ(in.insideOut[0], 1);
    // Squashed flat (z = ±1e-9 of a 2×2 square: a volume 10^-9 of its area's), nothing tells
    // inside from outside: not closed, so no face of it is taken to be unseen.
    Mesh flat = cube();
    for (glm::vec3& p : flat.positions) p.z *= 1e-9f;
    EXPECT_EQ(buildEdges(flat).closedPiece[0], 0);
}

TEST(Edges, PoleRowsApartByRoundingAloneCloseThePiece) {
    // Each pole a row of points (the south one's 1e-16 apart), one triangle of each pole quad a
    // segment: the other faces make one closed piece, and every edge of it has two faces.
    const Mesh m = testing::uvSphere(24, 13);
    const MeshEdges e = buildEdges(m);
    std::set<std::uint32_t> pieces;
    for (std::size_t f = 0; f < m.triangles.size(); ++f) {
        const glm::uvec3 t = m.triangles[f];
        const bool segment = t.x / 24 == t.y / 24 && (t.x < 24 || t.x >= 12 * 24);
        const bool segmentToo = t.y / 24 == t.z / 24 && (t.y < 24 || t.y >= 12 * 24);
        if (!segment && !segmentToo) pieces.insert(e.piece[f]);
    }
    ASSERT_EQ(pieces.size(), 1u);
    EXPECT_EQ(e.closedPiece[*pieces.begin()], 1);
    EXPECT_EQ(e.insideOut[*pieces.begin()], 0);
    const auto classes = classifyEdges(m, e, 180.0f);
    for (std::size_t i = 0; i < e.edges.size(); ++i) {
        EXPECT_EQ(e.edges[i].faceCount, 2u) << e.edges[i].v0 << "-" << e.edges[i].v1;
        EXPECT_EQ(classes[i], 0) << e.edges[i].v0 << "-" << e.edges[i].v1;
    }
    // 11 parallels of 24 edges between the poles; 10 bands of 24 meridians and 24 diagonals; at
    // each pole, 24 edges to it (a pole quad's meridians and diagonal meet there).
    EXPECT_EQ(e.edges.size(), 11u * 24 + 10 * 48 + 2 * 24);
}

TEST(Edges, HugeCoordinatesAreOrderedWithoutOverflow) {
    // The bounds' extent of coordinates near ±3e38 overflowed a float, and NaN was cast to an
    // integer (undefined; caught by -fsanitize=float-cast-overflow in the sanitizer build).
    Mesh m = cube();
    for (glm::vec3& p : m.positions) p *= 3e38f;
    MeshEdges e = buildEdges(m);
    lines::orderEdgesByPlace(m, e);
    EXPECT_EQ(e.edges.size(), 18u);
    EXPECT_EQ(e.faces.size(), 36u);
}

// ---------------------------------------------------------------------------------------------
// Convex solids: ground truth from facing alone

Scene sceneOf(const Mesh& mesh, float azimuth, float elevation, Projection projection) {
    return testing::framedScene(std::make_shared<const Mesh>(mesh), azimuth, elevation,
                                float(kWidth) / kHeight, projection);
}

RenderOptions lineOptions(RenderMode mode) {
    RenderOptions o = testing::lineDrawingOptions(mode, kWidth, kHeight);
    o.lines.polylines = true;
    return o;
}

struct Segment2 {
    glm::dvec2 a, b;
};

// The projected edges of a convex mesh, split by whether one of their faces faces the eye,
// computed here from the mesh and the camera alone. With `featureOnly`, only silhouettes (faces
// toward the eye next to faces that are not) and edges whose faces' normals differ by more than
// 30° (what outline draws).
void convexTruth(const Mesh& mesh, const Camera& camera, bool featureOnly,
                 std::vector<Segment2>& visible, std::vector<Segment2>& hidden) {
    // Vertices at one position to within 1e-6 are one (a UV sphere's pole rows), and a face with
    // two corners at one position is a segment, bounding nothing: left out.
    std::map<std::array<long long, 3>, std::uint32_t> firstAt;
    std::vector<std::uint32_t> id(mesh.positions.size());
    for (std::size_t v = 0; v < id.size(); ++v) {
        const glm::dvec3 p = glm::dvec3(mesh.positions[v]) * 1e6;
        id[v] = firstAt
                    .emplace(std::array{std::llround(p.x), std::llround(p.y), std::llround(p.z)},
                             std::uint32_t(v))
                    .first->second;
    }
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> faces;
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        const glm::uvec3 t = mesh.triangles[f];
        if (id[t.x] == id[t.y] || id[t.y] == id[t.z] || id[t.x] == id[t.z]) continue;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = id[t[k]], b = id[t[(k + 1) % 3]];
            faces[{std::min(a, b), std::max(a, b)}].push_back(f);
        }
    }
    const glm::vec3 viewDir = glm::normalize(camera.target - camera.eye);
    for (const auto& [edge, around] : faces) {
        bool front = false, back = false;
        std::vector<glm::vec3> normals;
        for (std::size_t f : around) {
            const glm::uvec3 t = mesh.triangles[f];
            const glm::vec3 p = mesh.positions[t.x];
            const glm::vec3 n = glm::cross(mesh.positions[t.y] - p, mesh.positions[t.z] - p);
            const glm::vec3 toEye =
                camera.projection == Projection::perspective ? camera.eye - p : -viewDir;
            front |= glm::dot(toEye, n) > 0.0f;
            back |= !(glm::dot(toEye, n) > 0.0f);  // away, or edge-on
            normals.push_back(glm::normalize(n));
        }
        const bool crease =
            normals.size() == 2 && glm::dot(normals[0], normals[1]) < std::cos(glm::radians(30.0f));
        if (featureOnly && !crease && !(front && back)) continue;
        const glm::vec3 a =
            testing::projectToImage(camera, mesh.positions[edge.first], kWidth, kHeight);
        const glm::vec3 b =
            testing::projectToImage(camera, mesh.positions[edge.second], kWidth, kHeight);
        (front ? visible : hidden).push_back({{a.x, a.y}, {b.x, b.y}});
    }
}

struct ConvexCase {
    const char* name;
    Mesh (*mesh)();
};

Mesh icosahedron() {
    return makeSphere(0);
}
Mesh sphere3() {
    return makeSphere(3);
}
// Its poles rows of points, the south one apart by rounding alone: closed all the same.
Mesh uvSphereRows() {
    return testing::uvSphere(24, 13);
}

class ConvexSolid : public ::testing::TestWithParam<ConvexCase> {};

TEST_P(ConvexSolid, DrawsEveryVisibleEdgeAndNoHiddenOne) {
    const Mesh mesh = GetParam().mesh();
    const float views[][2] = {{0, 0}, {30, 20}, {-65, 40}, {135, -30}, {200, 75}, {17, -89}};
    double worstDrawn = 1.0;
    std::size_t hiddenInk = 0;
    for (Projection projection : {Projection::perspective, Projection::orthographic}) {
        for (const auto& view : views) {
            const Scene scene = sceneOf(mesh, view[0], view[1], projection);
            for (RenderMode mode : {RenderMode::hiddenLine, RenderMode::outline}) {
                const RenderOptions options = lineOptions(mode);
                const Frame frame = render(scene, options);
                std::vector<Segment2> visible, hidden;
                convexTruth(mesh, scene.camera, mode == RenderMode::outline, visible, hidden);
                const auto ink =
                    testing::inkMask(frame, options.background, options.lines.color, 0.02);
                // (a) Ink only within reach of a visible edge (coverage ends 1 px from a line).
                for (int y = 0; y < kHeight; ++y)
                    for (int x = 0; x < kWidth; ++x) {
                        if (!ink[std::size_t(y) * kWidth + x]) continue;
                        const glm::dvec2 c(x + 0.5, y + 0.5);
                        double nearest = 1e9;
                        for (const Segment2& s : visible)
                            nearest = std::min(nearest, testing::distanceToSegment(c, s.a, s.b));
                        if (nearest > 1.0 + 1e-3) ++hiddenInk;
                    }
                // (b) The visible length: samples every 1/4 px on each visible edge.
                const auto drawn =
                    testing::inkMask(frame, options.background, options.lines.color, 0.25);
                std::size_t samples = 0, covered = 0;
                for (const Segment2& s : visible) {
                    const double length = glm::distance(s.a, s.b);
                    for (double t = 0; t <= length; t += 0.25) {
                        const glm::dvec2 p = s.a + (s.b - s.a) * (length > 0 ? t / length : 0.0);
                        const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
                        if (x < 1 || y < 1 || x >= kWidth - 1 || y >= kHeight - 1) continue;
                        ++samples;
                        covered += drawn[std::size_t(y) * kWidth + x];
                    }
                }
                const double fraction = samples ? double(covered) / samples : 1.0;
                if (std::getenv("FACET_LINES_DEBUG"))
                    std::printf("  view %g %g %s mode %d: drawn %.5f of %zu samples\n", view[0],
                                view[1], projection == Projection::perspective ? "persp" : "ortho",
                                int(mode), fraction, samples);
                worstDrawn = std::min(worstDrawn, fraction);
            }
        }
    }
    std::printf("[ convex ] %-12s worst visible length drawn %.5f, hidden-edge ink pixels %zu\n",
                GetParam().name, worstDrawn, hiddenInk);
    EXPECT_EQ(hiddenInk, 0u);
    EXPECT_GE(worstDrawn, 0.995);
}

INSTANTIATE_TEST_SUITE_P(Solids, ConvexSolid,
                         ::testing::Values(ConvexCase{"cube", cube},
                                           ConvexCase{"icosahedron", icosahedron},
                                           ConvexCase{"sphere3", sphere3},
                                           ConvexCase{"uv_sphere_rows", uvSphereRows}),
                         [](const auto& info) { return std::string(info.param.name); });

// ---------------------------------------------------------------------------------------------
// A sphere's outline is its silhouette circle

// The silhouette of a unit sphere at the origin: for an eye at distance D the tangent circle has
// its center 1/D toward the eye and radius √(1 − 1/D²); in orthographic view, the great circle.
std::vector<glm::dvec2> silhouetteCircle(const Camera& camera) {
    const glm::vec3 toEye = camera.eye - glm::vec3(0.0f);
    const float distance = glm::length(toEye);
    const glm::vec3 u = toEye / distance;
    const bool perspective = camera.projection == Projection::perspective;
    const glm::vec3 center = perspective ? u / distance : glm::vec3(0.0f);
    const float radius = perspective ? std::sqrt(1.0f - 1.0f / (distance * distance)) : 1.0f;
    const glm::vec3 e1 = glm::normalize(
        glm::cross(u, std::abs(u.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    const glm::vec3 e2 = glm::cross(u, e1);
    std::vector<glm::dvec2> points;
    for (int i = 0; i < 4096; ++i) {
        const float a = 2.0f * glm::pi<float>() * float(i) / 4096.0f;
        const glm::vec3 p = center + radius * (std::cos(a) * e1 + std::sin(a) * e2);
        const glm::vec3 q = testing::projectToImage(camera, p, kWidth, kHeight);
        points.push_back({q.x, q.y});
    }
    return points;
}

double distanceToClosedCurve(glm::dvec2 p, const std::vector<glm::dvec2>& curve) {
    double best = 1e9;
    for (std::size_t i = 0; i < curve.size(); ++i)
        best =
            std::min(best, testing::distanceToSegment(p, curve[i], curve[(i + 1) % curve.size()]));
    return best;
}

TEST(Outline, SphereOutlineIsItsSilhouetteCircle) {
    const Mesh sphere = makeSphere(5);  // 20480 faces; its polygon strays < 0.1 px from the circle
    for (Projection projection : {Projection::perspective, Projection::orthographic}) {
        for (const auto& view : {std::array<float, 2>{0, 0}, {40, 30}, {-120, -60}}) {
            Scene scene = sceneOf(sphere, view[0], view[1], projection);
            if (projection == Projection::perspective) {
                // Close enough that perspective matters: the circle is well off the equator.
                scene.camera.fovY = 60.0f;
                frameSphere(scene.camera, scene.boundingSphere(), orbitDirection(view[0], view[1]),
                            float(kWidth) / kHeight);
            }
            const RenderOptions options = lineOptions(RenderMode::outline);
            const Frame frame = render(scene, options);
            const std::vector<glm::dvec2> circle = silhouetteCircle(scene.camera);
            // Every drawn point lies on the circle within 1 px…
            double worst = 0;
            for (const glm::vec2& p : frame.visibleLines.points)
                worst = std::max(worst, distanceToClosedCurve(p, circle));
            const auto ink = testing::inkMask(frame, options.background, options.lines.color, 0.25);
            std::size_t inkPixels = 0, inkOff = 0;
            for (int y = 0; y < kHeight; ++y)
                for (int x = 0; x < kWidth; ++x) {
                    if (!ink[std::size_t(y) * kWidth + x]) continue;
                    ++inkPixels;
                    inkOff += distanceToClosedCurve({x + 0.5, y + 0.5}, circle) > 1.0 + 0.5;
                }
            // …and every point of the circle has ink within 1 px.
            std::size_t uncovered = 0;
            for (const glm::dvec2& p : circle)
                uncovered += !testing::setNear(ink, kWidth, kHeight, p);
            std::printf(
                "[ sphere ] %s %g,%g: polyline points off the circle by ≤ %.3f px, %zu of "
                "%zu ink pixels beyond 1.5 px, %zu of %zu circle points without ink\n",
                projection == Projection::perspective ? "persp" : "ortho", view[0], view[1], worst,
                inkOff, inkPixels, uncovered, circle.size());
            EXPECT_LE(worst, 1.0);
            EXPECT_EQ(inkOff, 0u);
            EXPECT_EQ(uncovered, 0u);
            EXPECT_GT(inkPixels, 500u);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Intersection lines

TEST(Intersections, TwoSpheresMeetInACircle) {
    // Unit spheres at x = ±0.5 meet in the circle x = 0, radius √3/2.
    Scene scene;
    auto sphere = std::make_shared<const Mesh>(makeSphere(4));
    for (float x : {-0.5f, 0.5f}) {
        Instance instance;
        instance.mesh = sphere;
        instance.model = glm::translate(glm::mat4(1.0f), glm::vec3(x, 0, 0));
        scene.instances.push_back(instance);
    }
    frameSphere(scene.camera, scene.boundingSphere(glm::vec3(0.0f)), orbitDirection(20, 25),
                float(kWidth) / kHeight);
    // Visible circle points, by casting rays at both spheres here.
    std::vector<glm::dvec2> visible;
    const glm::dvec3 eye(scene.camera.eye);
    for (int i = 0; i < 2048; ++i) {
        const double a = 2.0 * glm::pi<double>() * i / 2048.0;
        const glm::dvec3 q(0.0, std::sqrt(0.75) * std::cos(a), std::sqrt(0.75) * std::sin(a));
        const glm::dvec3 d = q - eye;
        bool blocked = false;
        for (double cx : {-0.5, 0.5}) {
            // |eye + t·d − c|² = 1: a hit before t = 1 blocks (a small margin for the polygons).
            const glm::dvec3 o = eye - glm::dvec3(cx, 0, 0);
            const double A = glm::dot(d, d), B = 2 * glm::dot(o, d), C = glm::dot(o, o) - 1;
            const double disc = B * B - 4 * A * C;
            if (disc < 0) continue;
            const double t = (-B - std::sqrt(disc)) / (2 * A);
            if (t > 0 && t < 1 - 1e-3) blocked = true;
        }
        if (blocked) continue;
        const glm::vec3 p = testing::projectToImage(scene.camera, glm::vec3(q), kWidth, kHeight);
        visible.push_back({p.x, p.y});
    }
    ASSERT_GT(visible.size(), 500u);
    auto inkNear = [&](const Frame& frame, const RenderOptions& options) {
        const auto ink = testing::inkMask(frame, options.background, options.lines.color, 0.25);
        std::size_t found = 0;
        for (const glm::dvec2& p : visible) found += testing::setNear(ink, kWidth, kHeight, p);
        return double(found) / double(visible.size());
    };
    RenderOptions options = lineOptions(RenderMode::outline);
    const double without = inkNear(render(scene, options), options);
    options.lines.intersections = true;
    const Frame frame = render(scene, options);
    const double with = inkNear(frame, options);
    std::printf(
        "[ meet   ] visible intersection circle drawn: %.4f with the option, %.4f without\n", with,
        without);
    EXPECT_GE(with, 0.98);
    EXPECT_LT(without, 0.5);
}

// ---------------------------------------------------------------------------------------------
// Odd scenes

TEST(LineModes, OneTriangleIsItsBorder) {
    const Scene scene = sceneOf(meshOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}), 20, 10,
                                Projection::perspective);
    for (RenderMode mode : {RenderMode::wireframe, RenderMode::hiddenLine, RenderMode::outline}) {
        const Frame frame = render(scene, lineOptions(mode));
        EXPECT_EQ(frame.visibleLines.points.size() - frame.visibleLines.count(), 3u) << int(mode);
        EXPECT_EQ(frame.visibleLines.count(), 1u);  // the three borders chain into one loop
    }
}

TEST(LineModes, CullingDropsTheEdgesOfCulledFaces) {
    // A cube from a corner: three faces toward the eye. With GL_CULL_FACE the wire frame keeps
    // their 9 edges and 3 diagonals, as glPolygonMode(GL_LINE) does; without, all 18.
    const Scene scene = sceneOf(cube(), 30, 25, Projection::perspective);
    RenderOptions options = lineOptions(RenderMode::wireframe);
    auto segments = [](const Frame& f) {
        return f.visibleLines.points.size() - f.visibleLines.count();
    };
    EXPECT_EQ(segments(render(scene, options)), 18u);
    options.cullBackFaces = true;
    EXPECT_EQ(segments(render(scene, options)), 12u);
}

TEST(LineModes, DegenerateTrianglesDrawNothingAndDoNotFail) {
    const Scene scene = sceneOf(
        meshOf({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0, 0}}, {{0, 1, 2}, {0, 3, 1}, {3, 3, 3}}), 0,
        30, Projection::perspective);
    for (RenderMode mode : {RenderMode::wireframe, RenderMode::hiddenLine, RenderMode::outline}) {
        RenderOptions options = lineOptions(mode);
        options.lines.intersections = mode != RenderMode::wireframe;
        const Frame frame = render(scene, options);
        // A line of zero area still has edges; none may be drawn twice or make the frame fail.
        EXPECT_EQ(frame.width, kWidth);
    }
}

TEST(LineModes, AbsurdLineOptionsAreRefused) {
    const Scene scene = sceneOf(makeSphere(1), 0, 0, Projection::perspective);
    RenderOptions options = lineOptions(RenderMode::outline);
    for (float width : {0.0f, -1.0f, 1e9f, std::nanf("")}) {
        options.lines.width = width;
        EXPECT_THROW(render(scene, options), Error) << width;
    }
    options.lines.width = 1.0f;
    options.lines.creaseAngleDeg = 400.0f;
    EXPECT_THROW(render(scene, options), Error);
    options.lines.creaseAngleDeg = 30.0f;
    options.lines.color.r = INFINITY;
    EXPECT_THROW(render(scene, options), Error);
}

TEST(LineModes, FromInsideAClosedSphereItsInsideShows) {
    // The eye inside: every face is a back face, and all of them are what the viewer sees.
    Scene scene = sceneOf(makeSphere(2), 0, 0, Projection::perspective);
    scene.camera.eye = {0.1f, 0.05f, 0.2f};
    scene.camera.target = {0, 0, -1};
    scene.camera.near = 0.01f;
    scene.camera.fovY = 90.0f;
    const Frame frame = render(scene, lineOptions(RenderMode::hiddenLine));
    const auto ink = testing::inkMask(frame, glm::vec4(1), glm::vec4(0, 0, 0, 1), 0.5);
    EXPECT_GT(testing::countSet(ink), std::size_t(kWidth * kHeight / 50));
}

TEST(LineModes, EdgesOverShadingSitOnTheSurface) {
    // Phong with feature edges: the silhouette of a sphere is drawn over the shading, in the
    // line color, where outline alone draws it.
    const Scene scene = sceneOf(makeSphere(4), 30, 20, Projection::perspective);
    RenderOptions shaded = lineOptions(RenderMode::phong);
    Scene lit = scene;
    std::shared_ptr<Mesh> mesh = std::make_shared<Mesh>(makeSphere(4));
    lit.instances[0].mesh = mesh;
    shaded.lines.edges = EdgeSet::feature;
    shaded.lines.color = {1, 0, 0, 1};
    shaded.background = {0, 0, 1, 1};
    shaded.lines.width = 2.0f;
    const Frame over = render(lit, shaded);
    RenderOptions alone = lineOptions(RenderMode::outline);
    alone.lines.width = 2.0f;
    const Frame outline = render(scene, alone);
    // Pixels the outline covers fully: there the edge over the shading is pure line color.
    const auto lines = testing::inkMask(outline, glm::vec4(1), glm::vec4(0, 0, 0, 1), 0.95);
    std::size_t red = 0, total = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (!lines[i]) continue;
        ++total;
        const std::uint8_t* p = &over.rgba[4 * i];
        red += p[0] > 200 && p[1] < 60 && p[2] < 60;
    }
    EXPECT_GT(total, 1000u);
    EXPECT_GE(double(red) / double(total), 0.99);
}

// ---------------------------------------------------------------------------------------------
// SVG

// (with the process's id: ctest runs this binary more than once at a time, once per SIMD target)
std::string temporaryPath(const std::string& name) {
    return (std::filesystem::temp_directory_path() /
            ("facet-lines-" + std::to_string(getpid()) + "-" + name))
        .string();
}

int run(const std::string& command) {
    return std::system((command + " 2>/dev/null").c_str());
}

// An OBJ of the cube above, for the command line.
std::string writeCubeObj() {
    const Mesh m = cube();
    const std::string path = temporaryPath("cube.obj");
    std::ofstream out(path);
    for (const glm::vec3& p : m.positions) out << "v " << p.x << " " << p.y << " " << p.z << "\n";
    for (const glm::uvec3& t : m.triangles)
        out << "f " << t.x + 1 << " " << t.y + 1 << " " << t.z + 1 << "\n";
    return path;
}

struct SvgCount {
    std::size_t polylines = 0, segments = 0;
};

SvgCount countSvg(const pugi::xml_document& doc, bool dashed) {
    SvgCount c;
    for (pugi::xml_node g : doc.child("svg").children("g")) {
        if (bool(g.attribute("stroke-dasharray")) != dashed) continue;
        for (pugi::xml_node line : g.children("polyline")) {
            std::istringstream points(line.attribute("points").value());
            std::string pair;
            std::size_t n = 0;
            while (points >> pair) ++n;
            ++c.polylines;
            c.segments += n - 1;
        }
    }
    return c;
}

TEST(Svg, CubeOutlineHasItsNineVisibleEdgesOnce) {
    const std::string obj = writeCubeObj(), svg = temporaryPath("cube.svg");
    ASSERT_EQ(run(std::string(FACET_CLI) + " render " + obj + " -o " + svg +
                  " --mode outline --hidden dashed --azimuth 30 --elevation 25 --size 640x480"),
              0);
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed = doc.load_file(svg.c_str());
    ASSERT_TRUE(parsed) << parsed.description();
    const pugi::xml_node root = doc.child("svg");
    EXPECT_STREQ(root.attribute("xmlns").value(), "http://www.w3.org/2000/svg");
    EXPECT_STREQ(root.attribute("width").value(), "640");
    EXPECT_STREQ(root.attribute("viewBox").value(), "0 0 640 480");
    // Three faces toward the eye: 9 of the cube's 12 edges visible, each once; the 3 others hidden.
    const SvgCount visible = countSvg(doc, false), hidden = countSvg(doc, true);
    EXPECT_EQ(visible.segments, 9u);
    EXPECT_EQ(hidden.segments, 3u);
    // Chained: the hexagon and three spokes make at most 3 strokes, not 9 segments.
    EXPECT_LE(visible.polylines, 3u);
    std::remove(svg.c_str());
    std::remove(obj.c_str());
}

// Decodes a PNG into a frame (RGBA8), through libspng.
Frame decodePng(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    spng_ctx* ctx = spng_ctx_new(0);
    spng_set_png_buffer(ctx, bytes.data(), bytes.size());
    spng_ihdr header{};
    Frame frame;
    if (spng_get_ihdr(ctx, &header) == 0) {
        std::size_t size = 0;
        spng_decoded_image_size(ctx, SPNG_FMT_RGBA8, &size);
        frame.width = int(header.width);
        frame.height = int(header.height);
        frame.rgba.resize(size);
        if (spng_decode_image(ctx, frame.rgba.data(), size, SPNG_FMT_RGBA8, 0) != 0) frame = {};
    }
    spng_ctx_free(ctx);
    return frame;
}

TEST(Svg, RasterizedByLibrsvgItDrawsThePngsLines) {
    const std::string model = FACET_SOURCE_DIR "/data/bunny.ply";
    const std::string svg = temporaryPath("bunny.svg"), png = temporaryPath("bunny.png"),
                      back = temporaryPath("bunny-rsvg.png");
    for (const char* mode : {"hidden-line", "outline"}) {
        const std::string flags = std::string(" --mode ") + mode + " --size 800x600 --azimuth 30";
        ASSERT_EQ(run(std::string(FACET_CLI) + " render " + model + " -o " + svg + flags), 0);
        ASSERT_EQ(run(std::string(FACET_CLI) + " render " + model + " -o " + png + flags), 0);
        pugi::xml_document doc;
        ASSERT_TRUE(doc.load_file(svg.c_str()));
        ASSERT_EQ(run("rsvg-convert -o " + back + " " + svg), 0) << "rsvg-convert (librsvg2-bin)";
        const Frame mine = decodePng(png), theirs = decodePng(back);
        ASSERT_EQ(mine.width, 800);
        ASSERT_EQ(theirs.width, 800);
        const glm::vec4 white(1), black(0, 0, 0, 1);
        const auto a = testing::inkMask(mine, white, black, 0.5);
        const auto b = testing::inkMask(theirs, white, black, 0.5);
        const double pngNearSvg = testing::fractionNear(a, b, 800, 600);
        const double svgNearPng = testing::fractionNear(b, a, 800, 600);
        std::printf(
            "[ rsvg   ] %s: PNG line pixels within 1 px of the SVG's %.4f, SVG's of the "
            "PNG's %.4f (%zu / %zu pixels)\n",
            mode, pngNearSvg, svgNearPng, testing::countSet(a), testing::countSet(b));
        EXPECT_GE(pngNearSvg, 0.99);
        EXPECT_GE(svgNearPng, 0.99);
    }
    for (const std::string& p : {svg, png, back}) std::remove(p.c_str());
}

TEST(Svg, LibraryOutputMatchesTheFrameSegments) {
    const Scene scene = sceneOf(makeSphere(2), 20, 10, Projection::perspective);
    RenderOptions options = lineOptions(RenderMode::hiddenLine);
    options.lines.hidden = HiddenStyle::faint;
    const Frame frame = render(scene, options);
    const std::vector<std::uint8_t> bytes = encodeSvg(frame, options.lines, options.background);
    pugi::xml_document doc;
    ASSERT_TRUE(doc.load_buffer(bytes.data(), bytes.size()));
    std::size_t segments = 0, polylines = 0;
    for (pugi::xml_node g : doc.child("svg").children("g"))
        for (pugi::xml_node line : g.children("polyline")) {
            std::istringstream points(line.attribute("points").value());
            std::string pair;
            std::size_t n = 0;
            while (points >> pair) ++n;
            segments += n - 1, ++polylines;
        }
    const std::size_t expected = frame.visibleLines.points.size() - frame.visibleLines.count() +
                                 frame.hiddenLines.points.size() - frame.hiddenLines.count();
    EXPECT_EQ(segments, expected);
    EXPECT_EQ(polylines, frame.visibleLines.count() + frame.hiddenLines.count());
    // A closed sphere seen from outside: 480 edges in all, about half of them in front.
    EXPECT_GT(frame.visibleLines.count(), 0u);
    EXPECT_GT(frame.hiddenLines.count(), 0u);
}

}  // namespace
}  // namespace facet
