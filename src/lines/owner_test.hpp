// The first test of visibility.hpp, asked of many pieces at once (SIMD): whether a line's own
// faces show beside its piece. Most pieces of a drawing end here; the rest are asked of the
// surfaces seen there, one by one.
#pragma once

#include <cstddef>
#include <cstdint>

namespace facet::lines {

// A piece's state while its line is judged.
enum PieceState : std::int8_t { kOutside = -1, kHidden = 0, kVisible = 1, kAsked = 2 };

// Entries past `count` that the arrays must hold (they are read and written a vector at a time).
inline constexpr std::size_t kOwnerTestPadding = 8;

// For each piece j, at (px[j], py[j]) in pixels on a line lying on triangles first[j] and
// second[j]: kOutside when its cell is outside the width × height image; kVisible when its own
// cell shows no surface or one of the 2×2 pixel centers around it shows first[j] or second[j]
// (`triangle`: the item buffer, row by row); else kAsked. Points lie within the clipping guard
// band (above −2¹⁶). Returns how many are kAsked, their j in order in `asked`.
std::size_t testOwners(const double* px, const double* py, const std::uint32_t* first,
                       const std::uint32_t* second, std::size_t count,
                       const std::uint32_t* triangle, int width, int height, std::int32_t* state,
                       std::int32_t* asked);

}  // namespace facet::lines
