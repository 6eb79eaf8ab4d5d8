// What line visibility hands on: each line as runs, straight stretches all visible or all
// hidden, merged from the states of the pieces it was judged in (lines/visibility.hpp).
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

#include "lines/owner_test.hpp"
#include "raster/viewport.hpp"

namespace facet::lines {

inline constexpr std::uint32_t kUniqueEnd = UINT32_MAX;

// A straight stretch of one line, all visible or all hidden, in image coordinates, with the
// window depth at its ends (linear in between, as depth is along a projected line).
struct Run {
    glm::vec2 a, b;
    float za, zb;
    std::uint32_t keyA,
        keyB;  // the line's end (a vertex) where the run reaches it, else kUniqueEnd
    bool visible;
};

// The runs of a frame, in item order: block after block of items (kept between frames).
using RunBlocks = std::vector<std::vector<Run>>;

// Field by field: a Run built whole and copied in stalls on the partial stores.
inline void addRun(std::vector<Run>& out, const raster::WindowPoint& a,
                   const raster::WindowPoint& b, std::uint32_t keyA, std::uint32_t keyB,
                   bool visible) {
    Run& run = out.emplace_back();
    run.a = glm::vec2(float(a.x), float(a.y)), run.b = glm::vec2(float(b.x), float(b.y));
    run.za = float(a.z), run.zb = float(b.z);
    run.keyA = keyA, run.keyB = keyB, run.visible = visible;
}

// A line in the window, clipped: its ends, and the ends' keys (a vertex where the end is one,
// else kUniqueEnd).
struct WindowLine {
    raster::WindowPoint p0, p1;
    std::uint32_t keyA, keyB;
};

// The point at parameter t along the line (t = 0 at p0, 1 at p1).
inline raster::WindowPoint pointOf(const WindowLine& line, double t) {
    return {line.p0.x + t * (line.p1.x - line.p0.x), line.p0.y + t * (line.p1.y - line.p0.y),
            line.p0.z + t * (line.p1.z - line.p0.z)};
}

// A line's stretch of one state: the line parameter where it ends, and the state (a
// PieceState of owner_test.hpp: kOutside, kHidden or kVisible).
using Stretch = std::pair<double, int>;

// The whole line as one run in `state` (kOutside drawn as visible, as the stretches beside a
// run outside the image are).
inline void addWholeRun(const WindowLine& line, int state, bool keepHidden, std::vector<Run>& out) {
    if (state != kHidden || keepHidden)
        addRun(out, line.p0, line.p1, line.keyA, line.keyB, state != kHidden);
}

// Appends the runs of a line judged as `count` stretches in order, the last ending at 1. The
// stretches outside the image take the state of the one before them (or after, at the start):
// rewritten in place.
void addStretchRuns(const WindowLine& line, Stretch* stretches, std::size_t count, bool keepHidden,
                    std::vector<Run>& out);

// The runs of a line judged in pieces of equal length whose states change after the first
// `firstChange` (`scratch` holds its stretches meanwhile).
void addMixedPieceRuns(const WindowLine& line, const std::int8_t* states, std::uint32_t count,
                       std::uint32_t firstChange, bool keepHidden, std::vector<Stretch>& scratch,
                       std::vector<Run>& out);

// Appends the runs of a line judged in `count` pieces of equal length, states[i] the i-th's.
// Most lines keep one state throughout: one run, nothing to merge (decided here, in line).
inline void addPieceRuns(const WindowLine& line, const std::int8_t* states, std::uint32_t count,
                         bool keepHidden, std::vector<Stretch>& scratch, std::vector<Run>& out) {
    std::uint32_t i = 1;
    while (i < count && states[i] == states[0]) ++i;
    if (i == count) return addWholeRun(line, states[0], keepHidden, out);
    addMixedPieceRuns(line, states, count, i, keepHidden, scratch, out);
}

}  // namespace facet::lines
