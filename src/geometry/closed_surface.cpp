#include "geometry/closed_surface.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "geometry/mesh_parts.hpp"
#include "geometry/volume_sums.hpp"

namespace facet {
namespace {

// splitmix64's finalizer: a bijection that spreads every input bit over the output.
std::uint64_t mix(std::uint64_t x) {
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

struct PositionKey {
    std::uint64_t h1, h2;  // two independent hashes of the position's bits
};

PositionKey keyOf(glm::vec3 p) {
    // + 0: −0 and 0 are one position.
    const std::uint64_t x = std::bit_cast<std::uint32_t>(p.x + 0.0f);
    const std::uint64_t y = std::bit_cast<std::uint32_t>(p.y + 0.0f);
    const std::uint64_t z = std::bit_cast<std::uint32_t>(p.z + 0.0f);
    const std::uint64_t xy = x | (y << 32);
    return {mix(mix(xy) ^ z),
            mix(mix(xy + 0x9e3779b97f4a7c15ull) ^ (z << 7) ^ 0x632be59bd9b4e019ull)};
}

struct Sums {
    std::uint64_t h1 = 0, h2 = 0;  // Σ hash(a → b) − hash(b → a), wrapping
    VolumeSums volume;

    void addEdge(const PositionKey& a, const PositionKey& b) {
        // An ordered pair's hash: the mixer is a bijection, so (a, b) and (b, a) differ.
        h1 += mix(a.h1 * 0x9e3779b97f4a7c15ull + b.h1) - mix(b.h1 * 0x9e3779b97f4a7c15ull + a.h1);
        h2 += mix(a.h2 * 0xd6e8feb86659fd93ull + b.h2) - mix(b.h2 * 0xd6e8feb86659fd93ull + a.h2);
    }
    void add(const Sums& o) {
        h1 += o.h1, h2 += o.h2;
        volume.add(o.volume);
    }
};

// A corner's two hashes, of its position snapped to a grid of 2^-19 of the mesh's extent: corners
// a file leaves apart by rounding alone (a UV sphere's pole written as a ring of points at
// sin(pi) = 1.2e-16 from it, which no float image of the mesh tells apart) are one.
struct SnappedKey {
    std::uint64_t u, v;
};

struct Snap {
    glm::dvec3 center;
    double scale;  // grid steps per unit

    SnappedKey keyOf(const glm::vec3& p) const {
        // Rounded by a conversion (std::round is a call): every coordinate lies within 2^19 steps
        // of the center, so that offset by 2^20 it is positive, truncates to its floor, and
        // the three fit in 21 bits each.
        constexpr double kOffset = double(1 << 20) + 0.5;
        const std::uint64_t x = std::uint64_t((double(p.x) - center.x) * scale + kOffset);
        const std::uint64_t y = std::uint64_t((double(p.y) - center.y) * scale + kOffset);
        const std::uint64_t z = std::uint64_t((double(p.z) - center.z) * scale + kOffset);
        const std::uint64_t u = mix(x | y << 21 | z << 42);
        return {u, mix(u ^ 0x632be59bd9b4e019ull)};
    }
};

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
    if (!frame.finite()) return Closure::open;
    const glm::dvec3 &center = frame.center, &half = frame.half;
    const double extent = std::max({half.x, half.y, half.z});
    if (!(extent > 0)) return Closure::open;
    const Snap snap{center, double(1 << 19) / extent};
    // Hashes of snapped corners, not of positions welded (1M triangles: 33 ms on two threads by
    // positions, a third of that by vertex index): a mesh whose faces share vertices or snap
    // together (most solids) is closed when its directed edges cancel.
    const SnappedSums sums = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 16384), SnappedSums{},
        [&](const tbb::blocked_range<std::size_t>& range, SnappedSums s) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                const glm::uvec3 t = mesh.triangles[i];
                s.addTriangle(snap.keyOf(mesh.positions[t.x]), snap.keyOf(mesh.positions[t.y]),
                              snap.keyOf(mesh.positions[t.z]));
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
