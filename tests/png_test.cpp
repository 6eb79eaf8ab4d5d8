// PNG output decoded again by libspng's decoder: the same pixels at every compression level,
// whether encoded at once or streamed band by band into a file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <random>

#include <spng.h>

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
    for (int level : {0, 1, 6, 9}) {
        spng_ihdr header{};
        const std::vector<std::uint8_t> rgba =
            decode(encodePng(frame, true, level), SPNG_FMT_RGBA8, header);
        EXPECT_EQ(header.width, 97u);
        EXPECT_EQ(header.color_type, SPNG_COLOR_TYPE_TRUECOLOR_ALPHA);
        EXPECT_EQ(rgba, frame.rgba) << "level " << level;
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

TEST(PngStream, BandsStreamedIntoAFileDecodeToTheWholeFrame) {
    const Frame frame = noiseFrame(61, 47);
    for (bool alpha : {true, false}) {
        for (int rows : {1, 10, 47}) {
            {
                OutputFile file(kStreamed.string());
                PngStream png(file, frame.width, frame.height, alpha, 6);
                for (int first = 0; first < frame.height; first += rows)
                    png.addRows(bandOf(frame, first, std::min(rows, frame.height - first)));
                png.finish();
                file.commit();
            }
            // The same bytes as the frame encoded at once: one encoder, fed row by row.
            EXPECT_EQ(fileBytes(kStreamed), encodePng(frame, alpha, 6))
                << "bands of " << rows << (alpha ? " rows, RGBA" : " rows, RGB");
            spng_ihdr header{};
            const std::vector<std::uint8_t> rgba =
                decode(fileBytes(kStreamed), SPNG_FMT_RGBA8, header);
            if (alpha) EXPECT_EQ(rgba, frame.rgba);
            EXPECT_EQ(header.height, 47u);
        }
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
