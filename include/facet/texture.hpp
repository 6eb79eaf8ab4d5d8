// A texture as GL holds one after glTexImage2D(GL_RGBA8) and glGenerateMipmap: RGBA8 texels
// with row 0 at t = 0 (the image's bottom row, OBJ's v = 0), and every mipmap level down to 1×1.
// A material's texture multiplies the color lighting gives (GL_MODULATE).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace facet {

// GL_REPEAT, GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT.
enum class TextureWrap { repeat, clampToEdge, mirroredRepeat };

// GL_NEAREST and GL_LINEAR (level 0 only, as GL's minifying filters of those names), and
// trilinear: GL_LINEAR_MIPMAP_LINEAR minifying, GL_LINEAR magnifying.
enum class TextureFilter { nearest, linear, trilinear };

struct TextureLevel {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // width × height texels, the row at t = 0 first
};

struct Texture {
    std::string name;                  // its file, or where its model holds it
    std::vector<TextureLevel> levels;  // level 0 first, each half the one before (at least 1)
    TextureWrap wrapS = TextureWrap::repeat, wrapT = TextureWrap::repeat;
    std::optional<TextureFilter> filter;  // the file's sampler's, where it names one
    bool opaque = true;                   // every texel's alpha is 255

    int width() const { return levels.empty() ? 0 : levels.front().width; }
    int height() const { return levels.empty() ? 0 : levels.front().height; }
};

// The largest side facet takes: GL_MAX_TEXTURE_SIZE on Mesa's llvmpipe.
inline constexpr int kMaxTextureSize = 16384;

// A texture of width × height RGBA8 texels given top row first (as image files store them),
// with its mipmaps, each level made from the one before as glGenerateMipmap makes it on Mesa
// (a bilinear sample at each new texel's center: the 2×2 mean where the sides are even). Throws
// facet::Error (subject `name`) for a size of 0 or beyond kMaxTextureSize.
std::shared_ptr<Texture> makeTexture(std::string name, int width, int height,
                                     std::span<const std::uint8_t> rgbaTopRowFirst);

// Decodes a PNG or a JPEG file (told by its first bytes, not its name) into a texture. Throws
// facet::Error naming the file and the problem (unreadable, truncated, not an image, too big).
std::shared_ptr<Texture> loadTexture(const std::string& path);
// The same from bytes in memory (an image embedded in a model); `name` names it in errors.
// Images larger than `maxSide` a side are refused before they are decoded.
std::shared_ptr<Texture> decodeTexture(std::span<const std::uint8_t> bytes, const std::string& name,
                                       int maxSide = kMaxTextureSize);

}  // namespace facet
