// A rasterizing pass's state and target, as data: what its fragments compute, which triangles it
// keeps, and which buffers it writes. The pipeline fills them per pass (pipeline/passes.hpp);
// the rasterizer's inner loops are specialised on them once per tile, not tested per pixel.
#pragma once

#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <facet/render.hpp>

namespace facet::raster {

struct SurfaceIds;

// Where a pass looks from: the camera (or, for a shadow map, a light) as GL's modelview and
// projection matrices, and the size of the target it draws into.
struct View {
    glm::mat4 view{1.0f};        // world to eye space
    glm::mat4 projection{1.0f};  // eye to clip space
    int width = 0, height = 0;   // pixels
    int rowsBelow = 0;           // of the whole image below the target's, when it is a band
};

// Which of the frame's triangles a pass draws (DrawData::translucent).
enum class TriangleSubset { all, opaque, translucent };

struct RasterState {
    TriangleSubset subset = TriangleSubset::all;
    Shading shading = Shading::gouraud;  // none: depth (and ids) only
    FlatLighting flatLighting = FlatLighting::provokingVertex;
    bool cullBackFaces = false;  // GL_CULL_FACE with GL_BACK, counter-clockwise front
    bool depthTest = true;       // GL_LESS; false: every fragment passes
    bool depthWrite = true;
    bool clear = true;  // clear the target first: color to clearColor, depth to 1
    glm::vec4 clearColor{0.0f, 0.0f, 0.0f, 1.0f};
};

// Any subset of the buffers a pass may write, each width × height, rows top to bottom.
struct RenderTarget {
    int width = 0, height = 0;
    std::uint8_t* rgba = nullptr;  // RGBA8; null: no color (depth only)
    float* depth = nullptr;        // window depth in [0, 1]; every pass has one
    SurfaceIds* ids = nullptr;     // the nearest triangle at each pixel, for line visibility
    // Multisampled (raster/multisample_raster.hpp): `samples` colors and depths a pixel, that
    // rgba is resolved from (depth and ids stay the pixel centers'), held tile by tile (64×64
    // pixels a tile, each pixel's samples together), and a bit a pixel (a word per row of a
    // tile): whether its samples hold it (until a triangle reaches it, it is as rgba has it).
    int samples = 1;
    std::uint8_t* sampleRgba = nullptr;
    float* sampleDepth = nullptr;
    std::uint64_t* sampledPixels = nullptr;
};

}  // namespace facet::raster
