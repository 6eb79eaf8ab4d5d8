#include "geometry/mesh_parts.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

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
    using Sums = std::vector<VolumeSums>;
    auto addTriangles = [&](std::size_t begin, std::size_t end, Sums& sums) {
        for (std::size_t i = begin; i != end; ++i) {
            const glm::uvec3 t = mesh.triangles[i];
            sums[parts.partOf[t.x]].add(glm::dvec3(mesh.positions[t.x]) - center,
                                        glm::dvec3(mesh.positions[t.y]) - center,
                                        glm::dvec3(mesh.positions[t.z]) - center);
        }
    };
    // A few parts (most meshes: one): summed in parallel, each task into its own array, split
    // alike for any number of threads (the signs of the sums decide what is turned or culled).
    // 1M triangles: 9 ms on one thread.
    constexpr std::uint32_t kParallelUpTo = 64;
    if (parts.count > kParallelUpTo) {
        Sums sums(parts.count);
        addTriangles(0, mesh.triangles.size(), sums);
        return sums;
    }
    return tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 65536), Sums(parts.count),
        [&](const tbb::blocked_range<std::size_t>& range, Sums sums) {
            addTriangles(range.begin(), range.end(), sums);
            return sums;
        },
        [](Sums a, const Sums& b) {
            for (std::size_t p = 0; p < a.size(); ++p) a[p].add(b[p]);
            return a;
        });
}

}  // namespace facet
