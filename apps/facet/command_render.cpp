// facet render MODEL -o OUT.png|OUT.svg: load, prepare, render (N times with --repeat), write;
// or a sequence of frames (--turntable, --views). One job, as `facet batch` runs many.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "render_job.hpp"

#include "band_output.hpp"
#include "commands.hpp"
#include "views.hpp"

namespace facet::cli {
namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

}  // namespace

MeshCache::Prepared MeshCache::get(const std::string& path, const RenderFlags& flags,
                                   const MeshPreparation& preparation) {
    std::shared_ptr<Entry> entry;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        std::shared_ptr<Entry>& e = entries_[{path, flags.keepWinding}];
        if (!e) e = std::make_shared<Entry>();
        e->lastUse = ++uses_;
        entry = e;
        if (entries_.size() > capacity_) {  // the one used longest ago goes (its users keep it)
            auto oldest = entries_.begin();
            for (auto it = entries_.begin(); it != entries_.end(); ++it)
                if (it->second->lastUse < oldest->second->lastUse) oldest = it;
            entries_.erase(oldest);
        }
    }
    Prepared result;
    std::call_once(entry->loaded.once, [&] {
        try {
            LoadReport report;
            entry->loaded.value = loadModel(path, flags, report);
            result.warnings = report.warnings;
        } catch (...) {
            entry->loaded.error = std::current_exception();
        }
    });
    if (entry->loaded.error) std::rethrow_exception(entry->loaded.error);
    std::shared_ptr<Once<std::shared_ptr<const Mesh>>> prepared;
    {
        std::lock_guard<std::mutex> lock(entry->mutex);
        auto& p = entry->prepared[preparation];
        if (!p) p = std::make_shared<Once<std::shared_ptr<const Mesh>>>();
        prepared = p;
    }
    std::call_once(prepared->once, [&] {
        try {
            prepared->value = std::make_shared<const Mesh>(
                prepareMesh(entry->loaded.value, preparation, result.warnings));
        } catch (...) {
            prepared->error = std::current_exception();
        }
    });
    if (prepared->error) std::rethrow_exception(prepared->error);
    result.mesh = prepared->value;
    return result;
}

std::vector<std::string> jobOutputs(const RenderJob& job) {
    if (job.sequence.asked()) return sequenceFiles(job.sequence, job.output, job.buffers);
    std::vector<std::string> files = {job.output};
    for (const std::string* path : {&job.buffers.depth, &job.buffers.normals, &job.buffers.ids})
        if (!path->empty()) files.push_back(*path);
    return files;
}

