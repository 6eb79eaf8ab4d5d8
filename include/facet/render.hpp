// render(scene, options) → Frame: the whole pipeline behind one call.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <facet/scene.hpp>

namespace facet {

enum class RenderMode {
    wireframe,   // every edge, hidden ones too
    hiddenLine,  // every edge, only its visible parts
    outline,     // silhouettes, creases, borders and material boundaries, only visible parts
    flat,        // one color per face, lit with the face normal
    gouraud,     // GL_SMOOTH: lit at the vertices, colors interpolated
    phong,       // normals interpolated and renormalized, lit at every pixel
};

enum class FlatLighting {
    provokingVertex,  // as GL_FLAT: the lighting at the triangle's last vertex
    centroid,         // the lighting at the triangle's centroid
};

inline bool isLineMode(RenderMode mode) {
    return mode == RenderMode::wireframe || mode == RenderMode::hiddenLine ||
           mode == RenderMode::outline;
}

// Which edges are drawn over a shaded mode (line modes choose their own).
enum class EdgeSet {
    none,
    feature,  // silhouettes, creases, borders, material boundaries (as outline)
    all,      // every edge (as hidden-line)
};

// How the hidden parts of edges are drawn where visibility is decided.
enum class HiddenStyle { off, dashed, faint };

struct LineOptions {
    EdgeSet edges = EdgeSet::none;
    HiddenStyle hidden = HiddenStyle::off;
    float width = 1.0f;  // pixels, fractional; antialiased by coverage
    glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
    float creaseAngleDeg = 30.0f;  // an edge sharper than this is a crease
    bool intersections = false;    // also draw where surfaces pass through each other
    bool drawInImage = true;       // draw the lines into the frame's pixels
    bool polylines = false;        // also hand the drawing back as Frame's polylines (for SVG)
};

// The largest image side facet renders; bigger requests are refused before anything is allocated.
inline constexpr int kMaxImageSide = 16384;

struct RenderOptions {
    int width = 800;
    int height = 600;
    RenderMode mode = RenderMode::gouraud;
    FlatLighting flatLighting = FlatLighting::provokingVertex;
    bool cullBackFaces = false;  // GL_CULL_FACE with GL_BACK, counter-clockwise front
    glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};
    LineOptions lines;
    int threads = 0;  // 0: every core
};

// Polylines in image coordinates (pixels, origin at the top-left corner, y down): polyline i
// runs through points[offsets[i]] … points[offsets[i + 1] − 1].
struct Polylines {
    std::vector<glm::vec2> points;
    std::vector<std::uint32_t> offsets;
    std::size_t count() const { return offsets.empty() ? 0 : offsets.size() - 1; }
    void clear() { points.clear(), offsets.clear(); }
};

// A rendered image: RGBA8, rows top to bottom, and window-space depth in [0, 1]. With
// LineOptions::polylines, also the line drawing as vectors: each edge piece once, chained where
// pieces meet.
struct Frame {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4
    std::vector<float> depth;        // width * height, 1 where nothing was drawn
    Polylines visibleLines;
    Polylines hiddenLines;  // only with a hidden style

    const std::uint8_t* pixel(int x, int y) const {
        return &rgba[(std::size_t(y) * width + x) * 4];
    }
};

// Checks a requested size and throws facet::Error naming `flag` when it is absurd.
void validateImageSize(int width, int height, const char* flag);

// Keeps the buffers and per-frame work areas between frames, so rendering N frames of a scene
// allocates once.
class Renderer {
  public:
    Renderer();
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    const Frame& render(const Scene& scene, const RenderOptions& options);

  private:
    struct State;
    std::unique_ptr<State> state_;
};

// One frame, for callers that render once.
Frame render(const Scene& scene, const RenderOptions& options);

}  // namespace facet
