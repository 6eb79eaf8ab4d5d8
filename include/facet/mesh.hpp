// A triangle mesh as facet renders it: shared vertices (position, normal), indexed triangles,
// and a material per triangle.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <facet/material.hpp>

namespace facet {

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    glm::vec3 center() const { return 0.5f * (min + max); }
};

// A sphere holding every vertex: centered on the bounding box, reaching the farthest vertex
// (for a sphere mesh, the sphere itself; the box's half-diagonal would be √3 times too big).
struct BoundingSphere {
    glm::vec3 center{0.0f};
    float radius = 0.0f;
};

struct Mesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;  // one per position, or empty until computed
    // Vertex colors, RGBA in [0, 1]: one per position, or empty. Drawn as GL draws them under
    // glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE): each vertex's color is its
    // material's ambient and diffuse (and the diffuse alpha, the alpha lighting gives).
    std::vector<glm::vec4> colors;
    // Texture coordinates (s, t): one per position, or empty. GL's convention, as OBJ's and
    // Assimp's: t = 0 at the image's bottom row (glTF's v runs the other way; its importer turns
    // it). A material's texture (Material::texture) is drawn only where they are.
    std::vector<glm::vec2> uvs;
    std::vector<glm::uvec3> triangles;             // counter-clockwise seen from the front
    std::vector<std::uint32_t> triangleMaterials;  // index into materials, one per triangle
    std::vector<Material> materials;               // at least one once loaded
    bool materialsFromFile = false;                // false when the file named no material
    // Bump after changing the mesh in place (positions, triangles or their materials): what a
    // Renderer keeps per mesh (its edges) is kept by the mesh's identity and this version, and
    // is built again only when either changes.
    std::uint64_t version = 0;

    std::size_t triangleCount() const { return triangles.size(); }
};

Bounds computeBounds(const Mesh& mesh);

// Turns every closed (or nearly closed) part of the mesh — triangles joined by shared vertex
// positions — that is wound inside out, clockwise seen from outside by the sign of its volume,
// the right way round, and returns how many triangles it turned. Open parts, and parts too flat
// for their volume to have a sign, are left as they are: nothing says which side of them is out.
std::size_t orientClosedParts(Mesh& mesh);
// Whether the mesh's normals mostly point against its winding (the area-weighted sum of the
// faces' agreement is negative): a surface lit from its other side.
bool normalsPointAgainstWinding(const Mesh& mesh);
BoundingSphere computeBoundingSphere(const Mesh& mesh);

// Throws facet::Error when the mesh's arrays disagree: an index past the vertices, a material
// index past the materials, a count of normals or triangle materials that is neither zero nor
// one per vertex or triangle. The renderer checks every mesh it is given.
void validateMesh(const Mesh& mesh);

// Normals the way a renderer of record does them. When the mesh has no normals (or
// `smoothAngleDeg` is given), positions that repeat are welded first, then each vertex gets the
// normalized sum of the area-weighted normals of the faces around it — but only across edges
// whose dihedral angle is at most `smoothAngleDeg`: vertices on sharper edges are split so that
// each side keeps its own normal. 180 smooths everything.
struct NormalOptions {
    bool recompute = false;  // ignore normals from the file
    float smoothAngleDeg = 180.0f;
};
void prepareNormals(Mesh& mesh, const NormalOptions& options);

// Merges vertices at exactly the same position (STL repeats every corner) and drops normals.
void weldPositions(Mesh& mesh);

// For each vertex, the lowest index of a vertex at exactly the same position (itself if none):
// what welding would merge, without changing the mesh.
std::vector<std::uint32_t> firstAtSamePosition(const std::vector<glm::vec3>& positions);

// Unit normal of a triangle, counter-clockwise front; zero for a degenerate one.
glm::vec3 faceNormal(const Mesh& mesh, std::size_t triangle);

// A unit sphere (radius 1, center 0) as a subdivided icosahedron with exact normals.
Mesh makeSphere(int subdivisions);

}  // namespace facet
