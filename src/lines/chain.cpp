#include "lines/chain.hpp"

#include <algorithm>

#include <tbb/parallel_sort.h>

namespace facet::lines {
namespace {

struct End {
    std::uint64_t key;
    std::uint32_t ref;  // run << 1 | 1 for its end b
    bool operator<(const End& o) const { return key != o.key ? key < o.key : ref < o.ref; }
};

}  // namespace

void chainRuns(const std::vector<Run>& runs, bool visible, Polylines& out) {
    out.clear();
    std::vector<std::uint32_t> chosen;
    for (std::size_t r = 0; r < runs.size(); ++r)
        if (runs[r].visible == visible) chosen.push_back(std::uint32_t(r));
    const std::size_t n = chosen.size();

    // Shared ends, sorted by key: the runs meeting at one key are neighbors in `ends`.
    std::vector<End> ends;
    ends.reserve(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const Run& run = runs[chosen[i]];
        if (run.keyA < kUniqueEnd) ends.push_back({run.keyA, std::uint32_t(i) << 1});
        if (run.keyB < kUniqueEnd) ends.push_back({run.keyB, std::uint32_t(i) << 1 | 1});
    }
    tbb::parallel_sort(ends.begin(), ends.end());
    // Where each run end sits in `ends` (UINT32_MAX for a unique end).
    std::vector<std::uint32_t> slot(2 * n, UINT32_MAX);
    for (std::size_t e = 0; e < ends.size(); ++e) slot[ends[e].ref] = std::uint32_t(e);

    std::vector<std::uint8_t> used(n, 0);
    // An unused run that meets end `ref` at its key, as the ref of its end there.
    auto nextAt = [&](std::uint32_t ref) -> std::uint32_t {
        const std::uint32_t e = slot[ref];
        if (e == UINT32_MAX) return UINT32_MAX;
        const std::uint64_t key = ends[e].key;
        std::size_t lo = e;
        while (lo > 0 && ends[lo - 1].key == key) --lo;
        for (std::size_t k = lo; k < ends.size() && ends[k].key == key; ++k)
            if (!used[ends[k].ref >> 1]) return ends[k].ref;
        return UINT32_MAX;
    };
    auto point = [&](std::uint32_t ref) {
        const Run& run = runs[chosen[ref >> 1]];
        return (ref & 1) ? run.b : run.a;
    };

    std::vector<glm::vec2> backward;
    for (std::size_t start = 0; start < n; ++start) {
        if (used[start]) continue;
        used[start] = 1;
        const std::uint32_t first = std::uint32_t(start) << 1;
        // Backward from end a, collected in reverse; then forward from end b.
        backward.clear();
        for (std::uint32_t at = first;;) {
            const std::uint32_t next = nextAt(at);
            if (next == UINT32_MAX) break;
            used[next >> 1] = 1;
            at = next ^ 1;  // leave the joined run by its other end
            backward.push_back(point(at));
        }
        out.offsets.push_back(std::uint32_t(out.points.size()));
        out.points.insert(out.points.end(), backward.rbegin(), backward.rend());
        out.points.push_back(point(first));
        out.points.push_back(point(first | 1));
        for (std::uint32_t at = first | 1;;) {
            const std::uint32_t next = nextAt(at);
            if (next == UINT32_MAX) break;
            used[next >> 1] = 1;
            at = next ^ 1;
            out.points.push_back(point(at));
        }
    }
    if (!out.offsets.empty() || n > 0) out.offsets.push_back(std::uint32_t(out.points.size()));
}

}  // namespace facet::lines
