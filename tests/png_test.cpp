// PNG output decoded again by libspng's decoder: the same pixels at every compression level,
// whether encoded at once or streamed band by band into a file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>

#include <libdeflate.h>
#include <spng.h>
#include <zlib.h>

#include <tbb/task_arena.h>
#include <facet/facet.hpp>

namespace facet {
namespace {

std::vector<std::uint8_t> decode(const std::vector<std::uint8_t>& png, int format,
                                 spng_ihdr& header) {
    std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)> ctx(spng_ctx_new(0), spng_ctx_free);
    EXPECT_EQ(spng_set_png_buffer(ctx.get(), png.data(), png.size()), 0);
    EXPECT_EQ(spng_get_ihdr(ctx.get(), &header), 0);
    std::size_t size = 0;
    EXPECT_EQ(spng_decoded_image_size(ctx.get(), format, &size), 0);
    std::vector<std::uint8_t> pixels(size);
    EXPECT_EQ(spng_decode_image(ctx.get(), pixels.data(), size, format, 0), 0);
    return pixels;
}

TEST(Png, DecodesToTheSamePixelsAtEveryLevel) {
    Frame frame;
    frame.width = 97;  // odd sizes: no row happens to align
    frame.height = 31;
    frame.rgba.resize(std::size_t(frame.width) * frame.height * 4);
    std::mt19937 rng(3);
    for (std::size_t i = 0; i < frame.rgba.size(); ++i)
        frame.rgba[i] = std::uint8_t(i % 7 == 0 ? rng() : i / 97);  // noise over gradients
    for (int level : {0, 1, 2, 3, 6, 9}) {  // stored, igzip's two, libdeflate's
        spng_ihdr header{};
        const std::vector<std::uint8_t> rgba =
            decode(encodePng(frame, true, level), SPNG_FMT_RGBA8, header);
        EXPECT_EQ(header.width, 97u);
        EXPECT_EQ(header.color_type, SPNG_COLOR_TYPE_TRUECOLOR_ALPHA);
        EXPECT_TRUE(std::ranges::equal(rgba, frame.rgba)) << "level " << level;
        const std::vector<std::uint8_t> rgb =
            decode(encodePng(frame, false, level), SPNG_FMT_RGB8, header);
        EXPECT_EQ(header.color_type, SPNG_COLOR_TYPE_TRUECOLOR);
        ASSERT_EQ(rgb.size(), frame.rgba.size() / 4 * 3);
        for (std::size_t p = 0; p < rgb.size() / 3; ++p)
            for (int k = 0; k < 3; ++k)
                ASSERT_EQ(rgb[3 * p + k], frame.rgba[4 * p + k]) << "level " << level;
    }
    EXPECT_THROW(encodePng(frame, false, 10), Error);
}

// The filter type of each row of a PNG (its first byte, once the IDAT chunks are inflated by
// zlib): whether the encoder chooses among all five.
// The PNG's zlib stream: its IDAT chunks' data one after another.
std::vector<std::uint8_t> zlibStreamOf(const std::vector<std::uint8_t>& png) {
    std::vector<std::uint8_t> zlibStream;
    for (std::size_t at = 8; at + 12 <= png.size();) {
        const std::size_t length = std::size_t(png[at]) << 24 | std::size_t(png[at + 1]) << 16 |
                                   std::size_t(png[at + 2]) << 8 | png[at + 3];
        if (std::equal(&png[at + 4], &png[at + 8], "IDAT"))
            zlibStream.insert(zlibStream.end(), &png[at + 8], &png[at + 8] + length);
        at += 12 + length;
    }
    return zlibStream;
}

// The PNG's filtered rows, inflated by zlib.
std::vector<std::uint8_t> filteredRowsOf(const std::vector<std::uint8_t>& png) {
    const std::vector<std::uint8_t> zlibStream = zlibStreamOf(png);
    std::vector<std::uint8_t> rows(1 << 23);
    uLongf size = uLongf(rows.size());
    EXPECT_EQ(uncompress(rows.data(), &size, zlibStream.data(), uLong(zlibStream.size())), Z_OK);
    rows.resize(size);
    return rows;
}

std::vector<int> filterTypesOf(const std::vector<std::uint8_t>& png, std::size_t rowBytes) {
    const std::vector<std::uint8_t> rows = filteredRowsOf(png);
    std::vector<int> types;
    for (std::size_t at = 0; at < rows.size(); at += rowBytes + 1) types.push_back(rows[at]);
    return types;
}

// A render-like 1080p frame: flat background, gradients and noise.
Frame renderLikeFrame() {
    Frame frame;
    frame.width = 1920;
    frame.height = 1080;
    frame.rgba.assign(std::size_t(frame.width) * frame.height * 4, 255);
    std::mt19937 rng(11);
    for (int y = 200; y < 900; ++y)
        for (int x = 300 + y % 50; x < 1500; ++x)
            for (int k = 0; k < 3; ++k)
                frame.rgba[(std::size_t(y) * frame.width + x) * 4 + k] =
                    std::uint8_t(y % 3 == 0 ? rng() % 8 + x / 8 : (x + 2 * y) / 11 + 40 * k);
    return frame;
}

// A frame large enough to be compressed in stripes (11 of them), in parallel, and the stripes'
// streams joined (igzip's full flushes; libdeflate's by io/deflate_join.hpp): it decodes to its
// pixels at every level, and hardly larger than compressed whole.
TEST(Png, AFrameCompressedInStripesDecodesToItsPixels) {
    const Frame frame = renderLikeFrame();
    for (int level : {0, 1, 2, 6}) {
        spng_ihdr header{};
        const std::vector<std::uint8_t> png = encodePng(frame, false, level);
        const std::vector<std::uint8_t> rgb = decode(png, SPNG_FMT_RGB8, header);
        ASSERT_EQ(rgb.size(), frame.rgba.size() / 4 * 3);
        for (std::size_t p = 0; p < rgb.size() / 3; ++p)
            for (int k = 0; k < 3; ++k)
                ASSERT_EQ(rgb[3 * p + k], frame.rgba[4 * p + k]) << "level " << level;
        if (level != 6) continue;
        // Against the same rows compressed whole by libdeflate: the stripes' separate starts
        // cost little (0.2% on a rendered frame).
        const std::vector<std::uint8_t> rows = filteredRowsOf(png);
        libdeflate_compressor* compressor = libdeflate_alloc_compressor(6);
        std::vector<std::uint8_t> whole(libdeflate_zlib_compress_bound(compressor, rows.size()));
        const std::size_t wholeSize = libdeflate_zlib_compress(compressor, rows.data(), rows.size(),
                                                               whole.data(), whole.size());
        libdeflate_free_compressor(compressor);
        EXPECT_LE(double(zlibStreamOf(png).size()), 1.005 * double(wholeSize));
    }
}

// The same bytes on one thread as on every core: the stripes are cut by the image's size alone.
// (They were once at most 4 a thread, so that one thread cut a 1080p frame into 4 and two
// threads into 8.)
TEST(Png, TheBytesDoNotDependOnTheThreads) {
    const Frame frame = renderLikeFrame();
    for (int level : {2, 6}) {
        std::vector<std::uint8_t> alone;
        tbb::task_arena(1).execute([&] { alone = encodePng(frame, false, level); });
        EXPECT_EQ(alone, encodePng(frame, false, level)) << "level " << level;
    }
}

// Paeth's predictor as the PNG specification (§9.4) writes it, ties to a, then b.
int paethPredictor(int a, int b, int c) {
    const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
    if (pa <= pb && pa <= pc) return a;
    return pb <= pc ? b : c;
}

// Rows that each of the five filters suits best (by the least sum of magnitudes, as libpng
// chooses): random bytes (None), a horizontal ramp (Sub), a row repeating the one above (Up),
// the mean of the left and the above (Average), and Paeth's prediction itself over a row of
// small random numbers, where its ties (b and c as near) are many. Every filter is chosen, and
// libspng decodes the pixels back.
TEST(Png, ChoosesEachRowsFilterAndDecodesBack) {
    Frame frame;
    frame.width = 64;
    frame.height = 42;
    frame.rgba.resize(std::size_t(frame.width) * frame.height * 4);
    std::mt19937 rng(9);
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x)
            for (int k = 0; k < 4; ++k) {
                std::uint8_t& v = frame.rgba[(std::size_t(y) * frame.width + x) * 4 + k];
                const int above = y > 0 ? frame.pixel(x, y - 1)[k] : 0;
                const int left = x > 0 ? frame.pixel(x - 1, y)[k] : 0;
                const int aboveLeft = x > 0 && y > 0 ? frame.pixel(x - 1, y - 1)[k] : 0;
                switch (y % 7) {
                    case 0:
                        v = std::uint8_t(rng());
                        break;
                    case 1:
                        v = std::uint8_t(7 * x + 50 * k);
                        break;
                    case 2:
                        v = std::uint8_t(above);
                        break;
                    case 3:
                        v = std::uint8_t((above + left) / 2 + x % 2);
                        break;
                    case 4:
                        v = std::uint8_t(3 * x + 5 * y + 20 * k);
                        break;
                    case 5:
                        v = std::uint8_t(rng() % 21);
                        break;
                    case 6:
                        v = std::uint8_t(x == 0 ? rng() % 21
                                                : paethPredictor(left, above, aboveLeft));
                        break;
                }
            }
    const std::vector<std::uint8_t> png = encodePng(frame, true);
    const std::vector<int> types = filterTypesOf(png, std::size_t(frame.width) * 4);
    ASSERT_EQ(types.size(), std::size_t(frame.height));
    for (int type = 0; type < 5; ++type)
        EXPECT_NE(std::count(types.begin(), types.end(), type), 0) << "filter " << type;
    spng_ihdr header{};
    EXPECT_TRUE(std::ranges::equal(decode(png, SPNG_FMT_RGBA8, header), frame.rgba));
}

