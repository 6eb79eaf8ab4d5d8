// Loop subdivision (Loop 1987), for making big, smooth benchmark meshes from small real ones:
// the Stanford bunny (3674 faces) subdivided 4 times has 940,544. Each pass splits every
// triangle into four; new edge points are 3/8·(ends) + 1/8·(opposite corners), old vertices
// move to (1 − nβ)·v + β·Σ neighbors with β = (5/8 − (3/8 + cos(2π/n)/4)²)/n; on borders (and
// non-manifold edges) the curve rules: edge midpoints, and 3/4·v + 1/8·(two border neighbors).
#pragma once

#include <cmath>
#include <vector>

#include <glm/ext/scalar_constants.hpp>
#include <glm/vec3.hpp>

#include <facet/edges.hpp>
#include <facet/facet.hpp>

namespace facet::bench {

inline Mesh loopSubdivide(const Mesh& in) {
    Mesh mesh = in;
    weldPositions(mesh);
    const MeshEdges edges = buildEdges(mesh);
    const std::size_t vertexCount = mesh.positions.size();

    // Which edge joins two vertices: the edge list is sorted by (v0, v1).
    auto edgeOf = [&](std::uint32_t a, std::uint32_t b) -> std::uint32_t {
        if (a > b) std::swap(a, b);
        std::size_t lo = 0, hi = edges.edges.size();
        while (lo < hi) {
            const std::size_t mid = (lo + hi) / 2;
            const auto& e = edges.edges[mid];
            if (e.v0 < a || (e.v0 == a && e.v1 < b))
                lo = mid + 1;
            else
                hi = mid;
        }
        return std::uint32_t(lo);
    };

    std::vector<glm::vec3> neighborSum(vertexCount, glm::vec3(0.0f)),
        borderSum(vertexCount, glm::vec3(0.0f));
    std::vector<int> valence(vertexCount, 0), borderCount(vertexCount, 0);
    Mesh out;
    out.positions.resize(vertexCount + edges.edges.size());
    for (std::size_t i = 0; i < edges.edges.size(); ++i) {
        const auto& e = edges.edges[i];
        const glm::vec3 a = mesh.positions[e.v0], b = mesh.positions[e.v1];
        neighborSum[e.v0] += b, neighborSum[e.v1] += a;
        ++valence[e.v0], ++valence[e.v1];
        glm::vec3 point = 0.5f * (a + b);
        if (e.faceCount == 2) {
            glm::vec3 opposite(0.0f);
            for (std::uint32_t k = 0; k < 2; ++k) {
                const glm::uvec3 t = mesh.triangles[edges.faces[e.firstFace + k]];
                for (int c = 0; c < 3; ++c)
                    if (t[c] != e.v0 && t[c] != e.v1) opposite += mesh.positions[t[c]];
            }
            point = 0.375f * (a + b) + 0.125f * opposite;
        } else {
            borderSum[e.v0] += b, borderSum[e.v1] += a;
            ++borderCount[e.v0], ++borderCount[e.v1];
        }
        out.positions[vertexCount + i] = point;
    }
    for (std::size_t v = 0; v < vertexCount; ++v) {
        const glm::vec3 p = mesh.positions[v];
        if (borderCount[v] == 2) {
            out.positions[v] = 0.75f * p + 0.125f * borderSum[v];
        } else if (borderCount[v] > 0 || valence[v] < 3) {
            out.positions[v] = p;  // a corner: kept where it is
        } else {
            const float n = float(valence[v]);
            const float c = 0.375f + 0.25f * std::cos(2.0f * glm::pi<float>() / n);
            const float beta = (0.625f - c * c) / n;
            out.positions[v] = (1.0f - n * beta) * p + beta * neighborSum[v];
        }
    }
    for (const glm::uvec3& t : mesh.triangles) {
        const std::uint32_t ab = std::uint32_t(vertexCount) + edgeOf(t.x, t.y);
        const std::uint32_t bc = std::uint32_t(vertexCount) + edgeOf(t.y, t.z);
        const std::uint32_t ca = std::uint32_t(vertexCount) + edgeOf(t.z, t.x);
        out.triangles.push_back({t.x, ab, ca});
        out.triangles.push_back({ab, t.y, bc});
        out.triangles.push_back({ca, bc, t.z});
        out.triangles.push_back({ab, bc, ca});
    }
    out.materials = {Material{}};
    return out;
}

}  // namespace facet::bench
