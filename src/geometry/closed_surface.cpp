#include "geometry/closed_surface.hpp"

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

// The directed edges' sums by vertex index: an ordered pair's hash, with two multipliers, as
// addEdge hashes positions, but of the two indices alone.
struct IndexSums {
    std::uint64_t h1 = 0, h2 = 0;

    void addEdge(std::uint32_t a, std::uint32_t b) {
        const std::uint64_t ab = std::uint64_t(a) << 32 | b, ba = std::uint64_t(b) << 32 | a;
        h1 += mix(ab) - mix(ba);
        h2 += mix(ab ^ 0x632be59bd9b4e019ull) - mix(ba ^ 0x632be59bd9b4e019ull);
    }
    void add(const IndexSums& o) { h1 += o.h1, h2 += o.h2; }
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
    // By vertex index, with a third of the hashing that positions take (1M triangles: 33 ms on
    // two threads by positions): a mesh whose faces share vertices by index (most solids) is
    // closed when its directed edges cancel by index, and so is each of its parts by index.
    const IndexSums sums = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 16384), IndexSums{},
        [&](const tbb::blocked_range<std::size_t>& range, IndexSums s) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                const glm::uvec3 t = mesh.triangles[i];
                s.addEdge(t.x, t.y), s.addEdge(t.y, t.z), s.addEdge(t.z, t.x);
            }
            return s;
        },
        [](IndexSums x, const IndexSums& y) {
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
