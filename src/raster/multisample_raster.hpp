// Multisampled tiles, as GL draws into a framebuffer with samples and without sample shading:
// coverage and depth at each of a pixel's samples (raster/sample_pattern.hpp), the color shaded
// once a pixel, at its center, for a triangle that covers any of its samples, and written to
// those of them that pass the depth test. The pixel's center is kept as one more sample of
// coverage and depth alone, into the target's own depth (and ids): what a frame of one sample
// holds there, so that depth, item buffer and lines are the same with any number of samples.
// The image is the samples' average (resolveSamples), as glBlitFramebuffer resolves them.
#pragma once

#include <span>

#include "raster/draw_data.hpp"
#include "raster/raster_state.hpp"
#include "raster/setup.hpp"

namespace facet::raster {

// Draws what the chunks binned in the tile [x0, x1] × [y0, y1] into the target's samples (and
// its center depth and ids), shaded as the state says (flat, gouraud or phong); clears the
// tile's samples first when the state says so. The target's own color is left to the resolve.
void rasterTileMultisampled(const DrawData& draw, std::span<const SetupChunk> chunks, int tile,
                            const RasterState& state, int x0, int y0, int x1, int y1,
                            const RenderTarget& target);

// The target's color: at each pixel the average of its samples' colors, rounded to nearest.
void resolveSamples(const RenderTarget& target);

}  // namespace facet::raster
