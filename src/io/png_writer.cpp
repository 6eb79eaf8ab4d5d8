// PNG through libspng: a frame at once (encodePng), or an image band by band (PngStream).
#include <facet/error.hpp>
#include <facet/io.hpp>

#include <algorithm>
#include <exception>
#include <memory>

#include <spng.h>

namespace facet {
namespace {

using Context = std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)>;

// An encoder with facet's settings, its header set; the output is the caller's to choose.
Context makeEncoder(int width, int height, bool withAlpha, int compressionLevel) {
    if (compressionLevel < 0 || compressionLevel > 9)
        throw Error("PNG compression level", "the compression level must lie in 0 to 9");
    Context ctx(spng_ctx_new(SPNG_CTX_ENCODER), spng_ctx_free);
    if (!ctx) throw Error("PNG", "cannot create an encoder");
    // One filter for every row instead of libspng's default of trying all five per row: on
    // rendered images (flat backgrounds, smooth shading) the Sub filter alone gave a file 4%
    // smaller in 60% of the time (1920×1080 bunny: 230 kB in 83 ms against 240 kB in 138 ms).
    spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_SUB);
    spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, compressionLevel);
    spng_ihdr header{};
    header.width = std::uint32_t(width);
    header.height = std::uint32_t(height);
    header.bit_depth = 8;
    header.color_type = withAlpha ? SPNG_COLOR_TYPE_TRUECOLOR_ALPHA : SPNG_COLOR_TYPE_TRUECOLOR;
    spng_set_ihdr(ctx.get(), &header);
    return ctx;
}

// RGBA pixels as the PNG holds them: as they are, or without alpha.
void packPixels(const std::uint8_t* rgba, std::size_t pixels, bool withAlpha, std::uint8_t* out) {
    if (withAlpha) {
        std::copy(rgba, rgba + 4 * pixels, out);
        return;
    }
    for (std::size_t i = 0; i < pixels; ++i)
        for (int k = 0; k < 3; ++k) out[3 * i + k] = rgba[4 * i + k];
}

Error encodingFailed(int err) {
    return Error("PNG", std::string("encoding failed: ") + spng_strerror(err));
}

}  // namespace

std::vector<std::uint8_t> encodePng(const Frame& frame, bool withAlpha, int compressionLevel) {
    Context ctx = makeEncoder(frame.width, frame.height, withAlpha, compressionLevel);
    spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
    const std::size_t pixels = std::size_t(frame.width) * frame.height;
    std::vector<std::uint8_t> packed;
    const void* image = frame.rgba.data();
    std::size_t size = frame.rgba.size();
    if (!withAlpha) {
        packed.resize(pixels * 3);
        packPixels(frame.rgba.data(), pixels, false, packed.data());
        image = packed.data();
        size = packed.size();
    }
    if (int err = spng_encode_image(ctx.get(), image, size, SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE))
        throw encodingFailed(err);
    int err = 0;
    std::size_t length = 0;
    void* buffer = spng_get_png_buffer(ctx.get(), &length, &err);
    if (!buffer) throw encodingFailed(err);
    std::vector<std::uint8_t> bytes(static_cast<std::uint8_t*>(buffer),
                                    static_cast<std::uint8_t*>(buffer) + length);
    free(buffer);
    return bytes;
}

struct PngStream::Encoder {
    Context ctx{nullptr, spng_ctx_free};
    OutputFile* out = nullptr;
    std::exception_ptr failure;  // what writing threw, inside libspng's callback

    static int write(spng_ctx*, void* user, void* bytes, std::size_t length) {
        auto* self = static_cast<Encoder*>(user);
        try {
            self->out->write(bytes, length);
            return 0;
        } catch (...) {
            self->failure = std::current_exception();
            return SPNG_IO_ERROR;
        }
    }
};

PngStream::PngStream(OutputFile& out, int width, int height, bool withAlpha, int compressionLevel)
    : encoder_(std::make_unique<Encoder>()),
      width_(width),
      height_(height),
      withAlpha_(withAlpha),
      row_(std::size_t(width) * (withAlpha ? 4 : 3)) {
    validateImageSize(width, height);
    encoder_->ctx = makeEncoder(width, height, withAlpha, compressionLevel);
    encoder_->out = &out;
    spng_set_png_stream(encoder_->ctx.get(), &Encoder::write, encoder_.get());
    if (int err = spng_encode_image(encoder_->ctx.get(), nullptr, 0, SPNG_FMT_PNG,
                                    SPNG_ENCODE_PROGRESSIVE | SPNG_ENCODE_FINALIZE))
        throw encodingFailed(err);
}

PngStream::~PngStream() = default;

void PngStream::addRows(const Frame& band) {
    if (band.width != width_ || band.firstRow != rowsDone_ || band.height > height_ - rowsDone_)
        throw Error("PNG", "rows " + std::to_string(band.firstRow) + " to " +
                               std::to_string(band.firstRow + band.height - 1) +
                               " do not follow row " + std::to_string(rowsDone_ - 1) + " of a " +
                               std::to_string(width_) + "x" + std::to_string(height_) + " image");
    for (int y = 0; y < band.height; ++y) {
        packPixels(band.pixel(0, y), std::size_t(width_), withAlpha_, row_.data());
        const int err = spng_encode_row(encoder_->ctx.get(), row_.data(), row_.size());
        if (encoder_->failure) std::rethrow_exception(encoder_->failure);
        // The last row ends the image (and, with SPNG_ENCODE_FINALIZE, the file).
        if (err && !(err == SPNG_EOI && rowsDone_ + y == height_ - 1)) throw encodingFailed(err);
    }
    rowsDone_ += band.height;
}

void PngStream::finish() {
    if (rowsDone_ != height_)
        throw Error("PNG", "the image ends at row " + std::to_string(rowsDone_ - 1) + " of " +
                               std::to_string(height_));
}

}  // namespace facet
