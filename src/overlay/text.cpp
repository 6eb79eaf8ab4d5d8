#include <facet/error.hpp>
#include <facet/text.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>

#include <ft2build.h>
#include FT_FREETYPE_H

#ifndef FACET_FONT_PATH
#define FACET_FONT_PATH "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
#endif

namespace facet {
namespace {

// One FreeType library and face for the process; FreeType faces are not thread-safe, so every
// use takes the lock.
struct Font {
    FT_Library library = nullptr;
    FT_Face face = nullptr;
    std::mutex mutex;
    Font() {
        if (FT_Init_FreeType(&library)) throw Error("FreeType", "cannot be initialised");
        if (FT_New_Face(library, FACET_FONT_PATH, 0, &face))
            throw Error(FACET_FONT_PATH,
                        "cannot be loaded as a font (is fonts-dejavu-core installed?)");
    }
    ~Font() {
        FT_Done_Face(face);
        FT_Done_FreeType(library);
    }
};

Font& font() {
    static Font instance;
    return instance;
}

// Walks the glyphs of `text`, calling draw(bitmap, left, top) at each pen position.
template <class Draw>
int layout(const std::string& text, int pixelHeight, Draw&& draw) {
    Font& f = font();
    std::lock_guard lock(f.mutex);
    FT_Set_Pixel_Sizes(f.face, 0, FT_UInt(pixelHeight));
    int pen = 0;
    for (unsigned char c : text) {
        if (FT_Load_Char(f.face, c, FT_LOAD_RENDER)) continue;
        const FT_GlyphSlot g = f.face->glyph;
        draw(g->bitmap, pen + g->bitmap_left, g->bitmap_top);
        pen += int(g->advance.x >> 6);
    }
    return pen;
}

}  // namespace

int textWidth(const std::string& text, int pixelHeight) {
    return layout(text, pixelHeight, [](const FT_Bitmap&, int, int) {});
}

void drawText(Frame& frame, const std::string& text, int x, int baseline, int pixelHeight,
              glm::vec4 color) {
    layout(text, pixelHeight, [&](const FT_Bitmap& bitmap, int left, int top) {
        for (unsigned row = 0; row < bitmap.rows; ++row) {
            const int py = baseline - top + int(row);
            if (py < 0 || py >= frame.height) continue;
            for (unsigned col = 0; col < bitmap.width; ++col) {
                const int px = x + left + int(col);
                if (px < 0 || px >= frame.width) continue;
                // Source-over with the glyph's coverage as alpha: C = Cs·As + Cd·(1 − As)
                const float coverage = bitmap.buffer[row * bitmap.pitch + col] / 255.0f * color.a;
                std::uint8_t* d = &frame.rgba[(std::size_t(py) * frame.width + px) * 4];
                for (int k = 0; k < 3; ++k)
                    d[k] = std::uint8_t(
                        std::lround(color[k] * 255.0f * coverage + d[k] * (1.0f - coverage)));
                d[3] = std::uint8_t(std::lround(255.0f * coverage + d[3] * (1.0f - coverage)));
            }
        }
    });
}

}  // namespace facet
