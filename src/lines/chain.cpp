#include "lines/chain.hpp"

namespace facet::lines {

void chainRuns(const RunBlocks& runs, bool visible, std::uint32_t keyCount, ChainScratch& scratch,
               Polylines& out, std::vector<float>* depth) {
    out.clear();
    if (depth) depth->clear();
    std::vector<const Run*>& chosen = scratch.chosen;
    chosen.clear();
    for (const std::vector<Run>& block : runs)
        for (const Run& run : block)
            if (run.visible == visible) chosen.push_back(&run);
    const std::size_t n = chosen.size();
    // A run end is ref = 2·i (end a) or 2·i + 1 (end b) of chosen run i.
    auto keyOf = [&](std::uint32_t ref) {
        const Run& run = *chosen[ref >> 1];
        return (ref & 1) ? run.keyB : run.keyA;
    };
    auto point = [&](std::uint32_t ref) {
        const Run& run = *chosen[ref >> 1];
        return (ref & 1) ? run.b : run.a;
    };
    auto append = [&](std::uint32_t ref) {
        out.points.push_back(point(ref));
        if (depth) depth->push_back((ref & 1) ? chosen[ref >> 1]->zb : chosen[ref >> 1]->za);
    };

    // The run ends at each key (counting sort: keys are vertex indices), refs ascending.
    std::vector<std::uint32_t>& start = scratch.start;
    std::vector<std::uint32_t>& at = scratch.at;
    start.assign(std::size_t(keyCount) + 1, 0);
    for (std::uint32_t ref = 0; ref < 2 * n; ++ref)
        if (keyOf(ref) < keyCount) ++start[keyOf(ref) + 1];
    for (std::size_t k = 0; k < keyCount; ++k) start[k + 1] += start[k];
    at.resize(start[keyCount]);
    std::vector<std::uint32_t>& fill = scratch.fill;
    fill.assign(start.begin(), start.end() - 1);
    for (std::uint32_t ref = 0; ref < 2 * n; ++ref)
        if (keyOf(ref) < keyCount) at[fill[keyOf(ref)]++] = ref;

    std::vector<std::uint8_t>& used = scratch.used;
    used.assign(n, 0);
    // An unused run with an end at the key of `ref`, as the ref of that end.
    auto nextAt = [&](std::uint32_t ref) -> std::uint32_t {
        const std::uint32_t key = keyOf(ref);
        if (key >= keyCount) return UINT32_MAX;
        for (std::uint32_t k = start[key]; k < start[key + 1]; ++k)
            if (!used[at[k] >> 1]) return at[k];
        return UINT32_MAX;
    };

    std::vector<std::uint32_t>& backward = scratch.backward;
    for (std::uint32_t first = 0; first < 2 * n; first += 2) {
        if (used[first >> 1]) continue;
        used[first >> 1] = 1;
        // Backward from end a, collected in reverse; then forward from end b.
        backward.clear();
        for (std::uint32_t ref = first;;) {
            const std::uint32_t next = nextAt(ref);
            if (next == UINT32_MAX) break;
            used[next >> 1] = 1;
            ref = next ^ 1;  // leave the joined run by its other end
            backward.push_back(ref);
        }
        out.offsets.push_back(std::uint32_t(out.points.size()));
        for (auto ref = backward.rbegin(); ref != backward.rend(); ++ref) append(*ref);
        append(first);
        append(first | 1);
        for (std::uint32_t ref = first | 1;;) {
            const std::uint32_t next = nextAt(ref);
            if (next == UINT32_MAX) break;
            used[next >> 1] = 1;
            ref = next ^ 1;
            append(ref);
        }
    }
    if (n > 0) out.offsets.push_back(std::uint32_t(out.points.size()));
}

}  // namespace facet::lines
