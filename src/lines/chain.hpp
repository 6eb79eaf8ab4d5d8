// Runs into polylines: runs that meet at a shared end (a mesh vertex) are joined, so a drawing
// is a few long strokes rather than one segment per edge. Each run is used exactly once.
#pragma once

#include <cstdint>
#include <vector>

#include <facet/render.hpp>

#include "lines/visibility.hpp"

namespace facet::lines {

// Work areas kept from frame to frame (freed memory would come back page by page).
struct ChainScratch {
    std::vector<const Run*> chosen;
    std::vector<std::uint32_t> start, at, fill;
    std::vector<std::uint8_t> used;
    std::vector<std::uint32_t> backward;  // run ends, walking back from a run
};

// Chains the runs whose `visible` equals `visible`; shared ends are keys below `keyCount`. The
// same runs always give the same polylines. With `depth`, also each point's window depth.
void chainRuns(const RunBlocks& runs, bool visible, std::uint32_t keyCount, ChainScratch& scratch,
               Polylines& out, std::vector<float>* depth = nullptr);

}  // namespace facet::lines
