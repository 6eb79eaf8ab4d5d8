// Which side of a closed surface is out, told by the sign of its volume. The signed volume of a
// surface seen from a point o (the sum of the tetrahedra from o to each face) is
// V(o) = V(center) − (o − center)·S, S the sum of the faces' doubled area vectors: the same from
// every point when the surface is closed (S = 0), and nearly so when it has small holes (a
// model's open eye sockets). A part's winding is known when V keeps its sign from every point
// of the mesh's bounding box; the sign then says which way its faces wind seen from outside.
// Parts are the sets of triangles that share vertex positions (a union-find, no edges built:
// loading a million triangles pays a few milliseconds for it), summed in double.
#include <facet/mesh.hpp>

#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <glm/geometric.hpp>

#include "geometry/mesh_parts.hpp"
#include "geometry/volume_sums.hpp"

namespace facet {
std::size_t orientClosedParts(Mesh& mesh) {
    if (mesh.triangles.empty()) return 0;
    const VolumeFrame frame = volumeFrameOf(mesh);
    if (!frame.finite()) return 0;
    const glm::dvec3 &center = frame.center, &half = frame.half;
    auto corners = [&](const glm::uvec3& t) {
        return std::array<glm::dvec3, 3>{glm::dvec3(mesh.positions[t.x]) - center,
                                         glm::dvec3(mesh.positions[t.y]) - center,
                                         glm::dvec3(mesh.positions[t.z]) - center};
    };
    // The whole mesh first, in parallel: when together its surfaces enclose a volume wound
    // outward (most meshes), it is left as it is, and no parts are found.
    const VolumeSums whole = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 65536), VolumeSums{},
        [&](const tbb::blocked_range<std::size_t>& range, VolumeSums sums) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                const auto [a, b, c] = corners(mesh.triangles[i]);
                sums.add(a, b, c);
            }
            return sums;
        },
        [](VolumeSums x, const VolumeSums& y) {
            x.add(y);
            return x;
        });
    if (whole.sign(half) > 0) return 0;

    const MeshParts parts = partsOf(mesh);
    const std::vector<VolumeSums> sums = partVolumes(mesh, parts, center);
    std::vector<std::uint8_t> insideOut(parts.count, 0);
    bool any = false;
    for (std::uint32_t p = 0; p < parts.count; ++p) {
        insideOut[p] = sums[p].sign(half) < 0;
        any |= insideOut[p] != 0;
    }
    if (!any) return 0;
    std::size_t turned = 0;
    for (glm::uvec3& t : mesh.triangles)
        if (insideOut[parts.partOf[t.x]]) std::swap(t.y, t.z), ++turned;
    return turned;
}

bool normalsPointAgainstWinding(const Mesh& mesh) {
    if (mesh.normals.size() != mesh.positions.size() || mesh.normals.empty()) return false;
    const double agreement = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 65536), 0.0,
        [&](const tbb::blocked_range<std::size_t>& range, double sum) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                const glm::uvec3 t = mesh.triangles[i];
                const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y],
                                c = mesh.positions[t.z];
                const glm::vec3 given = mesh.normals[t.x] + mesh.normals[t.y] + mesh.normals[t.z];
                sum += glm::dot(glm::dvec3(glm::cross(b - a, c - a)), glm::dvec3(given));
            }
            return sum;
        },
        [](double x, double y) { return x + y; });
    return agreement < 0.0;
}

}  // namespace facet
