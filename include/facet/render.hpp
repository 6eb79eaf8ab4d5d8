// render(scene, options) → Frame: the whole pipeline behind one call.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec4.hpp>

#include <facet/scene.hpp>

namespace facet {

enum class ShadeMode {
    flat,     // one color per face, lit with the face normal
    gouraud,  // GL_SMOOTH: lit at the vertices, colors interpolated
    phong,    // normals interpolated and renormalized, lit at every pixel
};

enum class FlatLighting {
    provokingVertex,  // as GL_FLAT: the lighting at the triangle's last vertex
    centroid,         // the lighting at the triangle's centroid
};

// The largest image side facet renders; bigger requests are refused before anything is allocated.
inline constexpr int kMaxImageSide = 16384;

struct RenderOptions {
    int width = 800;
    int height = 600;
    ShadeMode mode = ShadeMode::gouraud;
    FlatLighting flatLighting = FlatLighting::provokingVertex;
    bool cullBackFaces = false;  // GL_CULL_FACE with GL_BACK, counter-clockwise front
    glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};
    int threads = 0;  // 0: every core
};

// A rendered image: RGBA8, rows top to bottom, and window-space depth in [0, 1].
struct Frame {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // width * height * 4
    std::vector<float> depth;        // width * height, 1 where nothing was drawn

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
