// Positions snapped to a grid of 2^-19 of a mesh's half extent. Corners a file leaves apart by
// rounding alone (a UV sphere's pole written as a row of points at sin(pi) = 1.2e-16 from the
// axis) fall in one cell, and no float image of the mesh tells them apart; corners in
// neighbouring cells stay apart (what is closed by the grid is closed, not the other way
// round). What tells closed surfaces (solidClosureOf) and closed pieces (buildEdges).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include <facet/mesh.hpp>

#include "geometry/volume_sums.hpp"

namespace facet {

// splitmix64's finalizer: a bijection that spreads every input bit over the output.
inline std::uint64_t splitMix64(std::uint64_t x) {
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

struct PositionSnap {
    glm::dvec3 center{0.0};
    double scale = 0;  // grid steps per unit; 0 when the mesh has no finite extent

    // The mesh's grid: about its bounds' center.
    static PositionSnap of(const VolumeFrame& frame);

    // In no cell: NaN, or beyond the grid (outside the bounds it was made for).
    static constexpr std::uint64_t kOffGrid = std::uint64_t(1) << 63;

    // The cell holding p, its three coordinates packed one-to-one in 63 bits, or kOffGrid.
    // Rounded by a conversion (std::round is a call): every coordinate within the bounds lies
    // within 2^19 steps of the center, so that offset by 2^20 it is positive, truncates to its
    // floor and fits 21 bits.
    std::uint64_t cellOf(const glm::vec3& p) const {
        constexpr double kOffset = double(1 << 20) + 0.5, kEnd = double(1 << 21);
        const double x = (double(p.x) - center.x) * scale + kOffset;
        const double y = (double(p.y) - center.y) * scale + kOffset;
        const double z = (double(p.z) - center.z) * scale + kOffset;
        if (!(x >= 0 && x < kEnd && y >= 0 && y < kEnd && z >= 0 && z < kEnd)) return kOffGrid;
        return std::uint64_t(x) | std::uint64_t(y) << 21 | std::uint64_t(z) << 42;
    }
};

// For each vertex, the lowest index of a vertex in the same cell (itself if none, or off the
// grid).
std::vector<std::uint32_t> firstInSameCell(const std::vector<glm::vec3>& positions,
                                           const PositionSnap& snap);

}  // namespace facet
