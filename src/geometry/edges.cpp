// Edge adjacency by sorting: every triangle side becomes a (low, high) position pair; sorting the
// pairs brings the sides of one edge together. Faces are then joined into pieces across edges
// shared by exactly two faces wound opposite ways; a piece with no other kind of edge is closed.
#include <facet/edges.hpp>

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "geometry/disjoint_sets.hpp"
#include "geometry/snapped_positions.hpp"
#include "geometry/volume_sums.hpp"

namespace facet {
namespace {

// A triangle side, in the bucket of its lower position index.
struct Side {
    std::uint32_t high;  // the higher position index
    std::uint32_t face;  // << 1 | 1 when the face runs from high to low
    bool operator<(const Side& o) const { return high != o.high ? high < o.high : face < o.face; }
};

// Tells each closed piece's outside by the sign of the volume it encloses (VolumeSums: positive
// when the faces wind counter-clockwise seen from outside, as GL's front faces do). A closed
// piece whose volume is too small for its sign to mean anything (flat, folded onto itself) is
// not treated as closed: nothing is known of its inside.
void orientClosedPieces(const Mesh& mesh, const VolumeFrame& frame, MeshEdges& edges) {
    const std::size_t pieceCount = edges.closedPiece.size();
    edges.insideOut.assign(pieceCount, 0);
    if (std::find(edges.closedPiece.begin(), edges.closedPiece.end(), 1) == edges.closedPiece.end())
        return;
    const glm::dvec3 &center = frame.center, &half = frame.half;
    std::vector<VolumeSums> sums(pieceCount);
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        const std::uint32_t piece = edges.piece[f];
        if (!edges.closedPiece[piece]) continue;
        const glm::uvec3 t = mesh.triangles[f];
        sums[piece].add(glm::dvec3(mesh.positions[t.x]) - center,
                        glm::dvec3(mesh.positions[t.y]) - center,
                        glm::dvec3(mesh.positions[t.z]) - center);
    }
    for (std::size_t p = 0; p < pieceCount; ++p) {
        if (!edges.closedPiece[p]) continue;
        const int sign = sums[p].sign(half);
        edges.closedPiece[p] = sign != 0;
        edges.insideOut[p] = sign < 0;
    }
}

}  // namespace

MeshEdges buildEdges(const Mesh& mesh) {
    MeshEdges out;
    const VolumeFrame frame = volumeFrameOf(mesh);
    out.welded = firstInSameCell(mesh.positions, PositionSnap::of(frame));
    const std::size_t faceCount = mesh.triangles.size();
    // Faces with two corners at one position: a segment, bounding nothing. Their sides are
    // edges to draw, but neither close an edge nor keep it open (a UV sphere's poles are rows
    // of them, each on an edge two real faces close).
    std::vector<std::uint8_t> segment(faceCount);
    for (std::size_t f = 0; f < faceCount; ++f) {
        const glm::uvec3& t = mesh.triangles[f];
        const std::uint32_t a = out.welded[t.x], b = out.welded[t.y], c = out.welded[t.z];
        segment[f] = a == b || b == c || a == c;
    }
    // Sides bucketed by their low end (a counting sort: vertex indices are dense), then each
    // small bucket sorted, gives the same order as sorting all sides by (low, high, face).
    std::vector<std::uint32_t> bucketStart(mesh.positions.size() + 1, 0);
    for (std::size_t f = 0; f < faceCount; ++f) {
        const glm::uvec3& t = mesh.triangles[f];
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t from = out.welded[t[k]], to = out.welded[t[(k + 1) % 3]];
            if (from != to) ++bucketStart[std::min(from, to) + 1];
        }
    }
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) bucketStart[v + 1] += bucketStart[v];
    std::vector<Side> sides(bucketStart.back());
    {
        std::vector<std::uint32_t> fill(bucketStart.begin(), bucketStart.end() - 1);
        for (std::size_t f = 0; f < faceCount; ++f) {
            const glm::uvec3& t = mesh.triangles[f];
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t from = out.welded[t[k]], to = out.welded[t[(k + 1) % 3]];
                if (from == to) continue;
                sides[fill[std::min(from, to)]++] = {std::max(from, to),
                                                     std::uint32_t(f) << 1 | (from > to ? 1u : 0u)};
            }
        }
    }
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.positions.size(), 8192),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t v = range.begin(); v != range.end(); ++v)
                              std::sort(sides.begin() + bucketStart[v],
                                        sides.begin() + bucketStart[v + 1]);
                      });

    DisjointSets pieces(faceCount);
    std::vector<std::uint32_t> openEdgeFace;  // the faces of every edge that cannot close a piece
    out.faces.reserve(sides.size());
    out.edges.reserve(sides.size() / 2 + 1);
    for (std::uint32_t low = 0; low < mesh.positions.size(); ++low) {
        const std::size_t bucketEnd = bucketStart[low + 1];
        for (std::size_t i = bucketStart[low]; i < bucketEnd;) {
            std::size_t j = i;
            while (j < bucketEnd && sides[j].high == sides[i].high) ++j;
            MeshEdges::Edge e;
            e.v0 = low;
            e.v1 = sides[i].high;
            // Closed: two sides of faces that are not segments, of two faces, run opposite ways.
            std::size_t real = 0, first = i, second = i;
            for (std::size_t s = i; s < j; ++s) {
                if (segment[sides[s].face >> 1]) continue;
                (real == 0 ? first : second) = s;
                ++real;
            }
            const bool closes = real == 2 && sides[first].face >> 1 != sides[second].face >> 1 &&
                                (sides[first].face & 1) != (sides[second].face & 1);
            if (closes) pieces.join(sides[first].face >> 1, sides[second].face >> 1);
            // The edge's faces: its segments only when it has no other (they hide nothing and
            // turn no way: neither a line's owners, nor what makes it a silhouette or a border).
            e.firstFace = std::uint32_t(out.faces.size());
            std::uint32_t last = UINT32_MAX;
            for (std::size_t s = i; s < j; ++s) {
                const std::uint32_t face = sides[s].face >> 1;
                if (segment[face] && real > 0) continue;
                if (face != last) out.faces.push_back(face);  // a face folded onto itself: once
                last = face;
            }
            e.faceCount = std::uint32_t(out.faces.size() - e.firstFace);
            for (std::size_t s = i; s < j; ++s)
                if (!closes || segment[sides[s].face >> 1])
                    openEdgeFace.push_back(sides[s].face >> 1);
            out.edges.push_back(e);
            i = j;
        }
    }
    // Number the pieces in order of their lowest face (each root is its lowest face).
    out.piece.resize(faceCount);
    for (std::size_t f = 0; f < faceCount; ++f) {
        const std::uint32_t root = pieces.find(std::uint32_t(f));
        if (root == f) {
            out.piece[f] = std::uint32_t(out.closedPiece.size());
            out.closedPiece.push_back(1);
        } else {
            out.piece[f] = out.piece[root];
        }
    }
    for (std::uint32_t f : openEdgeFace) out.closedPiece[out.piece[f]] = 0;
    orientClosedPieces(mesh, frame, out);
    return out;
}

