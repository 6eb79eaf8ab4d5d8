// Animated GIF through giflib: one palette for every frame (median cut over the frames'
// pixels, giflib's GifQuantizeBuffer), each pixel its nearest palette color, the frames looped.
#include <facet/error.hpp>
#include <facet/io.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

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

std::vector<std::uint8_t> encodeGif(const std::vector<const Frame*>& frames, double fps) {
    if (frames.empty()) throw Error("GIF", "has no frames");
    const int width = frames.front()->width, height = frames.front()->height;
    const std::size_t pixels = std::size_t(width) * height;
    for (const Frame* f : frames)
        if (f->width != width || f->height != height)
            throw Error("GIF", "frames of different sizes");

    // The palette: median cut over an even sample of all the frames' pixels.
    const std::size_t total = pixels * frames.size();
    const std::size_t step = std::max<std::size_t>(1, total / kPalettePixels);
    std::vector<GifByteType> r, g, b;
    for (std::size_t i = 0; i < total; i += step) {
        const std::uint8_t* p = &frames[i / pixels]->rgba[(i % pixels) * 4];
        r.push_back(p[0]), g.push_back(p[1]), b.push_back(p[2]);
    }
    int colors = 256;
    std::vector<GifColorType> palette(256);
    std::vector<GifByteType> sampleIndices(r.size());
    if (GifQuantizeBuffer(unsigned(r.size()), 1, &colors, r.data(), g.data(), b.data(),
                          sampleIndices.data(), palette.data()) != GIF_OK)
        throw Error("GIF", "cannot choose a palette");
    // Each color (5 bits a channel) to its nearest palette entry, once.
    std::vector<GifByteType> nearest(1 << 15);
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

    std::vector<std::uint8_t> out;
    int error = 0;
    GifFileType* gif = EGifOpen(&out, writeToVector, &error);
    if (!gif) fail(error);
    struct Close {
        GifFileType* gif;
        ~Close() {
            if (gif) EGifCloseFile(gif, nullptr);
        }
    } close{gif};
    int bits = 1;
    while ((1 << bits) < colors) ++bits;
    ColorMapObject* map = GifMakeMapObject(1 << bits, nullptr);
    if (!map) throw std::bad_alloc();
    for (int k = 0; k < (1 << bits); ++k) map->Colors[k] = k < colors ? palette[k] : GifColorType{};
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
    GraphicsControlBlock control{};
    control.DisposalMode = DISPOSE_DO_NOT;
    control.DelayTime = std::max(1, int(std::lround(100.0 / fps)));  // hundredths of a second
    control.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType controlBytes[4];
    EGifGCBToExtension(&control, controlBytes);
    std::vector<GifByteType> row(static_cast<std::size_t>(width));
    for (const Frame* f : frames) {
        if (EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, 4, controlBytes) != GIF_OK ||
            EGifPutImageDesc(gif, 0, 0, width, height, false, nullptr) != GIF_OK)
            fail(gif->Error);
        for (int y = 0; y < height; ++y) {
            const std::uint8_t* p = f->pixel(0, y);
            for (int x = 0; x < width; ++x, p += 4)
                row[x] = nearest[(p[0] >> 3) << 10 | (p[1] >> 3) << 5 | (p[2] >> 3)];
            if (EGifPutLine(gif, row.data(), width) != GIF_OK) fail(gif->Error);
        }
    }
    close.gif = nullptr;
    if (EGifCloseFile(gif, &error) != GIF_OK) fail(error);
    return out;
}

}  // namespace facet
