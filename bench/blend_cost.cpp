// What translucency costs: the same frame with its translucent materials blended (each pixel's
// fragments kept, sorted and composited back to front) and drawn opaque (as GL without
// GL_BLEND), alternated frame by frame so that machine load falls on both alike; medians of
// the frame times and their ratio.
//
//   blend_cost [--frames N] [--size WxH] [--modes flat|gouraud|phong|all] [--scene NAME]
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <glm/ext/matrix_transform.hpp>

#include <facet/facet.hpp>

#include "bench_args.hpp"

namespace {

using namespace facet;
using Clock = std::chrono::steady_clock;

// Five spheres of 20,480 triangles in gem materials, passing through each other in a row that
// fills the frame's width, over an opaque slab: 102,400 translucent triangles, 2 opaque.
Scene gemSpheres(float aspect) {
    Mesh sphere = makeSphere(5);
    auto ball = std::make_shared<const Mesh>(std::move(sphere));
    Scene s;
    const char* gems[] = {"emerald", "ruby", "turquoise", "pearl", "obsidian"};
    for (int k = 0; k < 5; ++k)
        s.instances.push_back(
            {ball,
             glm::translate(glm::mat4(1.0f), glm::vec3(1.5f * (k - 2), 0.3f * (k % 2), -0.4f * k)),
             findMaterial(gems[k])});
    // Framed on the spheres: they fill the frame's width.
    frameSphere(s.camera, s.boundingSphere(), orbitDirection(0, 20), aspect);
    Mesh slab;
    slab.positions = {{-5, -1.2f, -4}, {5, -1.2f, -4}, {5, -1.2f, 2}, {-5, -1.2f, 2}};
    slab.triangles = {{0, 2, 1}, {0, 3, 2}};
    prepareNormals(slab, {});
    s.instances.push_back(
        {std::make_shared<const Mesh>(std::move(slab)), glm::mat4(1.0f), findMaterial("pewter")});
    s.camera.far *= 2.0f;  // the slab's far end
    Light light;
    light.position = {0.5f, 2.0f, 0.8f, 0.0f};
    s.lights = {light};
    return s;
}

// The reduced bunny, glass-like over the same light.
Scene glassBunny(float aspect) {
    Mesh bunny = loadMesh(FACET_SOURCE_DIR "/data/bunny.ply");
    prepareNormals(bunny, {});
    Scene s;
    s.instances.push_back(
        {std::make_shared<const Mesh>(std::move(bunny)), glm::mat4(1.0f), findMaterial("ruby")});
    frameSphere(s.camera, s.boundingSphere(), orbitDirection(30, 20), aspect);
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    bench::BenchArgs args;
    if (!bench::parseBenchArgs(argc, argv,
                               "blend_cost [--frames N] [--size WxH] "
                               "[--modes flat|gouraud|phong|all] [--scene NAME]",
                               false, args))
        return 2;
    const float aspect = float(args.width) / float(args.height);
    struct Case {
        std::string name;
        Scene scene;
    };
    std::vector<Case> cases;
    if (args.wanted("gem_spheres_102k")) cases.push_back({"gem_spheres_102k", gemSpheres(aspect)});
    if (args.wanted("ruby_bunny_3.7k")) cases.push_back({"ruby_bunny_3.7k", glassBunny(aspect)});
    std::vector<RenderMode> chosen;
    for (RenderMode m : {RenderMode::flat, RenderMode::gouraud, RenderMode::phong})
        if (args.modes == "all" || args.modes == nameOf(m)) chosen.push_back(m);
    if (cases.empty() || chosen.empty()) {
        std::fprintf(stderr, "blend_cost: no scene or mode matches\n");
        return 2;
    }
    std::printf(
        "# %u hardware threads, all used; %dx%d, %d frames each after one warm-up, "
        "alternated; median times in ms\n",
        std::thread::hardware_concurrency(), args.width, args.height, args.frames);
    std::printf("%-17s %-8s %9s %9s %9s %9s\n", "scene", "mode", "opaque", "blended", "ratio",
                "merged px");
    Renderer renderer;
    for (const Case& c : cases)
        for (RenderMode mode : chosen) {
            std::vector<double> ms[2];
            std::size_t merged = 0;
            for (int f = -1; f < args.frames; ++f)
                for (int k = 0; k < 2; ++k) {
                    RenderOptions options;
                    options.width = args.width;
                    options.height = args.height;
                    applyMode(options, mode);
                    options.blending.enabled = k == 1;
                    const auto start = Clock::now();
                    const Frame& frame = renderer.render(c.scene, options);
                    if (f < 0) continue;
                    ms[k].push_back(
                        std::chrono::duration<double, std::milli>(Clock::now() - start).count());
                    if (k == 1) merged = frame.blendMerged;
                }
            const double opaque = bench::median(ms[0]), blended = bench::median(ms[1]);
            std::printf("%-17s %-8s %9.1f %9.1f %8.2fx %9zu\n", c.name.c_str(),
                        std::string(nameOf(mode)).c_str(), opaque, blended, blended / opaque,
                        merged);
            std::fflush(stdout);
        }
    return 0;
}
