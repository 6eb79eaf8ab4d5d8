// The edges of a mesh: each undirected edge once, with the faces around it, and the classes a
// line drawing selects by (Freestyle's taxonomy: border, crease, material boundary, silhouette).
#pragma once

#include <cstdint>
#include <vector>

#include <facet/mesh.hpp>

namespace facet {

// Edges join positions, not vertex indices: a mesh split at normal or texture seams still has
// one edge where two faces meet. Positions closer than a grid of 2^-19 of the mesh's half
// extent are one (they fall in one cell of it): corners apart by rounding alone. Faces are
// listed in ascending order.
struct MeshEdges {
    struct Edge {
        std::uint32_t v0, v1;     // vertex indices (the first vertex at each position), v0 < v1
        std::uint32_t firstFace;  // into faces
        std::uint32_t faceCount;  // 1: border, 2: manifold, more: non-manifold
    };
    std::vector<Edge> edges;
    std::vector<std::uint32_t> faces;   // the faces of each edge, edge after edge
    std::vector<std::uint32_t> welded;  // per vertex: the first vertex in its cell of the grid
    // Pieces: faces joined across edges with two faces wound opposite ways (besides any
    // degenerate ones, which bound nothing and are pieces of their own). A closed piece
    // has no other kind of edge and encloses a volume; seen from outside, the faces on its
    // inside are never visible. Which side is inside is told by the sign of the volume, not
    // trusted to the winding: a file may wind a closed surface clockwise (inside out).
    std::vector<std::uint32_t> piece;       // per face: its piece, numbered from 0
    std::vector<std::uint8_t> closedPiece;  // per piece: 1 when closed
    std::vector<std::uint8_t> insideOut;    // per piece: 1 when closed and wound clockwise
                                            // seen from outside (a negative signed volume)
};

// Builds the edges of `mesh`; O(n log n) in the triangles. Degenerate triangles (two corners at
// one position) add no edge between those corners.
MeshEdges buildEdges(const Mesh& mesh);

// What an edge is, independent of the view. Silhouettes depend on the camera and are found per
// frame (one adjacent face toward the viewer, another away).
enum EdgeClass : std::uint8_t {
    kEdgeBorder = 1,            // one face
    kEdgeCrease = 2,            // the faces' normals differ by more than the crease angle
    kEdgeMaterialBoundary = 4,  // the faces have different materials
    kEdgeNonManifold = 8,       // three or more faces
};

// The view-independent classes of every edge. Creases: the angle between the two faces'
// normals is above `creaseAngleDeg` (0 makes every non-flat edge a crease); on a non-manifold
// edge, between any two of its faces (past 16 faces, between the first and each other).
std::vector<std::uint8_t> classifyEdges(const Mesh& mesh, const MeshEdges& edges,
                                        float creaseAngleDeg);

}  // namespace facet
