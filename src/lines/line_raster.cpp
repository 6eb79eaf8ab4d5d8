#include "lines/line_raster.hpp"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

namespace facet::lines {
namespace {

constexpr int kBandRows = 16;  // rows per band: many bands to share out, few repeated segments

}  // namespace

void strokeSegments(const Polylines& lines, const Stroke& stroke, std::vector<Segment>& out) {
    out.clear();
    const bool dashed = stroke.dash > 0.0f && stroke.gap > 0.0f;
    const float period = stroke.dash + stroke.gap;
    for (std::size_t l = 0; l < lines.count(); ++l) {
        float along = 0.0f;  // length drawn so far along this polyline, for the dash phase
        for (std::uint32_t i = lines.offsets[l]; i + 1 < lines.offsets[l + 1]; ++i) {
            const glm::vec2 a = lines.points[i], b = lines.points[i + 1];
            if (!dashed) {
                out.push_back({a, b});
                continue;
            }
            const float length = glm::distance(a, b);
            if (length <= 0.0f) continue;
            // Dashes start at multiples of the period from the polyline's start.
            float s = std::floor(along / period) * period;
            for (; s < along + length; s += period) {
                const float from = std::max(s, along),
                            to = std::min(s + stroke.dash, along + length);
                if (from < to)
                    out.push_back({a + (b - a) * ((from - along) / length),
                                   a + (b - a) * ((to - along) / length)});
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

void lineCoverage(const std::vector<Segment>& segments, float lineWidth, int width, int height,
                  LineScratch& scratch, Coverage& coverage) {
    coverage.stride = std::size_t(width) + coverageRowPadding();
    coverage.values.assign(coverage.stride * height, 0.0f);
    const float radius = 0.5f * lineWidth, limit = radius + 0.5f;
    // Segments binned into bands of rows (counting sort), each band drawn by one task: no pixel
    // is shared between tasks, and the maximum makes the order within a band irrelevant.
    const int bands = (height + kBandRows - 1) / kBandRows;
    auto bandRange = [&](const Segment& s, int& first, int& last) {
        const float top = std::min(s.a.y, s.b.y) - limit, bottom = std::max(s.a.y, s.b.y) + limit;
        first = std::clamp(int(std::floor(top)) / kBandRows, 0, bands - 1);
        last = std::clamp(int(std::floor(bottom)) / kBandRows, 0, bands - 1);
        if (bottom < 0.0f || top >= float(height)) first = 1, last = 0;  // off the image
    };
    std::vector<std::uint32_t>& start = scratch.bandStart;
    std::vector<std::uint32_t>& members = scratch.bandMembers;
    start.assign(std::size_t(bands) + 1, 0);
    for (const Segment& s : segments) {
        int first, last;
        bandRange(s, first, last);
        for (int b = first; b <= last; ++b) ++start[b + 1];
    }
    for (int b = 0; b < bands; ++b) start[b + 1] += start[b];
    members.resize(start[bands]);
    scratch.fill.assign(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < segments.size(); ++i) {
        int first, last;
        bandRange(segments[i], first, last);
        for (int b = first; b <= last; ++b) members[scratch.fill[b]++] = std::uint32_t(i);
    }
    tbb::parallel_for(0, bands, [&](int band) {
        const int rowBegin = band * kBandRows, rowEnd = std::min(height, rowBegin + kBandRows);
        coverBand(segments.data(), members.data() + start[band], start[band + 1] - start[band],
                  radius, width, coverage.stride, rowBegin, rowEnd, coverage.values.data());
    });
}

void compositeCoverage(const Coverage& coverage, const glm::vec4& color, Frame& frame) {
    const float src[4] = {std::clamp(color.r, 0.0f, 1.0f), std::clamp(color.g, 0.0f, 1.0f),
                          std::clamp(color.b, 0.0f, 1.0f), 1.0f};
    const float opacity = std::clamp(color.a, 0.0f, 1.0f);
    tbb::parallel_for(0, frame.height, [&](int y) {
        for (int x = 0; x < frame.width; ++x) {
            const std::size_t pixel = std::size_t(y) * frame.width + x;
            const float a = std::min(1.0f, coverage.values[y * coverage.stride + x]) * opacity;
            if (a <= 0.0f) continue;
            std::uint8_t* out = &frame.rgba[pixel * 4];
            for (int k = 0; k < 4; ++k)
                out[k] =
                    std::uint8_t(std::lrint(255.0f * (src[k] * a) + float(out[k]) * (1.0f - a)));
        }
    });
}

}  // namespace facet::lines
