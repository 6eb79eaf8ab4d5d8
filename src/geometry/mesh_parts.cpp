#include "geometry/mesh_parts.hpp"

#include "geometry/disjoint_sets.hpp"

namespace facet {

MeshParts partsOf(const Mesh& mesh, PartsBy by) {
    DisjointSets sets(mesh.positions.size());
    if (by == PartsBy::position) {  // vertices at one position are one
        const std::vector<std::uint32_t> first = firstAtSamePosition(mesh.positions);
        for (std::size_t v = 0; v < first.size(); ++v) sets.join(std::uint32_t(v), first[v]);
    }
    for (const glm::uvec3& t : mesh.triangles) sets.join(t.x, t.y), sets.join(t.x, t.z);
    // Dense part numbers, so that sums over parts are a short array.
    MeshParts parts;
    parts.partOf.resize(mesh.positions.size());
    for (std::size_t v = 0; v < parts.partOf.size(); ++v) {
        const std::uint32_t root = sets.find(std::uint32_t(v));
        // (a root is its part's lowest vertex, so numbered before the rest)
        parts.partOf[v] = root == v ? parts.count++ : parts.partOf[root];
    }
    return parts;
}

std::vector<VolumeSums> partVolumes(const Mesh& mesh, const MeshParts& parts,
                                    const glm::dvec3& center) {
    std::vector<VolumeSums> sums(parts.count);
    for (const glm::uvec3& t : mesh.triangles)
        sums[parts.partOf[t.x]].add(glm::dvec3(mesh.positions[t.x]) - center,
                                    glm::dvec3(mesh.positions[t.y]) - center,
                                    glm::dvec3(mesh.positions[t.z]) - center);
    return sums;
}

}  // namespace facet