// The filter libpng's heuristic chooses for a row, byte by byte from the specification's
// predictors: the least sum of the filtered bytes' magnitudes read as signed, ties to the earlier
// filter; the first row (nothing above) tries None and Sub alone.
int leastCostFilter(const std::uint8_t* row, const std::uint8_t* above, std::size_t bytes,
                    std::size_t pixel) {
    long least = -1;
    int chosen = 0;
    for (int filter = 0; filter < (above ? 5 : 2); ++filter) {
        long cost = 0;
        for (std::size_t x = 0; x < bytes; ++x) {
            const int a = x >= pixel ? row[x - pixel] : 0, b = above ? above[x] : 0;
            const int c = above && x >= pixel ? above[x - pixel] : 0;
            const int predicted = filter == 0   ? 0
                                  : filter == 1 ? a
                                  : filter == 2 ? b
                                  : filter == 3 ? (a + b) / 2
                                                : paethPredictor(a, b, c);
            cost += std::abs(int(std::int8_t(std::uint8_t(row[x] - predicted))));
        }
        if (least < 0 || cost < least) least = cost, chosen = filter;
    }
    return chosen;
}

// A byte of a row of the kind `kind` (0 to 11), at (x, y) in channel k under `above`.
int testByte(int kind, int x, int y, int k, int above, std::mt19937& rng) {
    switch (kind) {
        case 0:  // noise
            return int(rng());
        case 1:  // a ramp
            return 9 * x + 40 * k;
        case 2:  // the row above, nearly
            return above + int(rng() % 3);
        case 3:  // a + b past 255
            return 200 + int(rng() % 56);
        case 4:  // differences of ±128
            return (x + y) % 2 ? 0 : 128;
        case 5:  // Paeth's ties
            return int(rng() % 4);
        case 6:  // a plane
            return 3 * x + 5 * y + 20 * k;
        case 7:  // sparse changes
            return x % 7 == 0 ? int(rng()) : above;
        case 8:
            return 255 - above;
        case 9:  // the row above
            return above;
        default:  // zeros (below zeros)
            return 0;
    }
}

