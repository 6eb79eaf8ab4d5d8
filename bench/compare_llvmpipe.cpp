// facet against OpenGL on llvmpipe: the same scenes, frames alternated between the two in one
// process so that machine load falls on both alike; medians and spread of the frame times, and
// the ratio. A frame is everything up to the pixels in memory: facet's render(), GL's draw,
// glFinish and glReadPixels. GL draws from buffer objects uploaded once (its best case).
// Line modes: GL draws GL_LINES of every unique edge (wireframe), after the polygon-offset depth
// fill (hidden-line; also the yardstick for outline, which GL has no way to draw).
//
//   compare_llvmpipe [--frames N] [--size WxH] [--modes shaded|lines|all|MODE] [--scene NAME]
//                    [--threads N] [--samples N] [--facet-only]
// MODE is one of flat, gouraud, phong, wire, hidden, outline; --scene keeps the scenes whose
// name contains NAME; --threads N gives facet N threads and llvmpipe N (LP_NUM_THREADS, unless
// it is set); --samples N multisamples the shaded modes, GL's with GL_MULTISAMPLE and the
// resolving blit in its frame (llvmpipe has 4 only); --facet-only skips GL (to profile facet).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <facet/facet.hpp>

#include "bench_args.hpp"
#include "gl_reference.hpp"
#include "loop_subdivision.hpp"
#include "uv_sphere_mesh.hpp"

namespace {

using namespace facet;
using Clock = std::chrono::steady_clock;

struct Stats {
    double median, min, max;
};

Stats statsOf(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    const std::size_t n = ms.size();
    return {n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]), ms.front(), ms.back()};
}

std::string cpuName() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown CPU";
}

Scene sceneOf(std::shared_ptr<const Mesh> mesh, const char* material, float aspect) {
    Scene s;
    s.instances.push_back(
        {std::move(mesh), glm::mat4(1.0f), material ? findMaterial(material) : std::nullopt});
    frameSphere(s.camera, s.boundingSphere(), orbitDirection(30, 20), aspect);
    Light light;
    light.position = {1, 2, 3, 0};
    s.lights = {light};
    return s;
}

std::shared_ptr<const Mesh> loaded(const std::string& path) {
    Mesh m = loadMesh(path);
    prepareNormals(m, {});
    return std::make_shared<const Mesh>(std::move(m));
}

}  // namespace

