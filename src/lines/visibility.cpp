#include "lines/visibility.hpp"

#include <algorithm>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "lines/line_judge.hpp"

namespace facet::lines {
namespace {

constexpr std::size_t kItemsPerTask = 4096;

}  // namespace

void decideVisibility(const LineItems& lines, const raster::DrawData& draw, const Frame& frame,
                      const raster::SurfaceIds* ids, bool keepHidden, float margin,
                      VisibilityWork& work) {
    const int width = frame.width, height = frame.height;
    const double guardX = 1.0 + 2.0 * margin / width, guardY = 1.0 + 2.0 * margin / height;
    const JudgeContext context{draw, lines, ids, width, height, guardX, guardY, keepHidden};
    // Tasks of consecutive lines: each mesh's edges, then the items; their runs in that order.
    std::vector<LineTask>& tasks = work.tasks;
    RunBlocks& parts = work.runs;
    tasks.clear();
    auto split = [&](const MeshLines* mesh, std::size_t count) {
        for (std::size_t begin = 0; begin < count; begin += kItemsPerTask)
            tasks.push_back({mesh, begin, std::min(count, begin + kItemsPerTask)});
    };
    for (const MeshLines& mesh : lines.meshes)
        if (mesh.cached) split(&mesh, mesh.cached->edges.edges.size());
    split(nullptr, lines.items.size());
    parts.resize(tasks.size());
    work.batches.makeFor(std::size_t(tbb::this_task_arena::max_concurrency()));
    tbb::parallel_for(std::size_t(0), tasks.size(), [&](std::size_t t) {
        parts[t].clear();
        judgeLines(context, tasks[t], parts[t],
                   work.batches[std::size_t(tbb::this_task_arena::current_thread_index())]);
    });
}

}  // namespace facet::lines
