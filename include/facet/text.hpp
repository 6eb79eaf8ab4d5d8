// Text on a frame, through FreeType with a DejaVu font: labels, not typography.
#pragma once

#include <string>

#include <glm/vec4.hpp>

#include <facet/render.hpp>

namespace facet {

// Draws `text` (ASCII/UTF-8 Latin) with its baseline starting at (x, baseline), `pixelHeight`
// pixels high, blended over the frame by glyph coverage.
void drawText(Frame& frame, const std::string& text, int x, int baseline, int pixelHeight,
              glm::vec4 color);

// The width in pixels `text` takes at that height.
int textWidth(const std::string& text, int pixelHeight);

}  // namespace facet
