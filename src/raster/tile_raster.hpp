// Tile rasterizer: one thread owns one 64×64 tile at a time and draws every triangle binned there
// in submission order, so no pixel needs a lock and the bytes never depend on the thread count.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include <facet/render.hpp>

#include "raster/draw_data.hpp"
#include "raster/huge_pages.hpp"
#include "raster/setup.hpp"

namespace facet::raster {

// What line drawing needs to know about the nearest surface at each pixel center: which
// triangle it is (a DrawData triangle index, kNoSurface where none) and the setup record that
// drew it there, whose planes give the surface's depth and extent anywhere near the pixel.
struct SurfaceIds {
    static constexpr std::uint32_t kNoSurface = UINT32_MAX;
    // A record is named by its chunk and its place in the chunk: a clipped triangle is a fan of
    // at most 7 records, so a chunk holds fewer than 2^17.
    static constexpr int kRecordIndexBits = 17;
    static_assert(kTrianglesPerChunk * 7 < (std::size_t(1) << kRecordIndexBits));
    static constexpr std::size_t kMaxChunks = std::size_t(1) << (32 - kRecordIndexBits);

    // Apart, so that the common question (is it one of the line's faces?) reads half the bytes.
    HugePageVector<std::uint32_t> triangle, record;
    const std::vector<SetupChunk>* chunks = nullptr;  // the frame's setup output

    static std::uint32_t recordOf(std::size_t chunk, std::uint32_t index) {
        return std::uint32_t(chunk << kRecordIndexBits) | index;
    }
    const SetupTriangle& recordAt(std::uint32_t r) const {
        return (*chunks)[r >> kRecordIndexBits].triangles[r & ((1u << kRecordIndexBits) - 1)];
    }
};

// Clears the tile to the background, then draws into it what the chunks binned there. With
// `ids`, also records the nearest triangle at each pixel; line modes only fill depth and ids.
void rasterTile(const DrawData& draw, const std::vector<SetupChunk>& chunks, const TileGrid& grid,
                int tile, Frame& frame, SurfaceIds* ids);

}  // namespace facet::raster
