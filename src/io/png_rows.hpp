// PNG's row filters (PNG specification §9.2: None, Sub, Up, Average, Paeth), each row's chosen
// as libpng chooses by default: the filter whose output bytes, read as signed, have the least sum
// of magnitudes (ties to the earlier filter). Rendered images (flat backgrounds, smooth shading,
// antialiased edges) become rows of zeros and small numbers, which deflate compresses far better
// than the pixels. Vectorized (Highway, the best target the CPU runs): choosing and filtering a
// row costs about two passes over it.
#pragma once

#include <cstddef>
#include <cstdint>

namespace facet::io {

// The first three bytes of each of `pixels` RGBA pixels, packed.
void packRgb(const std::uint8_t* rgba, std::size_t pixels, std::uint8_t* rgb);

// Writes `out`: the chosen filter's type (one byte), then the row's `bytes` bytes filtered.
// `above` is the row before, unfiltered (null for the image's first row, where only None and Sub
// are tried: Up would be None and Paeth Sub); `pixel` the bytes a pixel has (3 for RGB, 4 for
// RGBA).
void filterRow(const std::uint8_t* row, const std::uint8_t* above, std::size_t bytes, int pixel,
               std::uint8_t* out);

}  // namespace facet::io
