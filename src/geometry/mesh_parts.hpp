// A mesh's parts: the sets of triangles joined by shared vertex positions (files split vertices
// at seams, or repeat every corner), found by a union-find with no edges built, and each part's
// signed volume (geometry/volume_sums.hpp). What tells which parts of a mesh are wound inside
// out (orientClosedParts) and whether all of them wind alike (solidClosureOf, by index).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include <facet/mesh.hpp>

#include "geometry/volume_sums.hpp"

namespace facet {

struct MeshParts {
    std::vector<std::uint32_t> partOf;  // per vertex, numbered from 0 by its lowest vertex
    std::uint32_t count = 0;
};

// Parts joined by shared positions, or (cheaper: no weld) by shared vertex indices alone.
enum class PartsBy { position, index };
MeshParts partsOf(const Mesh& mesh, PartsBy by = PartsBy::position);

// Each part's volume sums, its corners taken relative to `center`, summed in double.
std::vector<VolumeSums> partVolumes(const Mesh& mesh, const MeshParts& parts,
                                    const glm::dvec3& center);

}  // namespace facet
