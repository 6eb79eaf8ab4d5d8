// The test suite's yardstick: the same scene drawn by real OpenGL (Mesa's llvmpipe through EGL
// on the surfaceless platform, no display needed). Flat and gouraud use the fixed-function
// pipeline itself (glLightfv, glMaterialfv, glShadeModel, gluPerspective, gluLookAt); phong uses
// a GLSL fragment shader that evaluates the same equation from GL's own light and material state.
// Nothing here calls facet's renderer; facet's types only describe the scene.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <facet/render.hpp>
#include <facet/scene.hpp>

namespace facet::testing {

enum class GlBlending {
    off,
    sortedBackToFront,  // opaque first, then each translucent triangle, farthest first
    depthPeeling,  // opaque first, then the translucent layers peeled, composited back to front
};

class GlReference {
  public:
    GlReference();
    ~GlReference();
    GlReference(const GlReference&) = delete;
    GlReference& operator=(const GlReference&) = delete;

    // The renderer string, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    std::string renderer() const;

    // RGBA8, rows top to bottom, like facet::Frame. Translucent materials (diffuse alpha below
    // 1) drawn opaque, as GL does without GL_BLEND, or blended by the Red Book's recipe.
    Frame render(const Scene& scene, const RenderOptions& options,
                 GlBlending blending = GlBlending::off);

    // A line drawing the way GL programs make one: every unique edge of each mesh (found here,
    // by position) as GL_LINES of width 1 in options.lines.color over options.background. With
    // `hiddenRemoved`, the classic two-pass trick first: the triangles into the depth buffer only,
    // pushed back by glPolygonOffset(1, 1), then the lines with GL_LEQUAL.
    Frame renderLines(const Scene& scene, const RenderOptions& options, bool hiddenRemoved);

    struct State;  // opaque

  private:
    std::unique_ptr<State> state_;
};

// Per-channel comparison of two frames' RGB, over every pixel or only where `mask` is set.
struct ImageDifference {
    double meanAbs = 0;          // mean |Δ| over every channel of every pixel, in 1/255 units
    double fractionWithin1 = 0;  // pixels whose every channel differs by at most 1/255
    double fractionWithin2 = 0;  // … by at most 2/255
    std::size_t over2 = 0;       // pixels with a channel off by more than 2/255
    int maxAbs = 0;
};
ImageDifference compareRgb(const Frame& a, const Frame& b, const std::vector<bool>* mask = nullptr);

}  // namespace facet::testing
