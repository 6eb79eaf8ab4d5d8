// Animated WebP through libwebp's WebPAnimEncoder (libwebpmux): each frame imported as RGBA (or
// RGB), encoded as libwebp sees fit against the frames before it (a key frame or a difference,
// lossy and lossless mixed where lossy was asked for), the frames given their timestamps.
#include <facet/error.hpp>
#include <facet/io.hpp>

#include <cmath>
#include <string>

#include <webp/encode.h>
#include <webp/mux.h>

namespace facet {

static_assert(kWebpMaxSide == WEBP_MAX_DIMENSION);

struct AnimatedWebp::Encoder {
    WebPAnimEncoder* encoder = nullptr;
    WebPConfig config;
    int width = 0, height = 0;
    bool withAlpha = false;
    double frameMs = 0;
    int frames = 0;

    ~Encoder() {
        if (encoder) WebPAnimEncoderDelete(encoder);
    }

    // libwebp's own words for what went wrong, or the picture's error code.
    [[noreturn]] void fail(const std::string& what) const {
        const char* why = encoder ? WebPAnimEncoderGetError(encoder) : nullptr;
        throw Error("WebP", what + (why && *why ? std::string(": ") + why : std::string()));
    }

    // The timestamp of frame k in milliseconds (rounded from k frames of 1/fps s each, so that
    // the frames' durations add up to the whole).
    int timestamp(int k) const { return int(std::lround(k * frameMs)); }
};

AnimatedWebp::AnimatedWebp(int width, int height, bool withAlpha, const WebpOptions& options)
    : encoder_(std::make_unique<Encoder>()) {
    validateImageSize(width, height);
    if (width > kWebpMaxSide || height > kWebpMaxSide)
        throw Error("WebP", "holds images up to " + std::to_string(kWebpMaxSide) + " a side, not " +
                                std::to_string(width) + "x" + std::to_string(height));
    if (!(options.quality >= 0.0f && options.quality <= 100.0f))
        throw Error("WebP quality", "must lie in 0 to 100");
    if (!(options.fps >= 0.1 && options.fps <= 100.0))
        throw Error("WebP", "frames a second must lie in 0.1 to 100");
    Encoder& e = *encoder_;
    e.width = width, e.height = height, e.withAlpha = withAlpha;
    e.frameMs = 1000.0 / options.fps;
    if (!WebPConfigInit(&e.config)) throw Error("WebP", "libwebp's version does not match");
    e.config.lossless = options.lossless ? 1 : 0;
    e.config.quality = options.quality;
    e.config.method = 4;        // libwebp's default trade of speed against size
    e.config.thread_level = 1;  // its analysis and filtering on a second thread
    WebPAnimEncoderOptions animation;
    if (!WebPAnimEncoderOptionsInit(&animation))
        throw Error("WebP", "libwebp's version does not match");
    animation.anim_params.loop_count = 0;              // forever
    if (withAlpha) animation.anim_params.bgcolor = 0;  // the canvas transparent, not white
    animation.allow_mixed = options.lossless ? 0 : 1;
    e.encoder = WebPAnimEncoderNew(width, height, &animation);
    if (!e.encoder) throw Error("WebP", "cannot create an encoder");
}

AnimatedWebp::~AnimatedWebp() = default;

void AnimatedWebp::add(const Frame& frame) {
    Encoder& e = *encoder_;
    if (frame.width != e.width || frame.height != e.height)
        throw Error("WebP", "a frame of " + std::to_string(frame.width) + "x" +
                                std::to_string(frame.height) + " in an animation of " +
                                std::to_string(e.width) + "x" + std::to_string(e.height));
    WebPPicture picture;
    if (!WebPPictureInit(&picture)) throw Error("WebP", "libwebp's version does not match");
    picture.width = e.width, picture.height = e.height;
    picture.use_argb = 1;
    struct Free {
        WebPPicture& p;
        ~Free() { WebPPictureFree(&p); }
    } free{picture};
    const int stride = e.width * 4;
    // Opaque frames' alpha is dropped, so that the file has none.
    const int imported = e.withAlpha ? WebPPictureImportRGBA(&picture, frame.rgba.data(), stride)
                                     : WebPPictureImportRGBX(&picture, frame.rgba.data(), stride);
    if (!imported) throw Error("WebP", "out of memory for a frame");
    if (!WebPAnimEncoderAdd(e.encoder, &picture, e.timestamp(e.frames), &e.config))
        e.fail("cannot encode frame " + std::to_string(e.frames));
    ++e.frames;
}

std::vector<std::uint8_t> AnimatedWebp::finish() {
    Encoder& e = *encoder_;
    if (e.frames == 0) throw Error("WebP", "has no frames");
    // The end of the last frame, which gives it its duration.
    if (!WebPAnimEncoderAdd(e.encoder, nullptr, e.timestamp(e.frames), nullptr))
        e.fail("cannot end the animation");
    WebPData data;
    WebPDataInit(&data);
    if (!WebPAnimEncoderAssemble(e.encoder, &data)) e.fail("cannot assemble the animation");
    std::vector<std::uint8_t> bytes(data.bytes, data.bytes + data.size);
    WebPDataClear(&data);
    return bytes;
}

}  // namespace facet