JobOutcome runRenderJob(const CLI::App& command, RenderJob& f, const JobResources& resources) {
    using Clock = std::chrono::steady_clock;
    const bool sequence = f.sequence.asked();
    if (sequence && (f.repeat > 1 || f.bandRows))
        throw UsageError(f.repeat > 1 ? "--repeat" : "--band-rows",
                         "applies to one image, not a --turntable or --views sequence");
    if (!sequence && (command.count("--fps") || command.count("--views-elevation")))
        throw UsageError(command.count("--fps") ? "--fps" : "--views-elevation",
                         "applies to a --turntable or --views sequence");
    const Animation animation = sequence ? animationOf(f.output) : Animation::none;
    for (const char* flag : {"--webp-quality", "--webp-lossless"})
        if (command.count(flag) && animation != Animation::webp)
            throw UsageError(flag, "applies to an animated WebP (--turntable N -o NAME.webp)");
    // An animation's frames are drawn as a PNG's would be.
    const OutputFormat format = !sequence ? outputFormat(f.output)
                                : animation != Animation::none
                                    ? OutputFormat::png
                                    : outputFormat(numberedPath(f.output, 0, "-o"));
    PreparedRender prepared = prepareOptions(command, f.render);
    auto warn = [&](const std::string& text) {
        if (f.quiet) return;
        if (resources.warn)
            resources.warn(text);
        else
            std::cerr << "facet: warning: " << text << "\n";
    };
    RenderOptions& options = prepared.options;
    if (format == OutputFormat::svg && options.shading != Shading::none)
        throw UsageError("-o", "'" + f.output +
                                   "': SVG holds line drawings; use --mode wireframe, "
                                   "hidden-line or outline");
    // The SVG takes the vectors only.
    options.lines.drawInImage = format != OutputFormat::svg;
    options.lines.polylines = format == OutputFormat::svg;
    options.buffers = f.buffers.asked();
    if (sequence) checkSequence(f.sequence, f.output, f.buffers, options);

    // Read and prepared, or both taken from the cache (then the time is the cache's).
    auto start = Clock::now();
    const MeshPreparation preparation = meshPreparationOf(f.render, options);
    std::shared_ptr<const Mesh> mesh;
    std::optional<Mesh> read;
    if (resources.meshes) {
        MeshCache::Prepared cached = resources.meshes->get(f.model, f.render, preparation);
        mesh = std::move(cached.mesh);
        for (const std::string& w : cached.warnings) warn(f.model + ": " + w);
    } else {
        LoadReport report;
        read = loadModel(f.model, f.render, report);
        for (const std::string& w : report.warnings) warn(f.model + ": " + w);
    }
    const double loadMs = millisecondsSince(start);

    start = Clock::now();
    if (read)
        mesh = std::make_shared<const Mesh>(
            prepareMesh(*std::move(read), preparation, prepared.warnings));
    prepareScene(command, f.render, std::move(mesh), prepared);
    Scene& scene = prepared.scene;
    for (const std::string& w : prepared.warnings) warn(f.model + ": " + w);
    for (const std::string& w : prepared.advice) warn(w);
    const double prepareMs = millisecondsSince(start);

    if (sequence || resources.createFolders)
        for (const std::string& file : jobOutputs(f)) {
            const std::filesystem::path folder = std::filesystem::path(file).parent_path();
            std::error_code error;
            if (file != "-" && !folder.empty()) std::filesystem::create_directories(folder, error);
            if (error) throw Error(folder.string(), "cannot be made: " + error.message());
        }
    std::optional<Renderer> ownRenderer;
    Renderer& renderer = resources.renderer ? *resources.renderer : ownRenderer.emplace();
    if (sequence) {
        start = Clock::now();
        const int frames = renderSequence(f.sequence, f.output, f.buffers, f.render, prepared,
                                          renderer, f.render.image.pngLevel);
        if (f.stats) {
            const nlohmann::json stats = {
                {"load_ms", loadMs},
                {"prepare_ms", prepareMs},
                {"sequence_ms", millisecondsSince(start)},
                {"frames", frames},
                {"triangles", scene.instances.front().mesh->triangleCount()},
                {"threads", renderThreads(options.threads)},
                {"width", options.width},
                {"height", options.height}};
            std::cerr << stats.dump() << "\n";
        }
        return {frames};
    }

    // Opened before anything is drawn: an output that cannot be written costs no render.
    BandOutput output(f.output, format, options, f.render.image.pngLevel);
    BufferFiles bufferFiles(f.buffers, options);
    const int bandRows =
        std::min(options.height,
                 f.bandRows.value_or(rowsPerBand(options.width, options.height, options.samples)));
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
            const Frame* band = &renderer.render(scene, options);
            ms += millisecondsSince(start);
            if (i + 1 < f.repeat) continue;  // the last frame is the one written
            // The last band drawn: what drew it (the vertex arrays, the setup records, the
            // mesh) is let go before the image is encoded, so that the encoder's buffers do
            // not come on top of it (the command's peak memory).
            Frame last;
            if (first + bandRows >= options.height && !resources.renderer) {
                last = renderer.takeFrame();
                ownRenderer.reset();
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
    if (const std::string why = output.whyNothingShows(); !why.empty())
        warn(f.model + ": the image is empty: " + why);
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
    return {1};
}

namespace {

int runRender(const CLI::App& command, RenderJob& job) {
    runRenderJob(command, job, {});
    return 0;
}

}  // namespace

void addRenderJobFlags(CLI::App& app, RenderJob& job) {
    app.add_option("model", job.model,
                   "The mesh file (OBJ, PLY, STL, OFF, glTF/GLB, 3DS, … anything Assimp reads)")
        ->required();
    app.add_option("-o,--output", job.output,
                   "The image to write: .png, .svg (line modes), or - for PNG on standard "
                   "output; with --turntable or --views a numbered pattern (frames/"
                   "frame_%03d.png) or an animation, .gif or .webp")
        ->required();
    addRenderFlags(app, job.render);
    addBufferOutputFlags(app, job.buffers);
    addSequenceFlags(app, job.sequence);
    app.add_option("--band-rows", job.bandRows,
                   "Draw the image N rows at a time, each band encoded as it is drawn (by "
                   "default an image over 16.8 megapixels is drawn in bands of that many "
                   "pixels): less memory, the same image")
        ->check(CLI::Range(1, kMaxImageSide));
    app.add_option("--repeat", job.repeat, "Render N frames (for timing)")
        ->check(CLI::Range(1, 100000));
    app.add_flag("--stats", job.stats, "Print timings as one JSON line on standard error");
    app.add_flag("-q,--quiet", job.quiet, "Say nothing but errors");
}

Run addRenderCommand(CLI::App& app) {
    auto job = std::make_shared<RenderJob>();
    CLI::App* command =
        app.add_subcommand("render", "Render a mesh file to a PNG image or an SVG drawing");
    addRenderJobFlags(*command, *job);
    return [command, job] { return runRender(*command, *job); };
}

}  // namespace facet::cli
