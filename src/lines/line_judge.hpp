// The judge of line visibility (the rule is in lines/visibility.hpp): one task's lines clipped,
// projected and cut into pieces, each piece's state decided against the item buffer, and the
// states merged into runs (lines/runs.hpp).
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "lines/line_items.hpp"
#include "lines/runs.hpp"
#include "raster/draw_data.hpp"
#include "raster/surface_ids.hpp"

namespace facet::lines {

// What every task of a frame is judged against.
struct JudgeContext {
    const raster::DrawData& draw;
    const LineItems& lines;
    const raster::SurfaceIds* ids;  // null: every line is visible (the wire frame)
    int width, height;              // the image's
    double guardX, guardY;          // how far beyond the viewport lines are kept, in NDC units
    bool keepHidden;
};

// Consecutive lines: edges [begin, end) of a mesh, or (mesh null) items [begin, end).
struct LineTask {
    const MeshLines* mesh;
    std::size_t begin, end;
};

// The working memory of judging: a batch for each thread of the arena, kept from frame to frame
// (made by each thread as it first judges, a thread would allocate in whichever frame first
// hands it a task).
class JudgeBatches {
  public:
    struct Batch;
    JudgeBatches();
    ~JudgeBatches();
    void makeFor(std::size_t threads);  // a batch for threads 0 … threads − 1
    Batch& operator[](std::size_t thread) { return *batches_[thread]; }

  private:
    std::vector<std::unique_ptr<Batch>> batches_;
};

// Appends the task's runs to `out`, in line order, with `batch` (the judging thread's).
void judgeLines(const JudgeContext& context, const LineTask& task, std::vector<Run>& out,
                JudgeBatches::Batch& batch);

}  // namespace facet::lines