// Every row's filter is the one of least cost, for rows that end anywhere within the lanes (1 to
// 1000 bytes) and bytes that test the lanes' arithmetic: sums past 255 (Average), differences of
// −128 and 128 (magnitudes), Paeth's ties, runs that favour each filter, and rows the same as the
// one above (Up's, or None's when all zero), which are judged without the costs' passes.
TEST(Png, EachRowsFilterIsTheOneOfLeastCost) {
    std::mt19937 rng(17);
    for (int width : {1, 2, 3, 5, 17, 21, 22, 43, 64, 97, 333}) {
        Frame frame;
        frame.width = width;
        frame.height = 48;
        frame.rgba.resize(std::size_t(width) * frame.height * 4);
        for (int y = 0; y < frame.height; ++y)
            for (int x = 0; x < width; ++x)
                for (int k = 0; k < 4; ++k) {
                    const int above = y > 0 ? frame.pixel(x, y - 1)[k] : 0;
                    const int v = testByte(y % 12, x, y, k, above, rng);
                    frame.rgba[(std::size_t(y) * width + x) * 4 + k] = std::uint8_t(v);
                }
        for (bool alpha : {false, true}) {
            const std::size_t pixel = alpha ? 4 : 3, bytes = std::size_t(width) * pixel;
            std::vector<std::uint8_t> packed(bytes * frame.height);
            for (std::size_t p = 0; p < packed.size() / pixel; ++p)
                for (std::size_t k = 0; k < pixel; ++k)
                    packed[p * pixel + k] = frame.rgba[4 * p + k];
            const std::vector<std::uint8_t> png = encodePng(frame, alpha);
            const std::vector<int> types = filterTypesOf(png, bytes);
            ASSERT_EQ(types.size(), std::size_t(frame.height));
            for (int y = 0; y < frame.height; ++y) {
                const std::uint8_t* row = &packed[std::size_t(y) * bytes];
                EXPECT_EQ(types[y],
                          leastCostFilter(row, y > 0 ? row - bytes : nullptr, bytes, pixel))
                    << "width " << width << (alpha ? " RGBA" : " RGB") << ", row " << y;
            }
            spng_ihdr header{};
            const std::vector<std::uint8_t> decoded =
                decode(png, alpha ? SPNG_FMT_RGBA8 : SPNG_FMT_RGB8, header);
            EXPECT_EQ(decoded, packed) << "width " << width;
        }
    }
}

