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
#include "pipeline/passes.hpp"
#include "pipeline/surface_pass.hpp"
#include "raster/draw_data.hpp"
#include "raster/setup.hpp"
#include "raster/surface_ids.hpp"
#include "raster/vertex_stage.hpp"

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
    lines::LineStage lines;
    std::unique_ptr<tbb::task_arena> arena;
    int arenaThreads = 0;
};

Renderer::Renderer() : state_(std::make_unique<State>()) {}
Renderer::~Renderer() = default;

namespace {

// Threads beyond TBB's pool (the cores this process may run on) are not asked for: TBB would
// not start them, and would say so on stderr.
int threadCount(int requested) {
    const int available = std::max(1, tbb::info::default_concurrency());
    return requested > 0 ? std::min(requested, available) : available;
}

raster::View cameraView(const Camera& camera, int width, int height) {
    raster::View view;
    view.view = camera.viewMatrix();
    view.projection = camera.projectionMatrix(float(width) / float(height));
    view.width = width;
    view.height = height;
    return view;
}

}  // namespace

const Frame& Renderer::render(const Scene& scene, const RenderOptions& options) {
    validateImageSize(options.width, options.height);
    if (options.drawsLines()) lines::validateLineOptions(options.lines);
    const std::vector<pipeline::Pass> passes = pipeline::planFrame(options);

    State& s = *state_;
    const int threads = threadCount(options.threads);
    if (!s.arena || s.arenaThreads != threads) {
        s.arena = std::make_unique<tbb::task_arena>(threads);
        s.arenaThreads = threads;
    }
    // A frame someone keeps is theirs: draw into new buffers.
    if (!s.frame || s.frame.use_count() > 1) s.frame = std::make_shared<Frame>();
    Frame& frame = *s.frame;
    frame.width = options.width;
    frame.height = options.height;
    const std::size_t pixels = std::size_t(options.width) * options.height;
    frame.rgba.resize(pixels * 4);
    frame.depth.resize(pixels);
    frame.visibleLines.clear();
    frame.hiddenLines.clear();
    const bool ids = std::any_of(passes.begin(), passes.end(),
                                 [](const pipeline::Pass& p) { return p.target.ids; });
    if (ids) {
        s.ids.triangle.resize(pixels);
        s.ids.record.resize(pixels);
    }
    const auto linePass = std::find_if(passes.begin(), passes.end(), [](const pipeline::Pass& p) {
        return p.kind == pipeline::PassKind::lines;
    });

    s.arena->execute([&] {
        raster::runVertexStage(scene, cameraView(scene.camera, frame.width, frame.height), options,
                               s.draw);
        // Before any surface is set up: a line drawing's surface pass skips the back faces of
        // closed pieces, which the line pass finds along with each mesh's edges.
        if (linePass != passes.end()) s.lines.prepare(scene, linePass->lines, s.draw);
        for (const pipeline::Pass& pass : passes) {
            switch (pass.kind) {
                case pipeline::PassKind::surfaces: {
                    raster::RenderTarget target;
                    target.width = frame.width;
                    target.height = frame.height;
                    target.rgba = pass.target.color ? frame.rgba.data() : nullptr;
                    target.depth = frame.depth.data();
                    target.ids = pass.target.ids ? &s.ids : nullptr;
                    pipeline::runSurfacePass(s.draw,
                                             pass.drawsTriangles ? s.draw.triangles.size() : 0,
                                             pass.state, target, s.chunks);
                    break;
                }
                case pipeline::PassKind::lines:
                    s.lines.draw(s.draw, pass.lines, ids ? &s.ids : nullptr, frame);
                    break;
            }
        }
    });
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
