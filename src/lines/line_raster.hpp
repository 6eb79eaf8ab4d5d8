// Antialiased lines by coverage. A line of width w is the set of points within w/2 of its
// polyline (round caps and joins, as SVG's stroke-linecap/linejoin="round"); a pixel's coverage is
// the overlap of its unit extent across the line with the line's width. Coverage is kept per
// pixel as the maximum over every segment, so joints, crossings and the two runs that meet at a
// vertex never darken twice, and the result does not depend on drawing order.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <facet/render.hpp>

#include "lines/segment_coverage.hpp"
#include "lines/visibility.hpp"
#include "raster/line_layer.hpp"

namespace facet::lines {

struct Stroke {
    float width = 1.0f;
    glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
    float dash = 0.0f, gap = 0.0f;  // dash pattern along each polyline, pixels; 0: solid
};

// The dash pattern for hidden lines drawn dashed, shared with the SVG writer.
Stroke dashedStroke(const LineOptions& options);
// Hidden lines drawn faint: the line color at a third of its opacity.
Stroke faintStroke(const LineOptions& options);

// Work areas kept between frames.
// Kept from frame to frame, each part sized by what the frame is (not by which thread happened
// to take which task), so that a frame like the last allocates nothing.
struct LineScratch {
    std::vector<std::vector<std::vector<Segment>>> bandBuckets;  // per group of slices, per band
    std::vector<std::vector<float>> bandRows;    // per thread of the arena (its index)
    std::vector<std::vector<float>> bandDepths;  // likewise, drawing into a layer
    std::vector<float> polylineDepth;            // the chained points' window depths, for dashes
};

// The segments to draw for polylines in a stroke: each segment, or with a dash pattern its
// dashes, the pattern starting over at each polyline (as SVG's stroke-dasharray does).
// `depth`: each point's window depth (or empty: depth 1 throughout).
void strokeSegments(const Polylines& lines, const std::vector<float>& depth, const Stroke& stroke,
                    std::vector<Segment>& out);

// Where lines are drawn: over the frame's image, or (the frame having translucent surfaces)
// into a layer of their own that the blend pass composites.
struct LineTarget {
    Frame& frame;
    raster::LineLayer* layer = nullptr;
};

// Draws the segments, `lineWidth` pixels wide, over the target by coverage:
// C = Cs·a + Cd·(1 − a), a = coverage·As (in a layer, over what earlier strokes left there,
// each pixel keeping the least depth of the segments that cover it).
void drawSegments(const std::vector<Segment>& segments, float lineWidth, const glm::vec4& color,
                  LineTarget target, LineScratch& scratch);
// The same for the runs whose `visible` equals `visible` (solid lines need no chaining).
void drawRuns(const RunBlocks& runs, bool visible, float lineWidth, const glm::vec4& color,
              LineTarget target, LineScratch& scratch);

}  // namespace facet::lines
