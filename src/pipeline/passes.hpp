// A frame as a list of passes, each a view, a target and a state (llvmpipe's SET_STATE as data,
// pbrt's one place that sequences the work). planFrame says which passes a frame has;
// Renderer::render (pipeline/renderer.cpp) runs them in order. A frame today is
//
//     surfaces → shadows → lines → blend
//
// The shadow pass, with shadows asked for, runs its own depth-only surface passes, one per
// shadow map, fitted to the points the surfaces pass left in view (shadow/shadow_maps.hpp), then
// shades again what the lights do not reach (shadow/shadow_pass.hpp). The surfaces pass draws
// only the opaque surfaces; the blend pass composites the translucent ones over the image
// (pipeline/blend_pass.hpp), and with them the lines, which the line pass drew into a layer of
// their own when the frame has translucent surfaces (raster/line_layer.hpp). None of them needs the
// rasterizer changed: a pass hands it a raster::View, RasterState and RenderTarget.
#pragma once

#include <array>
#include <cstddef>

#include <facet/render.hpp>

#include "lines/line_state.hpp"
#include "raster/raster_state.hpp"

namespace facet::pipeline {

enum class PassKind {
    surfaces,  // rasterize the triangles into depth, and color and/or ids as the target says
    shadows,   // find what each light does not reach, by maps or rays, and shade that again
    lines,     // choose edges, judge them against the ids, draw them or hand them back as vectors
    blend,     // composite the translucent surfaces' fragments over the image, back to front
};

// Where a pass looks from. (A shadow map will look from a light.)
enum class ViewFrom { camera };

// Which of the frame's buffers a pass writes (every surface pass writes depth).
struct Buffers {
    bool color = false;
    bool ids = false;  // the item buffer line visibility reads
};

struct Pass {
    PassKind kind = PassKind::surfaces;
    ViewFrom view = ViewFrom::camera;
    Buffers target;
    raster::RasterState state;   // surfaces: shading, culling, depth, clearing
    lines::LinePassState lines;  // lines: which, how drawn, against what
    bool drawsTriangles = true;  // surfaces: false clears the target only (a wire frame)
};

// The passes that draw what `options` ask for, in order.
// A frame's passes in order: at most one of each kind, held in place (no allocation a frame).
struct FramePlan {
    std::array<Pass, 4> passes;
    std::size_t count = 0;
    void add(const Pass& pass) { passes[count++] = pass; }
    const Pass* begin() const { return passes.data(); }
    const Pass* end() const { return passes.data() + count; }
};

FramePlan planFrame(const RenderOptions& options);

}  // namespace facet::pipeline
