// The item buffer: at each pixel center, the nearest triangle and the setup record that drew it
// there, whose planes give the surface's depth and extent anywhere near the pixel. Written by
// the tile rasterizer, read by line visibility (lines/visibility.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <facet/huge_pages.hpp>

#include "raster/setup.hpp"

namespace facet::raster {

struct SurfaceIds {
    static constexpr std::uint32_t kNoSurface = UINT32_MAX;
    // A record is named by its chunk and its place in the chunk: a clipped triangle is a fan of
    // at most 7 records, so a chunk holds fewer than 2^17.
    static constexpr int kRecordIndexBits = 17;
    static_assert(kTrianglesPerChunk * 7 < (std::size_t(1) << kRecordIndexBits));
    static constexpr std::size_t kMaxChunks = std::size_t(1) << (32 - kRecordIndexBits);

    // Apart, so that the common question (is it one of the line's faces?) reads half the bytes.
    HugePageVector<std::uint32_t> triangle, record;   // triangle: a DrawData triangle index
    const std::vector<SetupChunk>* chunks = nullptr;  // the pass's setup output

    static std::uint32_t recordOf(std::size_t chunk, std::uint32_t index) {
        return std::uint32_t(chunk << kRecordIndexBits) | index;
    }
    const SetupTriangle& recordAt(std::uint32_t r) const {
        return (*chunks)[r >> kRecordIndexBits].triangles[r & ((1u << kRecordIndexBits) - 1)];
    }
};

}  // namespace facet::raster
