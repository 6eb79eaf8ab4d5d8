// facet render MODEL -o OUT.png|OUT.svg: load, prepare, render (N times with --repeat), write.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "band_output.hpp"
#include "blend_flags.hpp"
#include "commands.hpp"
#include "line_flags.hpp"
#include "scene_flags.hpp"
#include "shadow_flags.hpp"

namespace facet::cli {
namespace {

struct RenderFlags {
    std::string model, output;
    ImageFlags image;
    LightingFlags lighting;
    MaterialFlags material;
    CameraFlags camera;
    LineFlags lines;
    ShadowFlags shadows;
    BlendFlags blending;
    std::optional<float> smoothAngle;
    int repeat = 1;
    std::optional<int> bandRows;
    bool stats = false;
    bool quiet = false;
    bool keepWinding = false;
    bool floor = false;
};

// A model too large or too small for the single-precision pipeline (its squares and products
// leave float's range, or it is framed as a speck) is moved, in double, to 2 units across
// about its center: "" when it needs no rescaling, else what was done, for a warning. Past
// 1e18 units the view matrix overflows and below 1e-7 the framing's floor swallows it, each
// once a silent blank image.
std::string rescaleIfOutOfRange(Mesh& mesh) {
    if (mesh.positions.empty()) return "";
    glm::dvec3 lo(mesh.positions.front()), hi(lo);
    for (const glm::vec3& p : mesh.positions)
        lo = glm::min(lo, glm::dvec3(p)), hi = glm::max(hi, glm::dvec3(p));
    const glm::dvec3 center = 0.5 * (lo + hi);
    double radius = 0;
    for (const glm::vec3& p : mesh.positions)
        radius = std::max(radius, glm::length(glm::dvec3(p) - center));
    const double farthest = std::max(glm::length(lo), glm::length(hi));
    if (radius == 0 || (radius >= 1e-6 && farthest <= 1e17)) return "";
    for (glm::vec3& p : mesh.positions) p = glm::vec3((glm::dvec3(p) - center) / radius);
    ++mesh.version;
    char across[32];
    std::snprintf(across, sizeof across, "%.3g", 2 * radius);
    return std::string("the model is ") + across +
           " units across, beyond what facet's single-precision pipeline frames (1e-6 to "
           "1e17): drawn scaled to 2 units about its center, the units --eye, --target, "
           "--near, --far and light positions are taken in";
}

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

int runRender(const CLI::App& command, RenderFlags& f) {
    using Clock = std::chrono::steady_clock;
    const OutputFormat format = outputFormat(f.output);
    RenderOptions options = makeRenderOptions(f.image);  // refuses absurd sizes before any work
    std::vector<std::string> advice;
    applyLineFlags(command, f.lines, options);
    std::vector<Light> lights = makeLights(command, f.lighting, advice);
    applyShadowFlags(command, f.shadows, options, lights);
    applyBlendFlags(command, f.blending, options);
    if (format == OutputFormat::svg && options.shading != Shading::none)
        throw UsageError("-o", "'" + f.output +
                                   "': SVG holds line drawings; use --mode wireframe, "
                                   "hidden-line or outline");
    // The SVG takes the vectors only.
    options.lines.drawInImage = format != OutputFormat::svg;
    options.lines.polylines = format == OutputFormat::svg;
    const float aspect = float(options.width) / float(options.height);

    auto start = Clock::now();
    LoadReport report;
    LoadOptions loadOptions;
    loadOptions.orient = !f.keepWinding;
    Mesh mesh = loadMesh(f.model, &report, loadOptions);
    const double loadMs = millisecondsSince(start);
    if (!f.quiet)
        for (const std::string& w : report.warnings)
            std::cerr << "facet: warning: " << f.model << ": " << w << "\n";

    if (const std::string rescaled = rescaleIfOutOfRange(mesh); !rescaled.empty() && !f.quiet)
        std::cerr << "facet: warning: " << f.model << ": " << rescaled << "\n";

    start = Clock::now();
    NormalOptions normalOptions;
    if (f.smoothAngle) normalOptions = {true, *f.smoothAngle};
    // Only smooth shading reads vertex normals: line drawings light nothing, and flat shading
    // lights each face by its own normal.
    if (options.shading == Shading::gouraud || options.shading == Shading::phong)
        prepareNormals(mesh, normalOptions);
    Scene scene;
    Instance instance;
    instance.material = makeMaterial(f.material, mesh.materials);
    if (!f.material.texture.empty() && mesh.uvs.empty() && !f.quiet)
        std::cerr << "facet: warning: " << f.model
                  << ": has no texture coordinates, so --texture is not drawn\n";
    scene.lights = std::move(lights);
    if (!f.quiet)
        for (const std::string& w : advice) std::cerr << "facet: warning: " << w << "\n";
    scene.lightModel = makeLightModel(f.lighting);
    instance.mesh = std::make_shared<const Mesh>(std::move(mesh));
    scene.instances.push_back(instance);
    f.camera.viewGiven =
        command.count("--eye") || command.count("--azimuth") || command.count("--elevation");
    scene.camera = makeCamera(f.camera, scene, aspect);
    if (f.floor) {
        // Framed as the model alone; the depth range reaches over the floor too.
        scene.instances.push_back(floorUnder(scene, scene.camera.up));
        if (!f.camera.near && !f.camera.far) {
            const float height = scene.camera.orthoHeight;
            fitDepthRange(scene.camera, scene.boundingSphere(), aspect);
            scene.camera.orthoHeight = height;
        }
    }
    const double prepareMs = millisecondsSince(start);

    // Opened before anything is drawn: an output that cannot be written costs no render.
    BandOutput output(f.output, format, options, f.image.pngLevel);
    const int bandRows =
        std::min(options.height,
                 f.bandRows.value_or(rowsPerBand(options.width, options.height, options.samples)));
    std::optional<Renderer> renderer(std::in_place);
    const std::size_t triangles = instance.mesh->triangleCount();
    std::vector<double> renderMs;
    double writeMs = 0;
    std::size_t blendMerged = 0;  // of the frame written
    for (int i = 0; i < f.repeat; ++i) {
        double ms = 0;
        for (int first = 0; first < options.height; first += bandRows) {
            if (bandRows < options.height)
                options.rows = {first, std::min(bandRows, options.height - first)};
            start = Clock::now();
            const Frame* band = &renderer->render(scene, options);
            ms += millisecondsSince(start);
            if (i + 1 < f.repeat) continue;  // the last frame is the one written
            // The last band drawn: what drew it (the vertex arrays, the setup records, the
            // mesh) is let go before the image is encoded, so that the encoder's buffers do
            // not come on top of it (the command's peak memory).
            Frame last;
            if (first + bandRows >= options.height) {
                last = renderer->takeFrame();
                renderer.reset();
                scene = Scene();
                instance.mesh.reset();
                band = &last;
            }
            blendMerged += band->blendMerged;
            start = Clock::now();
            output.add(*band);
            writeMs += millisecondsSince(start);
        }
        renderMs.push_back(ms);
    }
    if (const std::string why = output.whyNothingShows(); !why.empty() && !f.quiet)
        std::cerr << "facet: warning: " << f.model << ": the image is empty: " << why << "\n";
    start = Clock::now();
    output.commit();
    writeMs += millisecondsSince(start);

    if (f.stats) {
        std::vector<double> sorted = renderMs;
        std::sort(sorted.begin(), sorted.end());
        const std::size_t n = sorted.size();
        const double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
        double mean = 0;
        for (double ms : renderMs) mean += ms / double(n);
        nlohmann::json stats = {{"load_ms", loadMs},
                                {"prepare_ms", prepareMs},
                                {"render_ms_median", median},
                                {"render_ms_mean", mean},
                                {"write_ms", writeMs},
                                {"triangles", triangles},
                                {"threads", renderThreads(options.threads)},
                                {"frames", n},
                                {"width", options.width},
                                {"height", options.height},
                                {"blend_merged_pixels", blendMerged}};
        std::cerr << stats.dump() << "\n";
    }
    return 0;
}

}  // namespace

Run addRenderCommand(CLI::App& app) {
    auto flags = std::make_shared<RenderFlags>();
    CLI::App* command =
        app.add_subcommand("render", "Render a mesh file to a PNG image or an SVG drawing");
    command
        ->add_option("model", flags->model,
                     "The mesh file (OBJ, PLY, STL, OFF, glTF/GLB, 3DS, … anything Assimp reads)")
        ->required();
    command
        ->add_option("-o,--output", flags->output,
                     "The image to write: .png, .svg (line modes), or - for PNG on standard output")
        ->required();
    addImageFlags(*command, flags->image, "800x600", "0,0,0,1");
    command->get_option("--size")->description(
        "Image size WxH, 1 to 16384 a side. Memory: 8 bytes a pixel for shaded images, 16 with "
        "hidden lines, up to 16.8 megapixels (4096x4096: 145 or 280 MB); a larger image is "
        "drawn in bands of that size and written as it is drawn (16384x16384: 145 to 350 MB, "
        "8 to 10 s on 2 cores)");
    addCameraFlags(*command, flags->camera);
    addLightingFlags(*command, flags->lighting);
    addMaterialFlags(*command, flags->material);
    addLineFlags(*command, flags->lines);
    addShadowFlags(*command, flags->shadows);
    addBlendFlags(*command, flags->blending);
    command
        ->add_option("--smooth-angle", flags->smoothAngle,
                     "Recompute normals, averaging only across edges flatter than DEG degrees")
        ->check(finiteIn(0.0, 180.0, "degrees"));
    command
        ->add_option("--band-rows", flags->bandRows,
                     "Draw the image N rows at a time, each band encoded as it is drawn (by "
                     "default an image over 16.8 megapixels is drawn in bands of that many "
                     "pixels): less memory, the same image")
        ->check(CLI::Range(1, kMaxImageSide));
    command->add_option("--repeat", flags->repeat, "Render N frames (for timing)")
        ->check(CLI::Range(1, 100000));
    command->add_flag("--floor", flags->floor,
                      "Stand the model on a floor (a square 4 bounding radii across, "
                      "perpendicular to --up, under its lowest point): for its shadows to fall "
                      "on");
    command->add_flag("--keep-winding", flags->keepWinding,
                      "Keep the file's winding and normals as they are (by default a closed "
                      "surface wound inside out, and normals pointing into it, are turned)");
    command->add_flag("--stats", flags->stats, "Print timings as one JSON line on standard error");
    command->add_flag("-q,--quiet", flags->quiet, "Say nothing but errors");
    return [command, flags] { return runRender(*command, *flags); };
}

}  // namespace facet::cli
