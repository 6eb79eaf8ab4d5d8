// Vertex normals: the normalized sum of area-weighted face normals (the cross product of two
// edges is twice the area times the unit normal, so summing raw cross products weights by area).
// With a smoothing angle, the faces around a vertex are grouped into fans joined across edges no
// sharper than the angle; each fan gets its own copy of the vertex and its own normal.
#include <facet/mesh.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace facet {
namespace {

glm::vec3 areaWeightedNormal(const Mesh& mesh, const glm::uvec3& t) {
    const glm::vec3& a = mesh.positions[t.x];
    const glm::vec3& b = mesh.positions[t.y];
    const glm::vec3& c = mesh.positions[t.z];
    return glm::cross(b - a, c - a);
}

glm::vec3 normalizedOrZero(glm::vec3 v) {
    float len = glm::length(v);
    return len > 0.0f && std::isfinite(len) ? v / len : glm::vec3(0.0f);
}

void smoothEverywhere(Mesh& mesh) {
    const std::size_t vertices = mesh.positions.size();
    mesh.normals.assign(vertices, glm::vec3(0.0f));
    // Vertices of one position kept apart by their colors or texture coordinates (weldPositions)
    // are one vertex to the surface's shape: each face adds to the first of its corner's
    // position, whose normal they all get.
    std::vector<std::uint32_t> first;
    if (!mesh.colors.empty() || !mesh.uvs.empty()) first = firstAtSamePosition(mesh.positions);
    auto at = [&](std::uint32_t v) { return first.empty() ? v : first[v]; };
    // The vertices split into ranges, one task each, every task walking all the triangles and
    // adding to its own vertices only: each vertex's faces are summed in the triangles' order,
    // the same bits as one pass gives, for any number of ranges.
    const std::size_t parts = std::size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
    tbb::parallel_for(std::size_t(0), parts, [&](std::size_t part) {
        const std::uint32_t low = std::uint32_t(vertices * part / parts);
        const std::uint32_t size = std::uint32_t(vertices * (part + 1) / parts) - low;
        for (const glm::uvec3& face : mesh.triangles) {
            const glm::uvec3 t(at(face.x), at(face.y), at(face.z));
            const bool mine[3] = {t.x - low < size, t.y - low < size, t.z - low < size};
            if (!(mine[0] || mine[1] || mine[2])) continue;
            const glm::vec3 n = areaWeightedNormal(mesh, face);
            for (int k = 0; k < 3; ++k)
                if (mine[k]) mesh.normals[t[k]] += n;
        }
        for (std::uint32_t v = low; v < low + size; ++v)
            mesh.normals[v] = normalizedOrZero(mesh.normals[v]);
    });
    for (std::size_t v = 0; v < first.size(); ++v) mesh.normals[v] = mesh.normals[first[v]];
}

// Union-find over the corners of the faces around one vertex.
struct Fans {
    std::vector<std::uint32_t> parent;
    std::uint32_t find(std::uint32_t i) {
        while (parent[i] != i) i = parent[i] = parent[parent[i]];
        return i;
    }
    void join(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};

void smoothWithinAngle(Mesh& mesh, float smoothAngleDeg) {
    const std::size_t vertexCount = mesh.positions.size();
    const std::size_t triangleCount = mesh.triangles.size();
    std::vector<glm::vec3> faceWeighted(triangleCount), faceUnit(triangleCount);
    for (std::size_t f = 0; f < triangleCount; ++f) {
        faceWeighted[f] = areaWeightedNormal(mesh, mesh.triangles[f]);
        faceUnit[f] = normalizedOrZero(faceWeighted[f]);
    }
    // Vertices of one position kept apart by their colors or texture coordinates are one vertex
    // to the surface's shape: corners are grouped by position (the first vertex there), and
    // faces around it meet across an edge when they share a second position.
    std::vector<std::uint32_t> firstAt;
    if (!mesh.colors.empty() || !mesh.uvs.empty()) firstAt = firstAtSamePosition(mesh.positions);
    auto at = [&](std::uint32_t v) { return firstAt.empty() ? v : firstAt[v]; };
    // Corners grouped by position (CSR layout): corner c = 3 * face + k.
    std::vector<std::uint32_t> start(vertexCount + 1, 0);
    for (const glm::uvec3& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) ++start[at(t[k]) + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    std::vector<std::uint32_t> corners(triangleCount * 3), fill(start.begin(), start.end() - 1);
    for (std::size_t f = 0; f < triangleCount; ++f)
        for (int k = 0; k < 3; ++k)
            corners[fill[at(mesh.triangles[f][k])]++] = std::uint32_t(3 * f + k);

    const float cosLimit = std::cos(glm::radians(smoothAngleDeg));
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec4> colors;
    std::vector<glm::vec2> uvs;
    std::vector<glm::uvec3> triangles = mesh.triangles;
    Fans fans;
    std::vector<glm::vec3> fanNormal;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> made;  // (fan, vertex) → new vertex
    for (std::size_t v = 0; v < vertexCount; ++v) {
        const std::uint32_t first = start[v], count = start[v + 1] - start[v];
        if (count == 0) continue;
        fans.parent.resize(count);
        std::iota(fans.parent.begin(), fans.parent.end(), 0u);
        // Two faces around v share an edge when they share a second position besides v's.
        for (std::uint32_t i = 0; i < count; ++i) {
            const std::uint32_t fi = corners[first + i] / 3;
            for (std::uint32_t j = i + 1; j < count; ++j) {
                const std::uint32_t fj = corners[first + j] / 3;
                bool sharesEdge = false;
                for (int a = 0; a < 3; ++a)
                    for (int b = 0; b < 3; ++b)
                        sharesEdge |= at(mesh.triangles[fi][a]) != v &&
                                      at(mesh.triangles[fi][a]) == at(mesh.triangles[fj][b]);
                if (sharesEdge && glm::dot(faceUnit[fi], faceUnit[fj]) >= cosLimit) fans.join(i, j);
            }
        }
        // Each fan's normal the area-weighted sum over it; one new vertex per fan and vertex of
        // the file at this position (its color and coordinates kept), with the fan's normal.
        fanNormal.assign(count, glm::vec3(0.0f));
        for (std::uint32_t i = 0; i < count; ++i)
            fanNormal[fans.find(i)] += faceWeighted[corners[first + i] / 3];
        made.clear();
        for (std::uint32_t i = 0; i < count; ++i) {
            const std::uint32_t root = fans.find(i);
            const std::uint32_t corner = corners[first + i];
            const std::uint32_t source = mesh.triangles[corner / 3][corner % 3];
            const std::uint64_t key = std::uint64_t(root) << 32 | source;
            auto found = std::find_if(made.begin(), made.end(),
                                      [&](const auto& m) { return m.first == key; });
            if (found == made.end()) {
                made.emplace_back(key, std::uint32_t(positions.size()));
                found = made.end() - 1;
                positions.push_back(mesh.positions[source]);
                normals.push_back(fanNormal[root]);
                if (!mesh.colors.empty()) colors.push_back(mesh.colors[source]);
                if (!mesh.uvs.empty()) uvs.push_back(mesh.uvs[source]);
            }
            triangles[corner / 3][corner % 3] = found->second;
        }
    }
    for (glm::vec3& n : normals) n = normalizedOrZero(n);
    mesh.positions = std::move(positions);
    mesh.normals = std::move(normals);
    if (!mesh.colors.empty()) mesh.colors = std::move(colors);
    if (!mesh.uvs.empty()) mesh.uvs = std::move(uvs);
    mesh.triangles = std::move(triangles);
}

}  // namespace

glm::vec3 faceNormal(const Mesh& mesh, std::size_t triangle) {
    return normalizedOrZero(areaWeightedNormal(mesh, mesh.triangles[triangle]));
}

void prepareNormals(Mesh& mesh, const NormalOptions& options) {
    const bool haveNormals = mesh.normals.size() == mesh.positions.size() && !mesh.normals.empty();
    if (!haveNormals || options.recompute) {
        weldPositions(mesh);
        if (options.smoothAngleDeg >= 180.0f)
            smoothEverywhere(mesh);
        else
            smoothWithinAngle(mesh, std::max(options.smoothAngleDeg, 0.0f));
    }
}

}  // namespace facet
