// Animated GIF through giflib: one palette for every frame (median cut over an even sample of the
// frames' pixels, giflib's GifQuantizeBuffer), each pixel its nearest palette color, the frames
// looped. The sample is taken as the frames come (the first pass), so that a long sequence of
// large frames is never held whole; the frames are then written as they come again.
#include <facet/error.hpp>
#include <facet/io.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>

#include <gif_lib.h>

namespace facet {
namespace {

// Pixels the palette is chosen from, at most: every frame's, or an even sample of them.
constexpr std::size_t kPalettePixels = std::size_t(1) << 22;

int writeToVector(GifFileType* gif, const GifByteType* data, int length) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(gif->UserData);
    out->insert(out->end(), data, data + length);
    return length;
}

[[noreturn]] void fail(int code) {
    throw Error("GIF", std::string("cannot encode: ") + GifErrorString(code));
}

}  // namespace

struct AnimatedGif::Encoder {
    int width = 0, height = 0, frames = 0;
    double fps = 12;
    std::size_t pixels = 0, step = 1;  // a frame's pixels; every step-th of all is sampled
    int sampled = 0, added = 0;        // frames so far in each pass
    std::vector<GifByteType> r, g, b;  // the sample
    std::vector<GifByteType> nearest;  // each 15-bit color's palette entry
    std::vector<std::uint8_t> out;
    GifFileType* gif = nullptr;
    GifByteType control[4] = {};  // each frame's graphics control extension

    ~Encoder() {
        if (gif) EGifCloseFile(gif, nullptr);
    }

    void checkSize(const Frame& frame) const {
        if (frame.width != width || frame.height != height)
            throw Error("GIF", "a frame of " + std::to_string(frame.width) + "x" +
                                   std::to_string(frame.height) + " in an animation of " +
                                   std::to_string(width) + "x" + std::to_string(height));
    }

    // The palette from the sample, each color's nearest entry, and the file's head: the screen
    // with the palette, looped forever.
    void begin() {
        int colors = 256;
        std::vector<GifColorType> palette(256);
        std::vector<GifByteType> sampleIndices(r.size());
        if (GifQuantizeBuffer(unsigned(r.size()), 1, &colors, r.data(), g.data(), b.data(),
                              sampleIndices.data(), palette.data()) != GIF_OK)
            throw Error("GIF", "cannot choose a palette");
        std::vector<GifByteType>().swap(r), std::vector<GifByteType>().swap(g),
            std::vector<GifByteType>().swap(b);
        // Each color (5 bits a channel) to its nearest palette entry, once.
        nearest.resize(1 << 15);
        for (int c = 0; c < (1 << 15); ++c) {
            const int cr = ((c >> 10) & 31) * 255 / 31, cg = ((c >> 5) & 31) * 255 / 31,
                      cb = (c & 31) * 255 / 31;
            int best = 0, bestDistance = std::numeric_limits<int>::max();
            for (int k = 0; k < colors; ++k) {
                const int dr = cr - palette[k].Red, dg = cg - palette[k].Green,
                          db = cb - palette[k].Blue;
                const int d = dr * dr + dg * dg + db * db;
                if (d < bestDistance) best = k, bestDistance = d;
            }
            nearest[c] = GifByteType(best);
        }
        int error = 0;
        gif = EGifOpen(&out, writeToVector, &error);
        if (!gif) fail(error);
        int bits = 1;
        while ((1 << bits) < colors) ++bits;
        ColorMapObject* map = GifMakeMapObject(1 << bits, nullptr);
        if (!map) throw std::bad_alloc();
        for (int k = 0; k < (1 << bits); ++k)
            map->Colors[k] = k < colors ? palette[k] : GifColorType{};
        EGifSetGifVersion(gif, true);
        const int put = EGifPutScreenDesc(gif, width, height, bits, 0, map);
        GifFreeMapObject(map);
        if (put != GIF_OK) fail(gif->Error);
        // Looped forever: the NETSCAPE2.0 application extension, loop count 0.
        const GifByteType netscape[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
        const GifByteType loop[] = {1, 0, 0};
        if (EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) != GIF_OK ||
            EGifPutExtensionBlock(gif, sizeof netscape, netscape) != GIF_OK ||
            EGifPutExtensionBlock(gif, sizeof loop, loop) != GIF_OK ||
            EGifPutExtensionTrailer(gif) != GIF_OK)
            fail(gif->Error);
        GraphicsControlBlock block{};
        block.DisposalMode = DISPOSE_DO_NOT;
        block.DelayTime = std::max(1, int(std::lround(100.0 / fps)));  // hundredths of a second
        block.TransparentColor = NO_TRANSPARENT_COLOR;
        EGifGCBToExtension(&block, control);
    }
};

