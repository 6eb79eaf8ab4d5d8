// The blend pass's work on one tile: the translucent triangles binned there rasterized against
// the opaque surfaces' depth (GL_LESS, no depth written), each fragment shaded as its mode
// shades it and kept in the tile's A-buffer, then every pixel composited back to front.
#pragma once

#include <cstddef>
#include <vector>

#include <facet/render.hpp>

#include "blend/a_buffer.hpp"
#include "raster/draw_data.hpp"
#include "raster/line_layer.hpp"
#include "raster/raster_state.hpp"
#include "raster/setup.hpp"

namespace facet::blend {

// The frame's lines, when they were drawn into a layer (raster/line_layer.hpp), and their reach:
// how far from a line the center of a pixel it covers may lie (half its width and half a
// pixel), and half a pixel more.
struct TileLines {
    raster::LineLayer* layer = nullptr;
    float reach = 0.0f;
};

// Returns how many of the tile's pixels had more fragments than the A-buffer keeps exactly. With
// lines, composites them too, each pixel's under the fragments over it (and empties the layer
// over the tile).
std::size_t blendTile(const raster::DrawData& draw, const std::vector<raster::SetupChunk>& chunks,
                      const raster::TileGrid& grid, int tile, const raster::RasterState& state,
                      AlphaChannel alpha, const raster::RenderTarget& target,
                      const TileLines& lines, ABuffer& fragments);

}  // namespace facet::blend
