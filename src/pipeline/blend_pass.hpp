// The blend pass: the translucent triangles (raster::DrawData::translucent) set up and binned,
// then each tile's fragments kept in an A-buffer and composited back to front over the image
// the opaque passes left (blend/a_buffer.hpp). After the shadows, before the lines.
#pragma once

#include <cstddef>
#include <vector>

#include <tbb/enumerable_thread_specific.h>

#include <facet/render.hpp>

#include "blend/a_buffer.hpp"
#include "raster/draw_data.hpp"
#include "raster/line_layer.hpp"
#include "raster/raster_state.hpp"
#include "raster/setup.hpp"

namespace facet::pipeline {

using ABuffers = tbb::enumerable_thread_specific<blend::ABuffer>;

// Returns how many pixels had more translucent fragments than are kept exactly. `lines`: the
// frame's lines, `lineWidth` pixels wide, when they were drawn into a layer (null when not),
// composited among the fragments and emptied.
std::size_t runBlendPass(const raster::DrawData& draw, const raster::RasterState& state,
                         AlphaChannel alpha, const raster::RenderTarget& target,
                         raster::LineLayer* lines, float lineWidth,
                         std::vector<raster::SetupChunk>& chunks, ABuffers& buffers);

}  // namespace facet::pipeline