TEST(Png, ARenderedFramesAlphaSurvivesEncoding) {
    // A sphere over a background of alpha 0.5: decoded, the background's alpha is 0.5·255 =
    // 127.5 → 128 (half to even, as GL converts), the sphere's 255; with no alpha asked for,
    // three channels.
    Scene scene;
    scene.instances.push_back(
        {std::make_shared<const Mesh>(makeSphere(2)), glm::mat4(1.0f), std::nullopt});
    scene.camera.eye = {0, 0, 4};
    RenderOptions options;
    options.width = 64, options.height = 48;
    options.background = {0.2f, 0.4f, 0.6f, 0.5f};
    const Frame frame = render(scene, options);
    spng_ihdr header{};
    const std::vector<std::uint8_t> rgba = decode(encodePng(frame, true), SPNG_FMT_RGBA8, header);
    EXPECT_EQ(header.color_type, SPNG_COLOR_TYPE_TRUECOLOR_ALPHA);
    EXPECT_EQ(rgba[3], 128);                                    // a corner: background
    EXPECT_EQ(rgba[(std::size_t(24) * 64 + 32) * 4 + 3], 255);  // the middle: the sphere
    EXPECT_EQ(rgba[0], 51);                                     // 0.2·255
    decode(encodePng(frame, false), SPNG_FMT_RGB8, header);
    EXPECT_EQ(header.color_type, SPNG_COLOR_TYPE_TRUECOLOR);
}

// A frame of noise over gradients, odd sizes so that no row happens to align.
Frame noiseFrame(int width, int height) {
    Frame frame;
    frame.width = width;
    frame.height = height;
    frame.rgba.resize(std::size_t(width) * height * 4);
    std::mt19937 rng(5);
    for (std::size_t i = 0; i < frame.rgba.size(); ++i)
        frame.rgba[i] = std::uint8_t(i % 5 == 0 ? rng() : i / 61);
    return frame;
}

// Rows [first, first + count) of a frame, as a band of it.
Frame bandOf(const Frame& frame, int first, int count) {
    Frame band;
    band.width = frame.width;
    band.height = count;
    band.firstRow = first;
    const auto begin = frame.rgba.begin() + std::ptrdiff_t(first) * frame.width * 4;
    band.rgba.assign(begin, begin + std::ptrdiff_t(count) * frame.width * 4);
    return band;
}

std::vector<std::uint8_t> fileBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const std::filesystem::path kStreamed =
    std::filesystem::temp_directory_path() / ("facet_png_test_" + std::to_string(::getpid()));

