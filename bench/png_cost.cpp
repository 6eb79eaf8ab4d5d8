// What writing a frame as PNG costs: facet's encoder (each row's filter chosen; igzip at levels 1
// and 2, libdeflate at 3 to 9) against the one it replaced (libspng over zlib, the Sub filter on
// every row), alternated on the same rendered frames; median time and file size at each level.
//
//   png_cost [--frames N] [--size WxH] [--scene NAME]
#include <spng.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <facet/facet.hpp>

#include "bench_args.hpp"

namespace {

using namespace facet;
using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The encoder facet had before: libspng, zlib at `level`, the Sub filter on every row.
std::size_t encodeAsBefore(const Frame& frame, int level) {
    std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)> ctx(spng_ctx_new(SPNG_CTX_ENCODER),
                                                            spng_ctx_free);
    spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
    spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_SUB);
    spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, level);
    spng_ihdr header{};
    header.width = std::uint32_t(frame.width);
    header.height = std::uint32_t(frame.height);
    header.bit_depth = 8;
    header.color_type = SPNG_COLOR_TYPE_TRUECOLOR;
    spng_set_ihdr(ctx.get(), &header);
    std::vector<std::uint8_t> rgb(std::size_t(frame.width) * frame.height * 3);
    for (std::size_t i = 0; i < rgb.size() / 3; ++i)
        for (int k = 0; k < 3; ++k) rgb[3 * i + k] = frame.rgba[4 * i + k];
    spng_encode_image(ctx.get(), rgb.data(), rgb.size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE);
    std::size_t length = 0;
    int err = 0;
    void* png = spng_get_png_buffer(ctx.get(), &length, &err);
    free(png);
    return length;
}

struct Shot {
    const char* name;
    Frame frame;
};

Frame renderShot(const std::shared_ptr<const Mesh>& mesh, RenderMode mode, const char* material,
                 int width, int height) {
    Scene scene;
    scene.instances.push_back({mesh, glm::mat4(1.0f), findMaterial(material)});
    frameSphere(scene.camera, scene.boundingSphere(), orbitDirection(30, 20),
                float(width) / float(height));
    RenderOptions options;
    options.width = width, options.height = height;
    applyMode(options, mode);
    if (isLineMode(mode)) options.background = {1, 1, 1, 1};
    return render(scene, options);
}

}  // namespace

int main(int argc, char** argv) {
    bench::BenchArgs args;
    args.frames = 11;
    if (!bench::parseBenchArgs(argc, argv, "png_cost [--frames N] [--size WxH] [--scene NAME]",
                               false, args))
        return 2;
    Mesh bunny = loadMesh(FACET_SOURCE_DIR "/data/bunny.ply");
    prepareNormals(bunny, {});
    const auto bunnyMesh = std::make_shared<const Mesh>(std::move(bunny));
    const auto sphere = std::make_shared<const Mesh>(makeSphere(8));
    std::vector<Shot> shots;
    const int w = args.width, h = args.height;
    if (args.wanted("bunny_gouraud"))
        shots.push_back(
            {"bunny_gouraud", renderShot(bunnyMesh, RenderMode::gouraud, "gold", w, h)});
    if (args.wanted("sphere_phong"))
        shots.push_back({"sphere_phong", renderShot(sphere, RenderMode::phong, "chrome", w, h)});
    if (args.wanted("bunny_hidden"))
        shots.push_back(
            {"bunny_hidden", renderShot(bunnyMesh, RenderMode::hiddenLine, "gold", w, h)});

    std::printf("# %dx%d RGB, median of %d encodes; before: libspng + zlib, Sub on every row\n", w,
                h, args.frames);
    std::printf("%-14s %5s %10s %10s %9s %10s %10s %7s\n", "scene", "level", "before_ms",
                "facet_ms", "speedup", "before_B", "facet_B", "size");
    for (const Shot& shot : shots)
        for (int level : {1, 2, 3, 6, 9}) {
            std::vector<double> before, ours;
            std::size_t beforeBytes = 0, ourBytes = 0;
            for (int i = 0; i < args.frames; ++i) {
                Clock::time_point start = Clock::now();
                beforeBytes = encodeAsBefore(shot.frame, level);
                before.push_back(millisecondsSince(start));
                start = Clock::now();
                ourBytes = encodePng(shot.frame, false, level).size();
                ours.push_back(millisecondsSince(start));
            }
            const double b = bench::median(before), o = bench::median(ours);
            std::printf("%-14s %5d %10.1f %10.1f %8.2fx %10zu %10zu %6.2fx\n", shot.name, level, b,
                        o, b / o, beforeBytes, ourBytes, double(ourBytes) / double(beforeBytes));
        }
}