int main(int argc, char** argv) {
    bench::BenchArgs args;
    if (!bench::parseBenchArgs(argc, argv,
                               "compare_llvmpipe [--frames N] [--size WxH] "
                               "[--modes shaded|lines|all|MODE] [--scene NAME] [--threads N] "
                               "[--samples N] [--facet-only]",
                               true, args, true))
        return 2;
    const int frames = args.frames, width = args.width, height = args.height;
    const std::string& modes = args.modes;
    const bool facetOnly = args.facetOnly;
    const float aspect = float(width) / float(height);
    struct Case {
        std::string name;
        Scene scene;
    };
    std::vector<Case> cases;
    auto wanted = [&](const char* name) { return args.wanted(name); };
    if (wanted("sphere_1.3M"))
        cases.push_back(
            {"sphere_1.3M", sceneOf(std::make_shared<const Mesh>(makeSphere(8)), "gold", aspect)});
    if (wanted("uv_sphere_1M")) {  // as `facet render` draws bench/uv_sphere's PLY file
        bench::UvSphere sphere = bench::uvSphere(1000, 501);
        Mesh mesh;
        mesh.positions = std::move(sphere.positions);
        mesh.triangles = std::move(sphere.triangles);
        prepareNormals(mesh, {});
        cases.push_back({"uv_sphere_1M",
                         sceneOf(std::make_shared<const Mesh>(std::move(mesh)), "gold", aspect)});
    }
    if (wanted("engine_121k"))
        cases.push_back({"engine_121k",
                         sceneOf(loaded(std::string(ASSIMP_MODELS) +
                                        "/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb"),
                                 nullptr, aspect)});
    if (wanted("bunny_3.7k"))
        cases.push_back(
            {"bunny_3.7k", sceneOf(loaded(FACET_SOURCE_DIR "/data/bunny.ply"), "brass", aspect)});
    if (wanted("bunny_940k")) {
        Mesh bunny = loadMesh(FACET_SOURCE_DIR "/data/bunny.ply");
        for (int pass = 0; pass < 4; ++pass) bunny = bench::loopSubdivide(bunny);
        prepareNormals(bunny, {});
        cases.push_back({"bunny_940k",
                         sceneOf(std::make_shared<const Mesh>(std::move(bunny)), "brass", aspect)});
    }
    // Textured (GL_MODULATE, trilinear): glTF's BoxTextured, and the UV sphere with its
    // longitude and latitude as coordinates into a 1024x1024 image of random texels.
    if (wanted("box_textured"))
        cases.push_back({"box_textured", sceneOf(loaded(std::string(ASSIMP_MODELS) +
                                                        "/glTF2/BoxTextured-glTF/BoxTextured.gltf"),
                                                 nullptr, aspect)});
    if (wanted("uv_sphere_1M_textured")) {
        bench::UvSphere sphere = bench::uvSphere(1000, 501);
        Mesh mesh;
        mesh.positions = std::move(sphere.positions);
        mesh.triangles = std::move(sphere.triangles);
        for (const glm::vec3& p : mesh.positions) {
            const glm::vec3 d = glm::normalize(p);
            mesh.uvs.emplace_back(std::atan2(d.z, d.x) / 6.2831853f + 0.5f,
                                  std::acos(std::clamp(d.y, -1.0f, 1.0f)) / 3.1415927f);
        }
        std::vector<std::uint8_t> texels(1024 * 1024 * 4);
        std::uint32_t seed = 1;
        for (std::uint8_t& t : texels)
            t = std::uint8_t((seed = seed * 1664525u + 1013904223u) >> 24);
        for (std::size_t i = 3; i < texels.size(); i += 4) texels[i] = 255;
        Material m = *findMaterial("gold");
        m.texture = makeTexture("random texels", 1024, 1024, texels);
        mesh.materials = {m};
        mesh.triangleMaterials.assign(mesh.triangles.size(), 0);
        prepareNormals(mesh, {});
        cases.push_back({"uv_sphere_1M_textured",
                         sceneOf(std::make_shared<const Mesh>(std::move(mesh)), nullptr, aspect)});
    }
    struct NamedMode {
        RenderMode mode;
        const char* name;
        bool lines;
    };
    const NamedMode allModes[] = {
        {RenderMode::flat, "flat", false},        {RenderMode::gouraud, "gouraud", false},
        {RenderMode::phong, "phong", false},      {RenderMode::wireframe, "wire", true},
        {RenderMode::hiddenLine, "hidden", true}, {RenderMode::outline, "outline", true}};
    std::vector<NamedMode> chosen;
    for (const NamedMode& m : allModes)
        if (modes == "all" || modes == m.name || modes == (m.lines ? "lines" : "shaded"))
            if (args.samples == 1 || !m.lines)  // (lines have their own antialiasing)
                chosen.push_back(m);
    if (chosen.empty() || cases.empty()) {
        std::fprintf(stderr, "compare_llvmpipe: no scene or mode matches\n");
        return 2;
    }

    // (read by llvmpipe when the context is made)
    if (args.threads > 0) setenv("LP_NUM_THREADS", std::to_string(args.threads).c_str(), 0);
    testing::GlReference gl;
    const char* lpThreads = std::getenv("LP_NUM_THREADS");
    const std::string facetThreads =
        args.threads > 0 ? std::to_string(args.threads) : std::string("all of them");
    std::printf("# %s, %u hardware threads; facet: %s; %s, LP_NUM_THREADS=%s\n", cpuName().c_str(),
                std::thread::hardware_concurrency(), facetThreads.c_str(), gl.renderer().c_str(),
                lpThreads ? lpThreads : "(default)");
    std::printf(
        "# %dx%d, %d sample(s) a pixel, %d frames each after one warm-up, alternating facet and "
        "GL; times in ms\n",
        width, height, args.samples, frames);
    std::printf("%-14s %-8s %10s %10s %10s %10s %10s %10s %8s\n", "scene", "mode", "facet_med",
                "facet_min", "facet_max", "gl_med", "gl_min", "gl_max", "speedup");
    Renderer renderer;
    for (const Case& c : cases) {
        for (const auto& [mode, modeName, lines] : chosen) {
            RenderOptions options;
            options.width = width;
            options.height = height;
            options.threads = args.threads;
            applyMode(options, mode);
            if (!lines) options.samples = args.samples;
            auto glFrame = [&] {
                if (facetOnly) return;
                if (lines)
                    gl.renderLines(c.scene, options, mode != RenderMode::wireframe);
                else
                    gl.render(c.scene, options);
            };
            renderer.render(c.scene, options);
            glFrame();
            std::vector<double> ours, theirs;
            for (int f = 0; f < frames; ++f) {
                auto start = Clock::now();
                renderer.render(c.scene, options);
                ours.push_back(
                    std::chrono::duration<double, std::milli>(Clock::now() - start).count());
                start = Clock::now();
                glFrame();
                theirs.push_back(
                    std::chrono::duration<double, std::milli>(Clock::now() - start).count());
            }
            const Stats a = statsOf(ours), b = statsOf(theirs);
            std::printf("%-14s %-8s %10.2f %10.2f %10.2f %10.2f %10.2f %10.2f %7.2fx\n",
                        c.name.c_str(), modeName, a.median, a.min, a.max, b.median, b.min, b.max,
                        b.median / a.median);
            std::fflush(stdout);
        }
    }
    return 0;
}
