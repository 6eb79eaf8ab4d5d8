#include "geometry/closed_surface.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "geometry/mesh_parts.hpp"
#include "geometry/snapped_positions.hpp"
#include "geometry/volume_sums.hpp"

namespace facet {
namespace {

struct PositionKey {
    std::uint64_t h1, h2;  // two independent hashes of the position's bits
};

PositionKey keyOf(glm::vec3 p) {
    // + 0: −0 and 0 are one position.
    const std::uint64_t x = std::bit_cast<std::uint32_t>(p.x + 0.0f);
    const std::uint64_t y = std::bit_cast<std::uint32_t>(p.y + 0.0f);
    const std::uint64_t z = std::bit_cast<std::uint32_t>(p.z + 0.0f);
    const std::uint64_t xy = x | (y << 32);
    return {splitMix64(splitMix64(xy) ^ z),
            splitMix64(splitMix64(xy + 0x9e3779b97f4a7c15ull) ^ (z << 7) ^ 0x632be59bd9b4e019ull)};
}

struct Sums {
    std::uint64_t h1 = 0, h2 = 0;  // Σ hash(a → b) − hash(b → a), wrapping
    VolumeSums volume;

    void addEdge(const PositionKey& a, const PositionKey& b) {
        // An ordered pair's hash: the mixer is a bijection, so (a, b) and (b, a) differ.
        h1 += splitMix64(a.h1 * 0x9e3779b97f4a7c15ull + b.h1) -
              splitMix64(b.h1 * 0x9e3779b97f4a7c15ull + a.h1);
        h2 += splitMix64(a.h2 * 0xd6e8feb86659fd93ull + b.h2) -
              splitMix64(b.h2 * 0xd6e8feb86659fd93ull + a.h2);
    }
    void add(const Sums& o) {
        h1 += o.h1, h2 += o.h2;
        volume.add(o.volume);
    }
};

// A corner's two hashes, of its snapped position's cell (geometry/snapped_positions.hpp).
struct SnappedKey {
    std::uint64_t u, v;
};

SnappedKey snappedKeyOf(std::uint64_t cell) {
    const std::uint64_t u = splitMix64(cell);
    return {u, splitMix64(u ^ 0x632be59bd9b4e019ull)};
}

// The directed edges' sums over snapped corners: an edge a → b adds u(a)·v(b) − u(b)·v(a), which
// b → a takes away again (its own reverse when both ends snap together), so the sums vanish for a
// surface closed by snapped positions. Per triangle, u(a)·(v(b) − v(c)) + u(b)·(v(c) − v(a)) +
// u(c)·(v(a) − v(b)); the second sum with the roles of the hashes changed and one turned.
struct SnappedSums {
    std::uint64_t h1 = 0, h2 = 0;

    void addTriangle(const SnappedKey& a, const SnappedKey& b, const SnappedKey& c) {
        h1 += a.u * (b.v - c.v) + b.u * (c.v - a.v) + c.u * (a.v - b.v);
        const std::uint64_t ra = std::rotl(a.u, 29), rb = std::rotl(b.u, 29),
                            rc = std::rotl(c.u, 29);
        h2 += a.v * (rb - rc) + b.v * (rc - ra) + c.v * (ra - rb);
    }
    void add(const SnappedSums& o) { h1 += o.h1, h2 += o.h2; }
};

}  // namespace

Closure closureOf(const Mesh& mesh) {
    if (mesh.triangles.empty()) return Closure::open;
    const VolumeFrame frame = volumeFrameOf(mesh);
    if (!frame.finite()) return Closure::open;
    const glm::dvec3 &center = frame.center, &half = frame.half;
    // Deterministic: the volume's sum, in double, is the same for any number of threads.
    const Sums sums = tbb::parallel_deterministic_reduce(
        tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 16384), Sums{},
        [&](const tbb::blocked_range<std::size_t>& range, Sums s) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                const glm::uvec3 t = mesh.triangles[i];
                const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y],
                                c = mesh.positions[t.z];
                const PositionKey ka = keyOf(a), kb = keyOf(b), kc = keyOf(c);
                s.addEdge(ka, kb), s.addEdge(kb, kc), s.addEdge(kc, ka);
                s.volume.add(glm::dvec3(a) - center, glm::dvec3(b) - center,
                             glm::dvec3(c) - center);
            }
            return s;
        },
        [](Sums x, const Sums& y) {
            x.add(y);
            return x;
        });
    if (sums.h1 != 0 || sums.h2 != 0) return Closure::open;
    const int sign = sums.volume.sign(half);
    return sign > 0 ? Closure::outward : sign < 0 ? Closure::inward : Closure::open;
}

Closure solidClosureOf(const Mesh& mesh) {
    if (mesh.triangles.empty()) return Closure::open;
    const VolumeFrame frame = volumeFrameOf(mesh);
    const PositionSnap snap = PositionSnap::of(frame);
    if (snap.scale == 0) return Closure::open;  // no finite extent
    const glm::dvec3 &center = frame.center, &half = frame.half;
    // Each vertex's hashes first (a vertex is the corner of about six triangles), then the
    // triangles' sums; off the grid, nothing is known.
    std::vector<SnappedKey> keys(mesh.positions.size());
    const bool onGrid = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, keys.size(), 16384), true,
        [&](const tbb::blocked_range<std::size_t>& range, bool all) {
            for (std::size_t v = range.begin(); v != range.end(); ++v) {
                const std::uint64_t cell = snap.cellOf(mesh.positions[v]);
                all &= cell != PositionSnap::kOffGrid;
                keys[v] = snappedKeyOf(cell);
            }
            return all;
        },
        [](bool a, bool b) { return a && b; });
    if (!onGrid) return Closure::open;
    // Hashes of snapped corners, not of positions welded (1M triangles: 33 ms on two threads by
    // positions): a mesh whose faces share vertices or snap together (most solids) is closed
    // when its directed edges cancel.
    const SnappedSums sums = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 16384), SnappedSums{},
        [&](const tbb::blocked_range<std::size_t>& range, SnappedSums s) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                const glm::uvec3 t = mesh.triangles[i];
                s.addTriangle(keys[t.x], keys[t.y], keys[t.z]);
            }
            return s;
        },
        [](SnappedSums x, const SnappedSums& y) {
            x.add(y);
            return x;
        });
    if (sums.h1 != 0 || sums.h2 != 0) return Closure::open;
    const std::vector<VolumeSums> parts = partVolumes(mesh, partsOf(mesh, PartsBy::index), center);
    int sign = 0;
    for (const VolumeSums& part : parts) {
        if (part.area == 0) continue;  // vertices no triangle uses, or only flat ones
        const int s = part.sign(half);
        if (s == 0 || (sign != 0 && s != sign)) return Closure::open;
        sign = s;
    }
    return sign > 0 ? Closure::outward : sign < 0 ? Closure::inward : Closure::open;
}

}  // namespace facet
