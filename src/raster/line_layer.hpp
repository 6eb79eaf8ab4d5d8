// The lines of a frame that has translucent surfaces, drawn apart from the image: so that the
// blend pass can put them in depth order among the translucent fragments of each pixel, under
// the surfaces in front of them and over those behind. Per pixel, the lines composited over
// transparent black (premultiplied color and coverage) and the nearest line's window depth.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/vec4.hpp>

namespace facet::raster {

struct LineLayer {
    static constexpr float kNoLine = std::numeric_limits<float>::infinity();

    int width = 0, height = 0;
    std::vector<glm::vec4> color;    // premultiplied: (Σ-over rgb·a, coverage); 0 where no line
    std::vector<float> depth;        // the nearest line's window depth; kNoLine where none
    std::vector<std::uint8_t> rows;  // 1 for a row some line covers a pixel of

    // Sized for a width × height frame, every pixel empty. The blend pass empties each row it
    // reads, so a layer read whole is empty again; `drawn` says it has not been.
    void begin(int w, int h) {
        const std::size_t pixels = std::size_t(w) * std::size_t(h);
        if (drawn || w != width || h != height || color.size() != pixels) {
            color.assign(pixels, glm::vec4(0.0f));
            depth.assign(pixels, kNoLine);
            rows.assign(std::size_t(h), 0);
        }
        width = w, height = h;
        drawn = true;
    }
    // Reads pixel i and leaves it empty.
    glm::vec4 take(std::size_t i) {
        const glm::vec4 c = color[i];
        if (c.a > 0.0f) color[i] = glm::vec4(0.0f), depth[i] = kNoLine;
        return c;
    }
    bool drawn = false;  // lines drawn since begin and not yet all taken
};

}  // namespace facet::raster
