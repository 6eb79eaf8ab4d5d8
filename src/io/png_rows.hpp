// PNG's row filters (PNG specification §9.2: None, Sub, Up, Average, Paeth), each row's chosen
// as libpng chooses by default: the filter whose output bytes, read as signed, have the least sum
// of magnitudes. Rendered images (flat backgrounds, smooth shading, antialiased edges) become
// rows of zeros and small numbers, which deflate compresses far better than the pixels.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace facet::io {

// Room for filterRow's trials, kept between rows.
struct RowFilterScratch {
    std::vector<std::uint8_t> tried;  // each filter's output of a row
};

// Writes `out`: the chosen filter's type (one byte), then the row's `bytes` bytes filtered.
// `above` is the row before, unfiltered (null for the image's first row); `pixel` the bytes a
// pixel has (3 for RGB, 4 for RGBA).
void filterRow(const std::uint8_t* row, const std::uint8_t* above, std::size_t bytes, int pixel,
               std::uint8_t* out, RowFilterScratch& scratch);

}  // namespace facet::io
