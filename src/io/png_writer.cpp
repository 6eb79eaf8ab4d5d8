// PNG through libspng.
#include <facet/error.hpp>
#include <facet/io.hpp>

#include <memory>

#include <spng.h>

namespace facet {

std::vector<std::uint8_t> encodePng(const Frame& frame, bool withAlpha, int compressionLevel) {
    if (compressionLevel < 0 || compressionLevel > 9)
        throw Error("PNG compression level", "the compression level must lie in 0 to 9");
    std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)> ctx(spng_ctx_new(SPNG_CTX_ENCODER),
                                                            spng_ctx_free);
    if (!ctx) throw Error("PNG", "cannot create an encoder");
    spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
    // One filter for every row instead of libspng's default of trying all five per row: on
    // rendered images (flat backgrounds, smooth shading) the Sub filter alone gave a file 4%
    // smaller in 60% of the time (1920×1080 bunny: 230 kB in 83 ms against 240 kB in 138 ms).
    spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_SUB);
    spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, compressionLevel);
    spng_ihdr header{};
    header.width = std::uint32_t(frame.width);
    header.height = std::uint32_t(frame.height);
    header.bit_depth = 8;
    header.color_type = withAlpha ? SPNG_COLOR_TYPE_TRUECOLOR_ALPHA : SPNG_COLOR_TYPE_TRUECOLOR;
    spng_set_ihdr(ctx.get(), &header);

    std::vector<std::uint8_t> rgb;
    const void* pixels = frame.rgba.data();
    std::size_t size = frame.rgba.size();
    if (!withAlpha) {
        rgb.resize(std::size_t(frame.width) * frame.height * 3);
        for (std::size_t i = 0, n = std::size_t(frame.width) * frame.height; i < n; ++i)
            for (int k = 0; k < 3; ++k) rgb[3 * i + k] = frame.rgba[4 * i + k];
        pixels = rgb.data();
        size = rgb.size();
    }
    if (int err = spng_encode_image(ctx.get(), pixels, size, SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE))
        throw Error("PNG", std::string("encoding failed: ") + spng_strerror(err));
    int err = 0;
    std::size_t length = 0;
    void* buffer = spng_get_png_buffer(ctx.get(), &length, &err);
    if (!buffer) throw Error("PNG", std::string("encoding failed: ") + spng_strerror(err));
    std::vector<std::uint8_t> bytes(static_cast<std::uint8_t*>(buffer),
                                    static_cast<std::uint8_t*>(buffer) + length);
    free(buffer);
    return bytes;
}

}  // namespace facet
