#include "lines/edge_order.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/common.hpp>

namespace facet::lines {
namespace {

// 32 cells a side: a cell of a mesh that fills the screen is a few dozen pixels across, and
// its item-buffer rows fit in the first-level cache.
constexpr int kCellBits = 5;
constexpr std::uint32_t kCells = 1u << (3 * kCellBits);
constexpr double kTop = double((1 << kCellBits) - 1);  // the last cell's coordinate

// The kCellBits low bits of v, two zero bits after each.
std::uint32_t spreadBits(std::uint32_t v) {
    v &= (1u << kCellBits) - 1;
    v = (v | v << 8) & 0x0300F00F;
    v = (v | v << 4) & 0x030C30C3;
    v = (v | v << 2) & 0x09249249;
    return v;
}

}  // namespace

void orderEdgesByPlace(const Mesh& mesh, MeshEdges& edges) {
    if (edges.edges.empty()) return;
    // In double: the extent of coordinates near ±3e38 overflows a float.
    const Bounds bounds = computeBounds(mesh);
    const glm::dvec3 lo(bounds.min), extent = glm::dvec3(bounds.max) - lo;
    const glm::dvec3 scale(extent.x > 0 ? kTop / extent.x : 0.0,
                           extent.y > 0 ? kTop / extent.y : 0.0,
                           extent.z > 0 ? kTop / extent.z : 0.0);
    // Written so that NaN (a non-finite position) falls in cell 0 before any cast.
    auto cellCoordinate = [](double u) { return u > 0.0 ? std::uint32_t(std::min(u, kTop)) : 0u; };
    auto cellOf = [&](const glm::vec3& p) {
        const glm::dvec3 u = (glm::dvec3(p) - lo) * scale;
        return spreadBits(cellCoordinate(u.x)) | spreadBits(cellCoordinate(u.y)) << 1 |
               spreadBits(cellCoordinate(u.z)) << 2;
    };

    // A counting sort by cell, of the edges and of their faces alike. Edges come by first
    // vertex (buildEdges), so positions are read in order.
    std::vector<std::uint16_t> cell(edges.edges.size());
    std::vector<std::uint32_t> edgeAt(kCells + 1, 0), faceAt(kCells + 1, 0);
    for (std::size_t i = 0; i < edges.edges.size(); ++i) {
        const MeshEdges::Edge& e = edges.edges[i];
        cell[i] = std::uint16_t(cellOf(mesh.positions[e.v0]));
        ++edgeAt[cell[i] + 1];
        faceAt[cell[i] + 1] += e.faceCount;
    }
    for (std::uint32_t c = 0; c < kCells; ++c) {
        edgeAt[c + 1] += edgeAt[c];
        faceAt[c + 1] += faceAt[c];
    }
    std::vector<MeshEdges::Edge> ordered(edges.edges.size());
    std::vector<std::uint32_t> faces(edges.faces.size());
    for (std::size_t i = 0; i < edges.edges.size(); ++i) {
        MeshEdges::Edge e = edges.edges[i];
        std::uint32_t& face = faceAt[cell[i]];
        std::copy_n(edges.faces.begin() + e.firstFace, e.faceCount, faces.begin() + face);
        e.firstFace = face;
        face += e.faceCount;
        ordered[edgeAt[cell[i]]++] = e;
    }
    edges.edges = std::move(ordered);
    edges.faces = std::move(faces);
}

}  // namespace facet::lines
