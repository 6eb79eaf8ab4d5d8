// Renderer::render: the frame's order of events, in one place. The vertex stage transforms the
// scene as the camera sees it; then the passes planFrame lists (pipeline/passes.hpp) run in
// order, each parallel inside, none sharing a pixel between threads.
#include <facet/error.hpp>
#include <facet/render.hpp>

#include <algorithm>
#include <string>

#include <tbb/info.h>
#include <tbb/task_arena.h>

#include "lines/draw_lines.hpp"
#include "lines/polyline_rows.hpp"
#include "pipeline/blend_pass.hpp"
#include "pipeline/hidden_back_faces.hpp"
#include "pipeline/passes.hpp"
#include "pipeline/surface_buffers.hpp"
#include "pipeline/surface_pass.hpp"
#include "raster/draw_data.hpp"
#include "raster/line_layer.hpp"
#include "raster/multisample_raster.hpp"
#include "raster/sample_pattern.hpp"
#include "raster/setup.hpp"
#include "raster/surface_ids.hpp"
#include "raster/vertex_stage.hpp"
#include "shadow/shadow_pass.hpp"

namespace facet {

void validateImageSize(int width, int height) {
    if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
        throw Error("image size", std::to_string(width) + "x" + std::to_string(height) +
                                      " is not a usable image size (each side must be 1 to " +
                                      std::to_string(kMaxImageSide) + " pixels)");
}

// What a frame keeps from one frame to the next: the arrays the stages hand each other, the
// item buffer and each mesh's edges, so that rendering N frames of a scene allocates once.
struct Renderer::State {
    raster::DrawData draw;
    std::vector<raster::SetupChunk> chunks;
    std::shared_ptr<Frame> frame;  // shared with whoever keeps it (keepFrame)
    raster::SurfaceIds ids;
    pipeline::HiddenBackFaces hiddenBackFaces;
    lines::LineStage lines;
    shadow::ShadowPass shadows;
    std::vector<raster::SetupChunk> shadowChunks;  // a shadow map's setup output
    std::vector<raster::SetupChunk> blendChunks;   // the translucent triangles' setup output
    pipeline::ABuffers aBuffers;                   // per thread, a tile's translucent fragments
    raster::LineLayer lineLayer;                   // the lines, with translucent surfaces
    HugePageVector<std::uint8_t> sampleRgba;       // multisampled: each pixel's samples
    HugePageVector<float> sampleDepth;
    std::vector<std::uint64_t> sampledPixels;
    std::unique_ptr<tbb::task_arena> arena;
    int arenaThreads = 0;
};

int renderThreads(int requested) {
    // Threads beyond TBB's pool (the cores this process may run on) are not asked for: TBB
    // would not start them, and would say so on stderr.
    const int available = std::max(1, tbb::info::default_concurrency());
    return requested > 0 ? std::min(requested, available) : available;
}

void validateShadowOptions(const RenderOptions& options) {
    const ShadowOptions& o = options.shadows;
    if (o.method == ShadowMethod::off) return;
    if (options.shading == Shading::none)
        throw Error("shadows", "need shaded surfaces (flat, gouraud or phong), not a line drawing");
    if (o.mapSize < 0 || o.mapSize > kMaxShadowMapSize)
        throw Error("shadows", "a shadow map of " + std::to_string(o.mapSize) +
                                   " texels on a side is not usable (1 to " +
                                   std::to_string(kMaxShadowMapSize) + ", or 0 for the default)");
    if (!(o.softness >= 0.0f && o.softness <= kMaxShadowSoftness))
        throw Error("shadows", "a softness of " + std::to_string(o.softness) +
                                   " texels is not usable (0 to " +
                                   std::to_string(int(kMaxShadowSoftness)) + ")");
}

// Samples a frame may hold at once (8 bytes each: 2 GiB); a larger image is drawn in bands.
constexpr std::size_t kMaxFrameSamples = std::size_t(1) << 28;

void validateSamples(const RenderOptions& options, std::size_t pixels) {
    if (!raster::isSampleCount(options.samples))
        throw Error("samples", std::to_string(options.samples) +
                                   " samples a pixel is not a pattern there is (1, 2, 4, 8 or 16)");
    if (options.samples == 1 || options.shading == Shading::none) return;
    if (options.drawsShadows())
        throw Error("samples",
                    "multisampling does not combine with shadows yet: render shadows "
                    "with one sample a pixel");
    if (pixels * std::size_t(options.samples) > kMaxFrameSamples)
        throw Error("samples", std::to_string(options.samples) + " samples a pixel of " +
                                   std::to_string(pixels) +
                                   " pixels are more than a frame holds (" +
                                   std::to_string(kMaxFrameSamples) +
                                   "): draw the image in bands (RenderOptions::rows)");
}

RenderOptions::Rows rowsToRender(const RenderOptions& options) {
    const RenderOptions::Rows rows = options.rows;
    if (rows.count == 0 && rows.first == 0) return {0, options.height};
    if (rows.first < 0 || rows.count < 1 || rows.first > options.height - rows.count)
        throw Error("image rows", "rows " + std::to_string(rows.first) + " to " +
                                      std::to_string(std::int64_t(rows.first) + rows.count - 1) +
                                      " are not rows of an image " +
                                      std::to_string(options.height) + " pixels high");
    return rows;
}

Renderer::Renderer() : state_(std::make_unique<State>()) {}
Renderer::~Renderer() = default;

namespace {

// The camera's view of rows [drawn.first, drawn.first + drawn.count) of a width × height
// image: the whole image's projection, followed by the scale and shift in y that bring those
// rows to the whole of the viewport (as glFrustum's off-axis tiles of a large image do).
raster::View cameraView(const Camera& camera, int width, int height, RenderOptions::Rows drawn) {
    raster::View view;
    view.view = camera.viewMatrix();
    view.projection = camera.projectionMatrix(float(width) / float(height));
    view.width = width;
    view.height = drawn.count;
    view.rowsBelow = height - (drawn.first + drawn.count);
    if (drawn.count != height) {
        // Image row r lies at NDC y = 1 − 2r/H; the band's rows must run over [1, −1].
        const float scale = float(height) / float(drawn.count);
        const float center = 1.0f - float(2 * drawn.first + drawn.count) / float(height);
        glm::mat4 band(1.0f);
        band[1][1] = scale;
        band[3][1] = -scale * center;
        view.projection = band * view.projection;
    }
    return view;
}

// The rows a band's frame draws: its own, and as many beyond each edge as its lines need
// (within the image).
RenderOptions::Rows rowsDrawn(const RenderOptions& options, RenderOptions::Rows rows) {
    if (rows.count == options.height || !options.drawsLines()) return rows;
    const int reach = lines::reachBeyondBand(options.lines);
    const int first = std::max(0, rows.first - reach);
    const int end = std::min(options.height, rows.first + rows.count + reach);
    return {first, end - first};
}

// Keeps only the band's own rows of a frame drawn over `drawn`, and puts its polylines in the
// image's coordinates, cut to those rows.
void keepOwnRows(Frame& frame, RenderOptions::Rows drawn, RenderOptions::Rows rows) {
    const std::size_t above = std::size_t(rows.first - drawn.first) * frame.width;
    const std::size_t kept = std::size_t(rows.count) * frame.width;
    auto keep = [&](auto& buffer, std::size_t perPixel) {
        if (buffer.empty()) return;
        buffer.erase(buffer.begin(), buffer.begin() + std::ptrdiff_t(above * perPixel));
        buffer.resize(kept * perPixel);
    };
    keep(frame.rgba, 4);
    keep(frame.depth, 1);
    keep(frame.eyeDepth, 1);
    keep(frame.normals, 3);
    keep(frame.instanceId, 1);
    keep(frame.triangleId, 1);
    frame.height = rows.count;
    frame.firstRow = rows.first;
    if (drawn.first == 0 && drawn.count == rows.count) return;
    const float top = float(rows.first), bottom = float(rows.first + rows.count);
    lines::cutToRows(frame.visibleLines, float(drawn.first), top, bottom);
    lines::cutToRows(frame.hiddenLines, float(drawn.first), top, bottom);
}

// The shadow pass: the occluders built, or each shadow map drawn (depth only, by a surface pass
// of its own), then the pixels the lights do not reach shaded again.
void drawShadows(shadow::ShadowPass& shadows, std::vector<raster::SetupChunk>& mapChunks,
                 const Scene& scene, raster::DrawData& draw, const raster::SurfaceIds& ids,
                 const ShadowOptions& options, const raster::RasterState& state,
                 const raster::RenderTarget& target) {
    if (options.method == ShadowMethod::exact) {
        shadows.buildOccluders(draw);
    } else {
        shadow::ShadowMaps& maps = shadows.maps();
        maps.plan(draw, target.depth, target.width, target.height, options);
        shadows.closedCasters().update(scene, scene.camera.viewMatrix(), draw);
        raster::RasterState depthOnly;
        depthOnly.shading = Shading::none;
        depthOnly.subset = raster::TriangleSubset::opaque;  // translucent surfaces cast none
        // The frame's triangles, seen from each map in turn; the frame's own view back after
        // each (and whatever a pass throws).
        struct Unproject {
            shadow::ShadowMaps& maps;
            raster::DrawData& draw;
            ~Unproject() { maps.unproject(draw); }
        } unproject{maps, draw};
        for (std::size_t k = 0; k < maps.count(); ++k) {
            if (maps.map(k).size == 0) continue;
            maps.project(k, draw, shadows.closedCasters());
            pipeline::runSurfacePass(draw, draw.triangles.size(), depthOnly, maps.target(k),
                                     mapChunks);
            maps.unproject(draw);
        }
    }
    shadows.resolve(draw, ids, state, options, target);
}

// Each light checked (validateLight), an error saying which light.
void validateLights(const std::vector<Light>& lights) {
    for (std::size_t i = 0; i < lights.size(); ++i) {
        try {
            validateLight(lights[i]);
        } catch (const Error& e) {
            throw Error(e.subject(), "light " + std::to_string(i + 1) + ": " + e.problem());
        }
    }
}

}  // namespace

const Frame& Renderer::render(const Scene& scene, const RenderOptions& options) {
    validateImageSize(options.width, options.height);
    validateCamera(scene.camera);
    validateLights(scene.lights);
    if (options.drawsLines()) lines::validateLineOptions(options.lines);
    validateShadowOptions(options);
    if (options.drawsShadows())
        for (std::size_t i = shade::kMaxShadowLights; i < scene.lights.size(); ++i)
            if (scene.lights[i].castsShadows)
                throw Error("shadows", "only the first " + std::to_string(shade::kMaxShadowLights) +
                                           " lights can cast shadows; light " +
                                           std::to_string(i + 1) + " has castsShadows set");
    const RenderOptions::Rows rows = rowsToRender(options);
    const RenderOptions::Rows drawn = rowsDrawn(options, rows);
    const pipeline::FramePlan passes = pipeline::planFrame(options);

    State& s = *state_;
    const int threads = renderThreads(options.threads);
    if (!s.arena || s.arenaThreads != threads) {
        s.arena = std::make_unique<tbb::task_arena>(threads);
        s.arenaThreads = threads;
    }
    // A frame someone keeps is theirs: draw into new buffers.
    if (!s.frame || s.frame.use_count() > 1) s.frame = std::make_shared<Frame>();
    Frame& frame = *s.frame;
    frame.width = options.width;
    frame.height = drawn.count;
    frame.firstRow = drawn.first;
    const std::size_t pixels = std::size_t(options.width) * drawn.count;
    validateSamples(options, pixels);
    frame.rgba.resize(pixels * 4);
    frame.depth.resize(pixels);
    frame.visibleLines.clear();
    frame.hiddenLines.clear();
    frame.blendMerged = 0;
    const bool ids = std::any_of(passes.begin(), passes.end(),
                                 [](const pipeline::Pass& p) { return p.target.ids; });
    if (ids) {
        s.ids.triangle.resize(pixels);   // cleared by the tiles
        s.ids.record.resize(pixels, 0);  // read unasked where no surface is: a record, not garbage
    }
    const auto linePass = std::find_if(passes.begin(), passes.end(), [](const pipeline::Pass& p) {
        return p.kind == pipeline::PassKind::lines;
    });
    const bool blends = std::any_of(passes.begin(), passes.end(), [](const pipeline::Pass& p) {
        return p.kind == pipeline::PassKind::blend;
    });

    // The frame's color and depth, as the passes draw into them.
    raster::RenderTarget image;
    image.width = frame.width;
    image.height = frame.height;
    image.rgba = frame.rgba.data();
    image.depth = frame.depth.data();
    // Shaded surfaces multisampled into buffers of their own, which the image is resolved from.
    const bool multisampled = options.samples > 1 && options.shading != Shading::none;
    if (multisampled) {
        const raster::TileGrid grid = pipeline::tileGridFor(frame.width, frame.height);
        const std::size_t samples = std::size_t(grid.count()) * raster::TileGrid::kTileSize *
                                    raster::TileGrid::kTileSize * std::size_t(options.samples);
        s.sampleRgba.resize(samples * 4);  // made by the tiles that need them
        s.sampleDepth.resize(samples);
        s.sampledPixels.resize(std::size_t(grid.count()) * raster::TileGrid::kTileSize);
    }
    s.arena->execute([&] {
        const raster::View camera = cameraView(scene.camera, options.width, options.height, drawn);
        raster::runVertexStage(scene, camera, options, s.draw);
        s.hiddenBackFaces.mark(scene, camera.view, s.draw);
        // Before any surface is set up: a line drawing's surface pass skips the back faces of
        // closed pieces, which the line pass finds along with each mesh's edges.
        if (linePass != passes.end()) s.lines.prepare(scene, linePass->lines, s.draw);
        for (const pipeline::Pass& pass : passes) {
            switch (pass.kind) {
                case pipeline::PassKind::surfaces: {
                    raster::RenderTarget target = image;
                    if (!pass.target.color) target.rgba = nullptr;
                    target.ids = pass.target.ids ? &s.ids : nullptr;
                    if (multisampled && target.rgba) {
                        target.samples = options.samples;
                        target.sampleRgba = s.sampleRgba.data();
                        target.sampleDepth = s.sampleDepth.data();
                        target.sampledPixels = s.sampledPixels.data();
                    }
                    pipeline::runSurfacePass(s.draw,
                                             pass.drawsTriangles ? s.draw.triangles.size() : 0,
                                             pass.state, target, s.chunks);
                    if (target.samples > 1) raster::resolveSamples(target);
                    break;
                }
                case pipeline::PassKind::shadows:
                    drawShadows(s.shadows, s.shadowChunks, scene, s.draw, s.ids, options.shadows,
                                pass.state, image);
                    break;
                case pipeline::PassKind::lines: {
                    // Under the translucent surfaces in front of them: drawn apart, for the
                    // blend pass to composite.
                    const bool apart = blends && !s.draw.translucent.empty();
                    s.lines.draw(s.draw, pass.lines,
                                 pass.lines.decidesVisibility ? &s.ids : nullptr, frame,
                                 apart ? &s.lineLayer : nullptr);
                    break;
                }
                case pipeline::PassKind::blend:
                    frame.blendMerged = pipeline::runBlendPass(
                        s.draw, pass.state, options.blending.alphaChannel, image, &s.lineLayer,
                        options.lines.width, s.blendChunks, s.aBuffers);
                    break;
            }
        }
        pipeline::fillSurfaceBuffers(scene, s.draw, s.ids, options, frame);
    });
    if (drawn.first != rows.first || drawn.count != rows.count) keepOwnRows(frame, drawn, rows);
    return frame;
}

std::shared_ptr<const Frame> Renderer::keepFrame() const {
    return state_->frame;
}

Frame Renderer::takeFrame() {
    std::shared_ptr<Frame>& frame = state_->frame;
    if (!frame) return {};
    if (frame.use_count() > 1) return *frame;  // kept elsewhere: theirs stays as it is
    Frame taken = std::move(*frame);
    frame.reset();
    return taken;
}

Frame render(const Scene& scene, const RenderOptions& options) {
    Renderer renderer;
    renderer.render(scene, options);
    return renderer.takeFrame();
}

}  // namespace facet
