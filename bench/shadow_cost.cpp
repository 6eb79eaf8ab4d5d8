// What shadows cost: the same frame unshadowed, with shadow maps and with exact shadows, the
// three alternated frame by frame so that machine load falls on all alike; medians of the
// frame times and the ratios to the unshadowed frame. A mesh stands on a floor (a square four
// times its size) under one directional light; an exact frame includes its BVH build.
//
//   shadow_cost [--frames N] [--size WxH] [--modes flat|gouraud|phong|all] [--scene NAME]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <facet/facet.hpp>

#include "bench_args.hpp"
#include "loop_subdivision.hpp"

namespace {

using namespace facet;
using Clock = std::chrono::steady_clock;

// The mesh on a floor: a square of side 4 × its bounding radius, under its lowest point.
Scene onFloor(Mesh mesh, const char* material, float aspect) {
    prepareNormals(mesh, {});
    auto object = std::make_shared<const Mesh>(std::move(mesh));
    Scene s;
    s.instances.push_back({object, glm::mat4(1.0f), findMaterial(material)});
    const BoundingSphere bounds = s.boundingSphere();
    float lowest = bounds.center.y;
    for (const glm::vec3& p : object->positions) lowest = std::min(lowest, p.y);
    const float r = 2.0f * bounds.radius;
    const glm::vec3 c = bounds.center;
    Mesh floor;
    floor.positions = {{c.x - r, lowest, c.z - r},
                       {c.x + r, lowest, c.z - r},
                       {c.x + r, lowest, c.z + r},
                       {c.x - r, lowest, c.z + r}};
    floor.triangles = {{0, 2, 1}, {0, 3, 2}};
    prepareNormals(floor, {});
    s.instances.push_back(
        {std::make_shared<const Mesh>(std::move(floor)), glm::mat4(1.0f), findMaterial("pewter")});
    frameSphere(s.camera, s.boundingSphere(), orbitDirection(30, 30), aspect);
    Light light;
    light.position = {0.5f, 2.0f, 0.8f, 0.0f};
    s.lights = {light};
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    bench::BenchArgs args;
    if (!bench::parseBenchArgs(argc, argv,
                               "shadow_cost [--frames N] [--size WxH] "
                               "[--modes flat|gouraud|phong|all] [--scene NAME]",
                               false, args))
        return 2;
    const int frames = args.frames, width = args.width, height = args.height;
    const std::string& modes = args.modes;
    const float aspect = float(width) / float(height);
    struct Case {
        std::string name;
        Scene scene;
    };
    std::vector<Case> cases;
    auto wanted = [&](const char* name) { return args.wanted(name); };
    if (wanted("sphere_1.3M"))
        cases.push_back({"sphere_1.3M", onFloor(makeSphere(8), "gold", aspect)});
    if (wanted("bunny_940k")) {
        Mesh bunny = loadMesh(FACET_SOURCE_DIR "/data/bunny.ply");
        for (int pass = 0; pass < 4; ++pass) bunny = bench::loopSubdivide(bunny);
        cases.push_back({"bunny_940k", onFloor(std::move(bunny), "brass", aspect)});
    }
    if (wanted("bunny_3.7k"))
        cases.push_back(
            {"bunny_3.7k", onFloor(loadMesh(FACET_SOURCE_DIR "/data/bunny.ply"), "brass", aspect)});
    std::vector<RenderMode> chosen;
    for (RenderMode m : {RenderMode::flat, RenderMode::gouraud, RenderMode::phong})
        if (modes == "all" || modes == nameOf(m)) chosen.push_back(m);
    if (cases.empty() || chosen.empty()) {
        std::fprintf(stderr, "shadow_cost: no scene or mode matches\n");
        return 2;
    }
    std::printf(
        "# %u hardware threads, all used; %dx%d, %d frames each after one warm-up, "
        "alternated; median times in ms\n",
        std::thread::hardware_concurrency(), width, height, frames);
    std::printf("%-12s %-8s %9s %9s %9s %9s %9s\n", "scene", "mode", "off", "map", "exact",
                "map/off", "exact/off");
    Renderer renderer;
    const ShadowMethod methods[] = {ShadowMethod::off, ShadowMethod::map, ShadowMethod::exact};
    for (const Case& c : cases)
        for (RenderMode mode : chosen) {
            std::vector<double> ms[3];
            for (int f = -1; f < frames; ++f)
                for (int k = 0; k < 3; ++k) {
                    RenderOptions options;
                    options.width = width;
                    options.height = height;
                    applyMode(options, mode);
                    options.shadows.method = methods[k];
                    const auto start = Clock::now();
                    renderer.render(c.scene, options);
                    if (f >= 0)
                        ms[k].push_back(
                            std::chrono::duration<double, std::milli>(Clock::now() - start)
                                .count());
                }
            const double off = bench::median(ms[0]), map = bench::median(ms[1]),
                         exact = bench::median(ms[2]);
            std::printf("%-12s %-8s %9.1f %9.1f %9.1f %8.2fx %8.2fx\n", c.name.c_str(),
                        std::string(nameOf(mode)).c_str(), off, map, exact, map / off, exact / off);
            std::fflush(stdout);
        }
    return 0;
}
