// Triangle setup: clip, project to the window, snap to fixed point, decide facing and culling,
// and turn each triangle into three integer edge functions with GL's fill rule built in.
// The output is what the tile rasterizer needs and nothing more.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <facet/huge_pages.hpp>

#include "raster/draw_data.hpp"
#include "raster/raster_state.hpp"
#include "raster/sample_pattern.hpp"

namespace facet::raster {

// Coverage comes from the snapped vertices: edge k runs between vertices k+1 and k+2 (mod 3)
// and is ≥ 0 inside. Depth and attributes come from where the vertices really are, as in
// llvmpipe: planes of the barycentric weights l1 and l2 over the unsnapped window positions
// (for a triangle seen nearly edge-on, snapping moves z by far more than a depth step).
struct SetupTriangle {
    std::int64_t c[3];  // edge value at the fixed-point origin, minus 1 where the fill rule
                        // leaves centers exactly on the edge outside
    std::int32_t a[3];  // change per fixed-point unit in x (an edge delta: below 2^24)
    std::int32_t b[3];  // change per fixed-point unit in y
    std::int32_t minX, minY, maxX, maxY;  // covered pixels lie in here (inclusive, in viewport)
    float originX, originY;               // vertex 0, unsnapped, in pixels (y down)
    float l1dx, l1dy, l2dx, l2dy;  // l1 = l1dx·(x − originX) + l1dy·(y − originY); l2 likewise
    float z0, dz1, dz2;            // window z at vertex 0, and its differences to vertices 1 and 2
    float invW[3];
    std::uint32_t source;    // the triangle in DrawData
    std::int32_t baryIndex;  // −1, or where the clipped corners' barycentrics are
    bool backFacing;
};

// Consecutive triangles set up together; enough chunks to keep every thread busy, few enough that
// the tiles do not walk many empty bins.
inline constexpr std::size_t kTrianglesPerChunk = 16384;

// The setup output of one run of consecutive triangles, binned by screen tile.
struct SetupChunk {
    HugePageVector<SetupTriangle> triangles;
    std::vector<std::array<glm::vec3, 3>> barycentrics;  // for triangles cut by clipping
    std::vector<glm::vec4> flatColors;  // flat shading: each record's color (kept apart: no
                                        // other mode reads it)
    std::vector<std::vector<std::uint32_t>> bins;  // per tile: indices into triangles

    void reset(std::size_t tileCount);
};

struct TileGrid {
    static constexpr int kTileSize = 64;
    int width = 0, height = 0;  // in pixels
    int columns = 0, rows = 0;
    SampleBox
        samples;  // where in a pixel its samples are (one, at the center, unless multisampled)
    int count() const { return columns * rows; }
};

// The vertex color flat shading lights triangle t with, as GL_FLAT takes its provoking (last)
// vertex's, or at the centroid the corners' mean; shade::kNoVertexColor for none.
glm::vec4 faceVertexColor(const DrawData& draw, FlatLighting at, std::uint32_t t);

// Flat shading's color of triangle t of `draw`, seen from its front or its back (lit from
// behind with two-sided lighting), with as much of each light as `reach` says.
glm::vec4 faceColor(const DrawData& draw, FlatLighting at, std::uint32_t t, bool backFacing,
                    const shade::LightReach* reach = nullptr);

// A fragment's weights of vertices 1 and 2 in the record's screen-space planes, at (dx, dy)
// pixels from vertex 0 (the same arithmetic wherever a pixel's weights are asked for).
inline void screenWeights(const SetupTriangle& t, float dx, float dy, float& l1, float& l2) {
    l1 = t.l1dx * dx + t.l1dy * dy;
    l2 = t.l2dx * dx + t.l2dy * dy;
}

// Where a depth-only pass's small triangles are drawn at setup (raster/direct_depth.hpp).
struct DirectDepth {
    float* depth = nullptr;  // null: every triangle is binned
    int width = 0;
};

// Sets up triangles [begin, end) of `draw` into `chunk`, in order, culled as `state` says (and
// for flat shading, lit); a depth-only pass's small ones drawn instead, when `direct` has a
// depth buffer (raster/direct_depth.hpp).
void setupTriangles(const DrawData& draw, const RasterState& state, const TileGrid& grid,
                    std::size_t begin, std::size_t end, SetupChunk& chunk,
                    const DirectDepth& direct = {});

}  // namespace facet::raster