AnimatedGif::AnimatedGif(int width, int height, int frames, double fps)
    : encoder_(std::make_unique<Encoder>()) {
    validateImageSize(width, height);
    if (frames < 1) throw Error("GIF", "has no frames");
    if (!(fps >= 0.1 && fps <= 100.0)) throw Error("GIF", "frames a second must lie in 0.1 to 100");
    Encoder& e = *encoder_;
    e.width = width, e.height = height, e.frames = frames, e.fps = fps;
    e.pixels = std::size_t(width) * std::size_t(height);
    e.step = std::max<std::size_t>(1, e.pixels * std::size_t(frames) / kPalettePixels);
}

AnimatedGif::~AnimatedGif() = default;

void AnimatedGif::sample(const Frame& frame) {
    Encoder& e = *encoder_;
    e.checkSize(frame);
    if (e.sampled == e.frames || e.added > 0)
        throw Error("GIF", "sampled after its " + std::to_string(e.frames) + " frames");
    // Every step-th pixel of all the frames together, counted from the first frame's first.
    const std::size_t first = std::size_t(e.sampled) * e.pixels;
    for (std::size_t i = (first + e.step - 1) / e.step * e.step; i < first + e.pixels;
         i += e.step) {
        const std::uint8_t* p = &frame.rgba[(i - first) * 4];
        e.r.push_back(p[0]), e.g.push_back(p[1]), e.b.push_back(p[2]);
    }
    ++e.sampled;
}

void AnimatedGif::add(const Frame& frame) {
    Encoder& e = *encoder_;
    e.checkSize(frame);
    if (e.sampled != e.frames)
        throw Error("GIF", "a frame added after " + std::to_string(e.sampled) + " of " +
                               std::to_string(e.frames) + " were sampled");
    if (e.added == e.frames)
        throw Error("GIF", "more than its " + std::to_string(e.frames) + " frames");
    if (!e.gif) e.begin();
    GifFileType* gif = e.gif;
    if (EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, 4, e.control) != GIF_OK ||
        EGifPutImageDesc(gif, 0, 0, e.width, e.height, false, nullptr) != GIF_OK)
        fail(gif->Error);
    std::vector<GifByteType> row(static_cast<std::size_t>(e.width));
    for (int y = 0; y < e.height; ++y) {
        const std::uint8_t* p = frame.pixel(0, y);
        for (int x = 0; x < e.width; ++x, p += 4)
            row[x] = e.nearest[(p[0] >> 3) << 10 | (p[1] >> 3) << 5 | (p[2] >> 3)];
        if (EGifPutLine(gif, row.data(), e.width) != GIF_OK) fail(gif->Error);
    }
    ++e.added;
}

std::vector<std::uint8_t> AnimatedGif::finish() {
    Encoder& e = *encoder_;
    if (e.added != e.frames)
        throw Error("GIF", std::to_string(e.added) + " of its " + std::to_string(e.frames) +
                               " frames were added");
    int error = 0;
    GifFileType* gif = e.gif;
    e.gif = nullptr;
    if (EGifCloseFile(gif, &error) != GIF_OK) fail(error);
    return std::move(e.out);
}

}  // namespace facet
