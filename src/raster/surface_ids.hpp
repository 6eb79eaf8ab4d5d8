// The item buffer: at each pixel center, the nearest triangle and the setup record that drew it
// there, whose planes give the surface's depth and extent anywhere near the pixel. Written by
// the tile rasterizer; read by line visibility (lines/visibility.hpp) through the triangle
// names and hidesPoint, never the records' fields.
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

    // How much nearer than a point a surface must be to hide it, in window depth.
    static constexpr double kDepthEpsilon = 1.0 / (1 << 20);
    // Pixels: a point on a side two surfaces share is inside both, whatever the rounding of
    // their planes (stored in float: their sides are placed to ~1e-7 px).
    static constexpr double kInsideSlack = 1e-5;

    // Apart, so that the common question (is it one of the line's faces?) reads half the bytes.
    HugePageVector<std::uint32_t> triangle, record;   // triangle: a DrawData triangle index
    const std::vector<SetupChunk>* chunks = nullptr;  // the pass's setup output

    static std::uint32_t recordOf(std::size_t chunk, std::uint32_t index) {
        return std::uint32_t(chunk << kRecordIndexBits) | index;
    }
    const SetupChunk& chunkOf(std::uint32_t r) const { return (*chunks)[r >> kRecordIndexBits]; }
    const SetupTriangle& recordAt(std::uint32_t r) const {
        return (*chunks)[r >> kRecordIndexBits].triangles[r & ((1u << kRecordIndexBits) - 1)];
    }
    // Asks for record r's planes ahead of a hidesPoint that will read them.
    void prefetchRecord(std::uint32_t r) const { __builtin_prefetch(&recordAt(r).originX); }

    // Whether the surface drawn by record r is nearer than window depth z at the window point
    // (px, py), all over a kInsideSlack disk around it, and its projection holds the point (to
    // kInsideSlack). `standsForFan`: r was seen at the point's own cell, and may stand for the
    // other fan pieces of a triangle cut by the clipping planes. Branch-free: line visibility
    // asks it of four surfaces at a time. (Out of line, as it was when the line modes' speed
    // was measured; inlined into their loops it measured no faster.)
    bool hidesPoint(std::uint32_t r, double px, double py, double z, bool standsForFan) const;
};

}  // namespace facet::raster
