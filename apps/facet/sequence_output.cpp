#include "sequence_output.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "band_output.hpp"
#include "frame_writer.hpp"
#include "views.hpp"

namespace facet::cli {
namespace {

std::vector<View> viewsOf(const SequenceFlags& f, const RenderFlags& render) {
    if (f.turntable > 0)
        return turntableViews(f.turntable, render.camera.azimuth, render.camera.elevation);
    float lo = -89.9f, hi = 89.9f;
    if (!f.viewsElevation.empty()) {
        const std::vector<float> range = parseNumbers(f.viewsElevation, 2, 2, "--views-elevation");
        lo = range[0], hi = range[1];
        if (!(lo >= -89.9f && hi <= 89.9f && lo <= hi))
            throw UsageError(
                "--views-elevation",
                "'" + f.viewsElevation + "' must be MIN,MAX with -89.9 <= MIN <= MAX <= 89.9");
    }
    return sphereViews(f.views, lo, hi);
}

// The buffers' files of frame k (their flags' patterns numbered).
BufferOutputs buffersOfFrame(const BufferOutputs& patterns, int k) {
    BufferOutputs b;
    if (!patterns.depth.empty()) b.depth = numberedPath(patterns.depth, k, "--depth-out");
    if (!patterns.normals.empty()) b.normals = numberedPath(patterns.normals, k, "--normals-out");
    if (!patterns.ids.empty()) b.ids = numberedPath(patterns.ids, k, "--ids-out");
    return b;
}

std::string camerasJsonPath(const std::string& output) {
    return (std::filesystem::path(output).parent_path() / "cameras.json").string();
}

}  // namespace

Animation animationOf(const std::string& output) {
    const std::string extension = extensionOf(output);
    return extension == ".gif"    ? Animation::gif
           : extension == ".webp" ? Animation::webp
                                  : Animation::none;
}

void addSequenceFlags(CLI::App& app, SequenceFlags& f) {
    app.add_option("--turntable", f.turntable,
                   "Render N frames turning about the up axis (azimuths 360k/N from --azimuth), "
                   "the model framed once: -o frames/frame_%03d.png, or an animation: -o "
                   "turntable.gif or .webp")
        ->check(CLI::Range(1, 100000));
    app.add_option("--views", f.views,
                   "Render N views spread evenly over the sphere around the model (a Fibonacci "
                   "lattice), with cameras.json beside them (NeRF's transforms.json layout): "
                   "-o views/view_%03d.png")
        ->check(CLI::Range(1, 100000));
    app.add_option("--views-elevation", f.viewsElevation,
                   "The views' band of elevations MIN,MAX in degrees (default -89.9,89.9)");
    app.add_option("--fps", f.fps, "An animation's frames a second (default 12)")
        ->check(finiteIn(0.1, 100.0));
    app.add_option("--webp-quality", f.webpQuality,
                   "An animated WebP's quality, 0 (smallest) to 100 (default 90); with "
                   "--webp-lossless, the effort spent on its size")
        ->check(finiteIn(0.0, 100.0));
    app.add_flag("--webp-lossless", f.webpLossless,
                 "An animated WebP of the frames exactly (larger, slower to encode)");
}

void checkSequence(const SequenceFlags& f, const std::string& output, const BufferOutputs& buffers,
                   const RenderOptions& options) {
    if (f.turntable > 0 && f.views > 0)
        throw UsageError("--views",
                         "renders views over the sphere; --turntable turns about the "
                         "up axis: give one of them");
    const std::string flag = f.turntable > 0 ? "--turntable" : "--views";
    if (!f.viewsElevation.empty() && f.views == 0)
        throw UsageError("--views-elevation", "applies to --views");
    const Animation animation = animationOf(output);
    if (animation != Animation::none) {
        if (f.views > 0)
            throw UsageError("-o", "'" + output + "': views are numbered images, not an animation");
    } else {
        checkNumberedPattern(output, "-o");
        (void)outputFormat(numberedPath(output, 0, "-o"));  // .png or .svg
    }
    const std::pair<const std::string*, const char*> patterns[] = {
        {&buffers.depth, "--depth-out"},
        {&buffers.normals, "--normals-out"},
        {&buffers.ids, "--ids-out"}};
    for (const auto& [pattern, name] : patterns)
        if (!pattern->empty()) checkNumberedPattern(*pattern, name);
    if (animation == Animation::webp &&
        (options.width > kWebpMaxSide || options.height > kWebpMaxSide))
        throw UsageError("--size", "an animated WebP holds up to " + std::to_string(kWebpMaxSide) +
                                       " pixels a side, not " + std::to_string(options.width) +
                                       "x" + std::to_string(options.height));
    if (std::size_t(options.width) * options.height * std::size_t(options.samples) > kBandPixels)
        throw UsageError(flag, "draws each frame whole: up to " + std::to_string(kBandPixels) +
                                   " pixels (samples counted), not " +
                                   std::to_string(options.width) + "x" +
                                   std::to_string(options.height));
}

std::vector<std::string> sequenceFiles(const SequenceFlags& f, const std::string& output,
                                       const BufferOutputs& buffers) {
    std::vector<std::string> files;
    const int count = std::max(f.turntable, f.views);
    const bool animation = animationOf(output) != Animation::none;
    if (animation) files.push_back(output);
    for (int k = 0; k < count; ++k) {
        if (!animation) files.push_back(numberedPath(output, k, "-o"));
        const BufferOutputs b = buffersOfFrame(buffers, k);
        for (const std::string* path : {&b.depth, &b.normals, &b.ids})
            if (!path->empty()) files.push_back(*path);
    }
    if (f.views > 0) files.push_back(camerasJsonPath(output));
    return files;
}

int renderSequence(const SequenceFlags& f, const std::string& output, const BufferOutputs& buffers,
                   const RenderFlags& renderFlags, PreparedRender& prepared, Renderer& renderer,
                   int pngLevel) {
    const std::vector<View> views = viewsOf(f, renderFlags);
    RenderOptions& options = prepared.options;
    const Animation animation = animationOf(output);
    // Two writers: one encodes while the other waits for its file to reach the disk.
    FrameWriter writer(2, 4);
    std::optional<AnimatedGif> gif;    // sampled for its palette, then written
    std::optional<AnimatedWebp> webp;  // encoded as the frames come
    auto renderView = [&](std::size_t k) -> const Frame& {
        prepared.scene.camera =
            cameraFor(renderFlags, prepared, views[k].azimuthDeg, views[k].elevationDeg);
        return renderer.render(prepared.scene, options);
    };
    if (animation == Animation::gif) {
        // The palette's pass: every frame drawn once for its colors (drawing a frame again costs
        // less than holding every frame until the palette is known).
        gif.emplace(options.width, options.height, int(views.size()), f.fps);
        for (std::size_t k = 0; k < views.size(); ++k) gif->sample(renderView(k));
    }
    if (animation == Animation::webp)
        webp.emplace(options.width, options.height, options.background.a < 1.0f,
                     WebpOptions{f.webpQuality, f.webpLossless, f.fps});
    std::vector<ViewFile> viewFiles;
    for (std::size_t k = 0; k < views.size(); ++k) {
        const Frame& frame = renderView(k);
        const BufferOutputs frameBuffers = buffersOfFrame(buffers, int(k));
        const std::string image =
            animation != Animation::none ? std::string() : numberedPath(output, int(k), "-o");
        if (f.views > 0)
            viewFiles.push_back({image, frameBuffers.depth, frameBuffers.normals, frameBuffers.ids,
                                 prepared.scene.camera});
        if (gif) gif->add(frame);
        if (webp) webp->add(frame);
        if (animation != Animation::none && !options.buffers.any()) continue;
        writer.submit(frame, [image, frameBuffers, options, pngLevel](const Frame& written) {
            if (!image.empty()) {
                BandOutput out(image, outputFormat(image), options, pngLevel);
                out.add(written);
                out.commit();
            }
            BufferFiles files(frameBuffers, options);
            files.add(written);
            files.commit();
        });
    }
    writer.finish();
    if (gif) writeFileAtomically(output, gif->finish());
    if (webp) writeFileAtomically(output, webp->finish());
    if (f.views > 0) {
        const std::string json = camerasJsonPath(output);
        const std::string text = camerasJson(viewFiles, options.width, options.height, json);
        writeFileAtomically(json, std::vector<std::uint8_t>(text.begin(), text.end()));
    }
    return int(views.size());
}

}  // namespace facet::cli
