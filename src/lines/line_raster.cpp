#include "lines/line_raster.hpp"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <glm/geometric.hpp>

namespace facet::lines {
namespace {

constexpr int kBandRows = 32;  // rows per band: many bands to share out, few repeated segments
constexpr std::size_t kSegmentsPerSlice = 16384;  // segments binned by one task

}  // namespace

void strokeSegments(const Polylines& lines, const std::vector<float>& depth, const Stroke& stroke,
                    std::vector<Segment>& out) {
    out.clear();
    const bool dashed = stroke.dash > 0.0f && stroke.gap > 0.0f;
    const float period = stroke.dash + stroke.gap;
    const bool hasDepth = depth.size() == lines.points.size();
    for (std::size_t l = 0; l < lines.count(); ++l) {
        float along = 0.0f;  // length drawn so far along this polyline, for the dash phase
        for (std::uint32_t i = lines.offsets[l]; i + 1 < lines.offsets[l + 1]; ++i) {
            const glm::vec2 a = lines.points[i], b = lines.points[i + 1];
            const float za = hasDepth ? depth[i] : 1.0f, zb = hasDepth ? depth[i + 1] : 1.0f;
            if (!dashed) {
                out.push_back({a, b, za, zb});
                continue;
            }
            const float length = glm::distance(a, b);
            if (length <= 0.0f) continue;
            // Dashes start at multiples of the period from the polyline's start.
            float s = std::floor(along / period) * period;
            for (; s < along + length; s += period) {
                const float from = std::max(s, along),
                            to = std::min(s + stroke.dash, along + length);
                const float u = (from - along) / length, v = (to - along) / length;
                if (from < to)
                    out.push_back(
                        {a + (b - a) * u, a + (b - a) * v, za + (zb - za) * u, za + (zb - za) * v});
            }
            along += length;
        }
    }
}

Stroke dashedStroke(const LineOptions& options) {
    const float unit = std::max(1.0f, options.width);
    return {options.width, options.color, 4.0f * unit, 3.0f * unit};
}

Stroke faintStroke(const LineOptions& options) {
    glm::vec4 color = options.color;
    color.a /= 3.0f;
    return {options.width, color, 0.0f, 0.0f};
}

namespace {

// Draws the segments that forEachIn(slice, visit) visits, slice by slice (in parallel).
template <class ForEachIn>
void drawSliced(std::size_t slices, const ForEachIn& forEachIn, float lineWidth,
                const glm::vec4& color, LineTarget target, LineScratch& scratch) {
    Frame& frame = target.frame;
    raster::LineLayer* layer = target.layer;
    const int width = frame.width, height = frame.height;
    const float radius = 0.5f * lineWidth, limit = radius + 0.5f;
    // Segments binned into bands of rows, each band drawn by one task: no pixel is shared
    // between tasks, and the maximum makes the order within a band irrelevant. The slices are
    // binned in groups of consecutive ones, each group by one task into buckets of its own, in
    // one pass (their room kept between frames: the same groups, the same sizes). 16 groups a
    // thread: the 1.3M sphere's wire frame 54.7 ms with 1 a thread, 51.7 with 16, 51.2 binned
    // by thread (whose buckets grew in whichever frame a thread first took more).
    const std::size_t bands = std::size_t(height + kBandRows - 1) / kBandRows;
    const std::size_t threads = std::size_t(tbb::this_task_arena::max_concurrency());
    const std::size_t groups = std::min(slices, 16 * threads);
    scratch.bandBuckets.resize(groups);
    for (std::vector<std::vector<Segment>>& buckets : scratch.bandBuckets) {
        buckets.resize(bands);
        for (std::vector<Segment>& bucket : buckets) bucket.clear();
    }
    tbb::parallel_for(std::size_t(0), groups, [&](std::size_t group) {
        std::vector<std::vector<Segment>>& buckets = scratch.bandBuckets[group];
        for (std::size_t slice = group * slices / groups; slice < (group + 1) * slices / groups;
             ++slice)
            forEachIn(slice, [&](const Segment& s) {
                const float top = std::min(s.a.y, s.b.y) - limit;
                const float bottom = std::max(s.a.y, s.b.y) + limit;
                if (!(bottom >= 0.0f && top < float(height))) return;  // off the image
                const std::size_t first = top > 0.0f ? std::size_t(top) / kBandRows : 0;
                const std::size_t last =
                    std::min(bands - 1, std::size_t(std::min(bottom, float(height))) / kBandRows);
                for (std::size_t band = first; band <= last; ++band) buckets[band].push_back(s);
            });
    });

    // Each band's coverage in a few rows of its thread's own, then blended over the frame.
    const float src[3] = {std::clamp(color.r, 0.0f, 1.0f), std::clamp(color.g, 0.0f, 1.0f),
                          std::clamp(color.b, 0.0f, 1.0f)};
    const float opacity = std::clamp(color.a, 0.0f, 1.0f);
    const std::size_t stride = std::size_t(width) + coverageRowPadding();
    // Every thread's rows made at once (by the first thread to draw a band, they would be made
    // in whichever frame first hands a thread one).
    auto makeRows = [&](std::vector<std::vector<float>>& rows, float value) {
        rows.resize(threads);
        for (std::vector<float>& r : rows)
            if (r.size() != stride * kBandRows) r.assign(stride * kBandRows, value);
    };
    makeRows(scratch.bandRows, 0.0f);
    if (layer) makeRows(scratch.bandDepths, raster::LineLayer::kNoLine);
    tbb::parallel_for(std::size_t(0), bands, [&](std::size_t band) {
        const int rowBegin = int(band) * kBandRows, rowEnd = std::min(height, rowBegin + kBandRows);
        bool any = false;
        for (const std::vector<std::vector<Segment>>& buckets : scratch.bandBuckets)
            any |= !buckets[band].empty();
        if (!any) return;
        // Zero when made, and put back to zero where written: most of a band's rows are empty.
        const std::size_t thread = std::size_t(tbb::this_task_arena::current_thread_index());
        std::vector<float>& coverage = scratch.bandRows[thread];
        float* depth = layer ? scratch.bandDepths[thread].data() : nullptr;  // as coverage
        RowSpan touched[kBandRows];
        std::fill(touched, touched + kBandRows, RowSpan{width, -1});
        for (const std::vector<std::vector<Segment>>& buckets : scratch.bandBuckets) {
            const std::vector<Segment>& bucket = buckets[band];
            if (!bucket.empty())
                coverBand(bucket.data(), bucket.size(), radius, width, stride, rowBegin, rowEnd,
                          coverage.data(), touched, depth);
        }
        for (int y = rowBegin; y < rowEnd; ++y) {
            const RowSpan span = touched[y - rowBegin];
            if (span.first > span.last) continue;
            if (layer) layer->rows[std::size_t(y)] = 1;
            const std::size_t offset = std::size_t(y - rowBegin) * stride;
            float* row = &coverage[offset];
            const std::size_t pixel = std::size_t(y) * width;
            for (int x = span.first; x <= std::min(span.last, width - 1); ++x) {
                const float a = std::min(1.0f, row[x]) * opacity;
                if (a <= 0.0f) continue;
                if (layer) {
                    glm::vec4& held = layer->color[pixel + x];
                    held = glm::vec4(src[0] * a, src[1] * a, src[2] * a, a) + held * (1.0f - a);
                    float& nearest = layer->depth[pixel + x];
                    nearest = std::min(nearest, depth[offset + x]);
                    continue;
                }
                std::uint8_t* out = &frame.rgba[(pixel + x) * 4];
                for (int k = 0; k < 4; ++k) {
                    const float c = k < 3 ? src[k] : 1.0f;
                    out[k] =
                        std::uint8_t(std::lrint(255.0f * (c * a) + float(out[k]) * (1.0f - a)));
                }
            }
            std::fill(row + span.first, row + span.last + 1, 0.0f);
            if (depth)
                std::fill(depth + offset + span.first, depth + offset + span.last + 1,
                          raster::LineLayer::kNoLine);
        }
    });
}

}  // namespace

void drawSegments(const std::vector<Segment>& segments, float lineWidth, const glm::vec4& color,
                  LineTarget target, LineScratch& scratch) {
    const std::size_t slices = (segments.size() + kSegmentsPerSlice - 1) / kSegmentsPerSlice;
    auto forEachIn = [&](std::size_t slice, auto&& visit) {
        const std::size_t end = std::min(segments.size(), (slice + 1) * kSegmentsPerSlice);
        for (std::size_t i = slice * kSegmentsPerSlice; i < end; ++i) visit(segments[i]);
    };
    drawSliced(slices, forEachIn, lineWidth, color, target, scratch);
}

void drawRuns(const RunBlocks& runs, bool visible, float lineWidth, const glm::vec4& color,
              LineTarget target, LineScratch& scratch) {
    auto forEachIn = [&](std::size_t block, auto&& visit) {
        for (const Run& run : runs[block])
            if (run.visible == visible) visit(Segment{run.a, run.b, run.za, run.zb});
    };
    drawSliced(runs.size(), forEachIn, lineWidth, color, target, scratch);
}

}  // namespace facet::lines
