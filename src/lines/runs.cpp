#include "lines/runs.hpp"

namespace facet::lines {

void addMixedPieceRuns(const WindowLine& line, const std::int8_t* state, std::uint32_t count,
                       std::uint32_t i, bool keepHidden, std::vector<Stretch>& scratch,
                       std::vector<Run>& out) {
    const double step = 1.0 / count;
    scratch.clear();
    scratch.emplace_back(i * step, state[0]);
    for (; i < count; ++i) {
        if (state[i] == scratch.back().second) continue;
        scratch.back().first = i * step;
        scratch.emplace_back(1.0, state[i]);
    }
    scratch.back().first = 1.0;
    addStretchRuns(line, scratch.data(), scratch.size(), keepHidden, out);
}

void addStretchRuns(const WindowLine& line, Stretch* stretches, std::size_t count, bool keepHidden,
                    std::vector<Run>& out) {
    if (count == 1) return addWholeRun(line, stretches[0].second, keepHidden, out);
    for (std::size_t k = 0; k < count; ++k)
        if (stretches[k].second < 0) stretches[k].second = k > 0 ? stretches[k - 1].second : -1;
    for (std::size_t k = count; k-- > 0;)
        if (stretches[k].second < 0)
            stretches[k].second = k + 1 < count ? stretches[k + 1].second : 1;

    double start = 0.0;
    raster::WindowPoint from = line.p0;
    for (std::size_t k = 0; k < count; ++k) {
        if (k + 1 < count && stretches[k + 1].second == stretches[k].second) continue;
        const double end = stretches[k].first;
        const bool atEnd = end >= 1.0;
        const raster::WindowPoint to = atEnd ? line.p1 : pointOf(line, end);
        const bool visible = stretches[k].second == kVisible;
        if (visible || keepHidden)
            addRun(out, from, to, start == 0.0 ? line.keyA : kUniqueEnd,
                   atEnd ? line.keyB : kUniqueEnd, visible);
        start = end, from = to;
    }
}

}  // namespace facet::lines