// The frame streamed into kStreamed at `level`, `rows` rows a band.
void streamFrame(const Frame& frame, bool alpha, int level, int rows) {
    OutputFile file(kStreamed.string());
    PngStream png(file, frame.width, frame.height, alpha, level);
    for (int first = 0; first < frame.height; first += rows)
        png.addRows(bandOf(frame, first, std::min(rows, frame.height - first)));
    png.finish();
    file.commit();
}

// The streamed file decoded, against the frame.
void expectStreamedPixels(const Frame& frame, bool alpha, const std::string& what) {
    spng_ihdr header{};
    const std::vector<std::uint8_t> rgba = decode(fileBytes(kStreamed), SPNG_FMT_RGBA8, header);
    EXPECT_EQ(header.height, std::uint32_t(frame.height)) << what;
    ASSERT_EQ(rgba.size(), frame.rgba.size()) << what;
    for (std::size_t i = 0; i < rgba.size(); ++i)
        ASSERT_EQ(rgba[i], alpha || i % 4 != 3 ? frame.rgba[i] : 255) << what << ", byte " << i;
}

// Streamed by igzip (level 2) or zlib (6).
TEST(PngStream, BandsStreamedIntoAFileDecodeToTheWholeFrame) {
    const Frame frame = noiseFrame(61, 47);
    for (int level : {2, 6})
        for (bool alpha : {true, false})
            for (int rows : {1, 10, 47}) {
                const std::string what = "level " + std::to_string(level) + ", bands of " +
                                         std::to_string(rows) +
                                         (alpha ? " rows, RGBA" : " rows, RGB");
                streamFrame(frame, alpha, level, rows);
                // In one band, the same bytes as the frame encoded at once; in more (compressed
                // by a streaming deflate), the same pixels.
                if (rows == frame.height)
                    EXPECT_EQ(fileBytes(kStreamed), encodePng(frame, alpha, level)) << what;
                expectStreamedPixels(frame, alpha, what);
            }
    std::filesystem::remove(kStreamed);
}

// A stream of several megabytes (noise, which hardly compresses) comes out of igzip in many
// pieces, each its IDAT chunk, the rows in bands of every size.
TEST(PngStream, ALargeStreamComesInManyChunks) {
    const Frame frame = noiseFrame(1201, 1003);
    for (int rows : {7, 100, 600}) {
        streamFrame(frame, true, 2, rows);
        const std::vector<std::uint8_t> png = fileBytes(kStreamed);
        int chunks = 0;
        for (std::size_t at = 8; at + 12 <= png.size();) {
            const std::size_t length = std::size_t(png[at]) << 24 | std::size_t(png[at + 1]) << 16 |
                                       std::size_t(png[at + 2]) << 8 | png[at + 3];
            chunks += std::equal(&png[at + 4], &png[at + 8], "IDAT");
            at += 12 + length;
        }
        EXPECT_GE(chunks, 2) << "bands of " << rows;
        expectStreamedPixels(frame, true, "bands of " + std::to_string(rows));
    }
    std::filesystem::remove(kStreamed);
}

TEST(PngStream, RowsOutOfOrderOrMissingAreRefusedAndNoFileIsLeft) {
    const Frame frame = noiseFrame(16, 12);
    std::filesystem::remove(kStreamed);
    {
        OutputFile file(kStreamed.string());
        PngStream png(file, 16, 12, false, 6);
        png.addRows(bandOf(frame, 0, 4));
        EXPECT_THROW(png.addRows(bandOf(frame, 6, 4)), Error);               // rows 4 and 5 skipped
        EXPECT_THROW(png.addRows(bandOf(noiseFrame(15, 12), 4, 4)), Error);  // another width
        png.addRows(bandOf(frame, 4, 4));
        EXPECT_THROW(png.finish(), Error);  // rows 8 to 11 never came
    }                                       // never committed
    EXPECT_FALSE(std::filesystem::exists(kStreamed));
    for (const auto& entry : std::filesystem::directory_iterator(kStreamed.parent_path()))
        EXPECT_EQ(entry.path().filename().string().rfind("." + kStreamed.filename().string(), 0),
                  std::string::npos)
            << "a temporary file is left: " << entry.path();
}

}  // namespace
}  // namespace facet
