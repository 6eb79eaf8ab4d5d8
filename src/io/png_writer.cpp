// PNG through libspng.
#include <facet/error.hpp>
#include <facet/io.hpp>

#include <memory>

#include <spng.h>

namespace facet {

std::vector<std::uint8_t> encodePng(const Frame& frame, bool withAlpha) {
    std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)> ctx(spng_ctx_new(SPNG_CTX_ENCODER),
                                                            spng_ctx_free);
    if (!ctx) throw Error("PNG", "cannot create an encoder");
    spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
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
