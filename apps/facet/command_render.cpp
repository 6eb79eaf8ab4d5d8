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
#include "buffer_files.hpp"
#include "commands.hpp"
#include "render_flags.hpp"

namespace facet::cli {
namespace {

struct RenderCommandFlags {
    std::string model, output;
    RenderFlags render;
    BufferOutputs buffers;
    int repeat = 1;
    std::optional<int> bandRows;
    bool stats = false;
    bool quiet = false;
};

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

int runRender(const CLI::App& command, RenderCommandFlags& f) {
    using Clock = std::chrono::steady_clock;
    const OutputFormat format = outputFormat(f.output);
    PreparedRender prepared = prepareOptions(command, f.render);
    RenderOptions& options = prepared.options;
    if (format == OutputFormat::svg && options.shading != Shading::none)
        throw UsageError("-o", "'" + f.output +
                                   "': SVG holds line drawings; use --mode wireframe, "
                                   "hidden-line or outline");
    // The SVG takes the vectors only.
    options.lines.drawInImage = format != OutputFormat::svg;
    options.lines.polylines = format == OutputFormat::svg;
    options.buffers = f.buffers.asked();

    auto start = Clock::now();
    LoadReport report;
    Mesh mesh = loadModel(f.model, f.render, report);
    const double loadMs = millisecondsSince(start);
    if (!f.quiet)
        for (const std::string& w : report.warnings)
            std::cerr << "facet: warning: " << f.model << ": " << w << "\n";

    start = Clock::now();
    prepareScene(command, f.render, std::move(mesh), prepared);
    Scene& scene = prepared.scene;
    if (!f.quiet) {
        for (const std::string& w : prepared.warnings)
            std::cerr << "facet: warning: " << f.model << ": " << w << "\n";
        for (const std::string& w : prepared.advice) std::cerr << "facet: warning: " << w << "\n";
    }
    const double prepareMs = millisecondsSince(start);

    // Opened before anything is drawn: an output that cannot be written costs no render.
    BandOutput output(f.output, format, options, f.render.image.pngLevel);
    BufferFiles bufferFiles(f.buffers, options);
    const int bandRows =
        std::min(options.height,
                 f.bandRows.value_or(rowsPerBand(options.width, options.height, options.samples)));
    std::optional<Renderer> renderer(std::in_place);
    const std::size_t triangles = scene.instances.front().mesh->triangleCount();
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
                band = &last;
            }
            blendMerged += band->blendMerged;
            start = Clock::now();
            output.add(*band);
            bufferFiles.add(*band);
            writeMs += millisecondsSince(start);
        }
        renderMs.push_back(ms);
    }
    if (const std::string why = output.whyNothingShows(); !why.empty() && !f.quiet)
        std::cerr << "facet: warning: " << f.model << ": the image is empty: " << why << "\n";
    start = Clock::now();
    bufferFiles.commit();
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
    auto flags = std::make_shared<RenderCommandFlags>();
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
    addRenderFlags(*command, flags->render);
    addBufferOutputFlags(*command, flags->buffers);
    command
        ->add_option("--band-rows", flags->bandRows,
                     "Draw the image N rows at a time, each band encoded as it is drawn (by "
                     "default an image over 16.8 megapixels is drawn in bands of that many "
                     "pixels): less memory, the same image")
        ->check(CLI::Range(1, kMaxImageSide));
    command->add_option("--repeat", flags->repeat, "Render N frames (for timing)")
        ->check(CLI::Range(1, 100000));
    command->add_flag("--stats", flags->stats, "Print timings as one JSON line on standard error");
    command->add_flag("-q,--quiet", flags->quiet, "Say nothing but errors");
    return [command, flags] { return runRender(*command, *flags); };
}

}  // namespace facet::cli
