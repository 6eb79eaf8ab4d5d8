// The inner loop of line drawing: the coverage of a band of rows by round-capped segments, in
// SIMD over the pixels of each row (Highway, the widest vectors the CPU has, chosen at run time).
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/vec2.hpp>

namespace facet::lines {

// From a to b in image pixels, with the window depth at each end (linear in between).
struct Segment {
    glm::vec2 a, b;
    float za = 1.0f, zb = 1.0f;
};

// Floats a coverage row needs past the image's width: whole vectors are stored from the first
// pixel a segment reaches in a row (lanes past the segment's reach add nothing).
std::size_t coverageRowPadding();

// The floats of a coverage row written so far: [first, last] (first > last: none).
struct RowSpan {
    int first, last;
};

// For each of the `count` segments: every pixel of rows [rowBegin, rowEnd) whose center lies within
// radius + ½ of the segment takes coverage = max(coverage, overlap of the pixel's extent across
// the line with the line's width). `coverage` holds those rows only, `stride` floats apart
// (≥ width + padding); `touched` (a span per row) grows to hold every float written. With
// `depth` (rows laid out as `coverage`'s), each pixel a segment covers also takes
// depth = min(depth, the segment's depth at its point nearest the pixel's center).
void coverBand(const Segment* segments, std::size_t count, float radius, int width,
               std::size_t stride, int rowBegin, int rowEnd, float* coverage, RowSpan* touched,
               float* depth = nullptr);

}  // namespace facet::lines