std::vector<std::uint8_t> classifyEdges(const Mesh& mesh, const MeshEdges& edges,
                                        float creaseAngleDeg) {
    constexpr std::size_t kGrain = 16384;
    constexpr std::uint32_t kAllPairsUpTo = 16;  // faces on one edge compared pair by pair
    std::vector<glm::vec3> normal(mesh.triangles.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, normal.size(), kGrain),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t f = range.begin(); f != range.end(); ++f)
                              normal[f] = faceNormal(mesh, f);
                      });
    const float cosCrease = std::cos(glm::radians(std::clamp(creaseAngleDeg, 0.0f, 180.0f)));
    const bool perTriangleMaterials = mesh.triangleMaterials.size() == mesh.triangles.size();

    std::vector<std::uint8_t> classes(edges.edges.size(), 0);
    auto classify = [&](const MeshEdges::Edge& e) {
        const std::uint32_t* faces = &edges.faces[e.firstFace];
        std::uint8_t c = 0;
        if (e.faceCount == 1) c |= kEdgeBorder;
        if (e.faceCount > 2) c |= kEdgeNonManifold;
        // Every pair on an ordinary edge; against the first face past kAllPairsUpTo (such an
        // edge is drawn as non-manifold anyway, and all pairs would cost the square).
        const std::uint32_t firsts = e.faceCount <= kAllPairsUpTo ? e.faceCount : 1;
        for (std::uint32_t a = 0; a < firsts; ++a) {
            for (std::uint32_t b = a + 1; b < e.faceCount; ++b) {
                const glm::vec3 &na = normal[faces[a]], &nb = normal[faces[b]];
                // A degenerate face has no normal and says nothing about the angle.
                const bool bothNormals = glm::dot(na, na) > 0.0f && glm::dot(nb, nb) > 0.0f;
                if (bothNormals && glm::dot(na, nb) < cosCrease) c |= kEdgeCrease;
                if (perTriangleMaterials &&
                    mesh.triangleMaterials[faces[a]] != mesh.triangleMaterials[faces[b]])
                    c |= kEdgeMaterialBoundary;
            }
        }
        return c;
    };
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, edges.edges.size(), kGrain),
                      [&](const tbb::blocked_range<std::size_t>& range) {
                          for (std::size_t i = range.begin(); i != range.end(); ++i)
                              classes[i] = classify(edges.edges[i]);
                      });
    return classes;
}

}  // namespace facet
