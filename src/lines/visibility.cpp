#include "lines/visibility.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <tbb/parallel_for.h>

#include <glm/vec4.hpp>

#include "raster/clip.hpp"

namespace facet::lines {
namespace {

constexpr double kDepthEpsilon = 1.0 / (1 << 20);
// Pixels: a point on a side two surfaces share is inside both, whatever the rounding of their
// planes (stored in float: their sides are placed to ~1e-7 px).
constexpr double kInsideSlack = 1e-5;
constexpr std::size_t kItemsPerTask = 4096;

// Liang–Barsky in homogeneous clip space: the part of a→b inside near, far and the sides
// widened by guard (NDC units). False when nothing is left.
bool clipSegment(const glm::dvec4& a, const glm::dvec4& b, double guardX, double guardY, double& t0,
                 double& t1) {
    t0 = 0.0, t1 = 1.0;
    const double da[6] = {a.z + a.w,          a.w - a.z,          guardX * a.w + a.x,
                          guardX * a.w - a.x, guardY * a.w + a.y, guardY * a.w - a.y};
    const double db[6] = {b.z + b.w,          b.w - b.z,          guardX * b.w + b.x,
                          guardX * b.w - b.x, guardY * b.w + b.y, guardY * b.w - b.y};
    for (int k = 0; k < 6; ++k) {
        if (da[k] < 0.0 && db[k] < 0.0) return false;
        if (da[k] < 0.0)
            t0 = std::max(t0, da[k] / (da[k] - db[k]));
        else if (db[k] < 0.0)
            t1 = std::min(t1, da[k] / (da[k] - db[k]));
    }
    return t0 < t1;
}

// Field by field: a Run built whole and copied in stalls on the partial stores.
void addRun(std::vector<Run>& out, glm::vec2 a, glm::vec2 b, std::uint32_t keyA, std::uint32_t keyB,
            bool visible) {
    Run& run = out.emplace_back();
    run.a = a, run.b = b, run.keyA = keyA, run.keyB = keyB, run.visible = visible;
}

struct WindowPoint {
    double x, y, z;  // pixels, y down; window depth
};

WindowPoint toWindow(const glm::dvec4& c, int width, int height) {
    return {(c.x / c.w + 1.0) * 0.5 * width, (1.0 - c.y / c.w) * 0.5 * height,
            (c.z / c.w + 1.0) * 0.5};
}

// One line to judge: its ends, and the triangles it lies on (DrawData triangle
// ownerBase + owners[k]).
struct Line {
    std::uint32_t a, b;
    const std::uint32_t* owners;
    std::uint32_t ownerCount, ownerBase;
    bool knownHidden;
};

// The triangles a line lies on, the first two (all a manifold edge has) at hand.
struct Owners {
    const Line& line;
    std::uint32_t first, second;

    // Every line lies on at least one triangle (never kNoSurface).
    explicit Owners(const Line& l) : line(l) {
        first = l.ownerBase + l.owners[0];
        second = l.ownerBase + l.owners[l.ownerCount > 1 ? 1 : 0];
    }
    bool many() const { return line.ownerCount > 2; }
    // False for kNoSurface.
    bool has(std::uint32_t triangle) const {
        if (triangle == raster::SurfaceIds::kNoSurface) return false;
        if (triangle == first || triangle == second) return true;
        for (std::uint32_t k = 2; k < line.ownerCount; ++k)
            if (line.ownerBase + line.owners[k] == triangle) return true;
        return false;
    }
};

// Whether surface r is nearer at p than the line (depth z there) and its projection holds p.
// `standsForFan`: r was seen at p's own cell, and may stand for the other fan pieces of a
// triangle cut by the clipping planes. Branch-free: it is asked of four surfaces at a time.
bool hides(const raster::SetupTriangle& r, double px, double py, double z, bool standsForFan) {
    const double dx = px - r.originX, dy = py - r.originY;
    const double l1 = r.l1dx * dx + r.l1dy * dy, l2 = r.l2dx * dx + r.l2dy * dy;
    // Inside each side to within kInsideSlack pixels: a weight is the distance from the
    // opposite side over the height, and its gradient is one over the height.
    auto inside = [](double l, double gx, double gy) {
        return (l >= 0.0) | (l * l <= kInsideSlack * kInsideSlack * (gx * gx + gy * gy));
    };
    const bool holds =
        inside(l1, r.l1dx, r.l1dy) & inside(l2, r.l2dx, r.l2dy) &
        inside(1.0 - l1 - l2, -(double(r.l1dx) + r.l2dx), -(double(r.l1dy) + r.l2dy));
    // A triangle cut by the clipping planes is drawn as a fan of records: p may lie in a piece
    // no center saw, and the one seen at p's own cell is taken to reach it.
    const bool reaches = holds | (standsForFan & (r.baryIndex >= 0));
    // Nearer than the line all over the kInsideSlack disk around p, so that the slack cannot
    // let a steep surface (one seen edge-on) hide a line running past it.
    const double nearer = z - kDepthEpsilon - (r.z0 + l1 * r.dz1 + l2 * r.dz2);
    const double gx = double(r.dz1) * r.l1dx + double(r.dz2) * r.l2dx;
    const double gy = double(r.dz1) * r.l1dy + double(r.dz2) * r.l2dy;
    return reaches & (nearer > 0.0) &
           (nearer * nearer > kInsideSlack * kInsideSlack * (gx * gx + gy * gy));
}

inline constexpr std::uint32_t kNoRecord = UINT32_MAX;

struct Judge {
    const Frame& frame;
    const raster::SurfaceIds& ids;

    // −1: outside the image (no surface known); 0 hidden; 1 visible. `lastHider` is the record
    // that hid the line's previous piece (kNoRecord: none), asked first.
    int visibleAt(const Owners& owners, double px, double py, double z,
                  std::uint32_t& lastHider) const {
        const int width = frame.width, height = frame.height;
        // Cells from one conversion each: points lie within the clipping guard band, well above
        // −kShift, where truncation is the floor.
        constexpr int kShift = 1 << 16;
        const int cx = int(px + kShift) - kShift, cy = int(py + kShift) - kShift;
        if (cx < 0 || cy < 0 || cx >= width || cy >= height) return -1;
        // The 2×2 centers around p (its own cell's among them), asked together, without a
        // branch per center: most pieces end here.
        const int x0 = std::max(0, int(px + (kShift - 0.5)) - kShift);
        const int y0 = std::max(0, int(py + (kShift - 0.5)) - kShift);
        const int x1 = std::min(width - 1, x0 + 1), y1 = std::min(height - 1, y0 + 1);
        const std::uint32_t* triangles = ids.triangle.data();
        const std::size_t around[4] = {std::size_t(y0) * width + x0, std::size_t(y0) * width + x1,
                                       std::size_t(y1) * width + x0, std::size_t(y1) * width + x1};
        const std::uint32_t seenAt[4] = {triangles[around[0]], triangles[around[1]],
                                         triangles[around[2]], triangles[around[3]]};
        const std::size_t own = (cx - x0) + 2 * (cy - y0);  // p's own cell among the four
        bool ownerNear = seenAt[own] == raster::SurfaceIds::kNoSurface;
        for (std::uint32_t t : seenAt) ownerNear |= (t == owners.first) | (t == owners.second);
        if (ownerNear) return 1;
        if (owners.many())
            for (std::size_t n : around)
                if (owners.has(triangles[n])) return 1;

        // No face of the line's own near p: hidden iff a surface seen there is nearer at p and
        // holds it, as the setup record that drew it there tells. Along a line behind a wall
        // the surface that hid the last piece mostly hides this one: asked first (any surface
        // that is nearer and holds p hides it, seen at these centers or not).
        if (lastHider != kNoRecord && hides(ids.recordAt(lastHider), px, py, z, false)) return 0;
        // The four alike (a center showing no surface is judged as the own cell's, which
        // changes nothing).
        std::uint32_t hider = kNoRecord;
        for (std::size_t k = 4; k-- > 0;) {
            const std::size_t n =
                seenAt[k] == raster::SurfaceIds::kNoSurface ? around[own] : around[k];
            const std::uint32_t record = ids.record[n];
            if (hides(ids.recordAt(record), px, py, z, n == around[own])) hider = record;
        }
        if (hider == kNoRecord) return 1;
        lastHider = hider;
        return 0;
    }
};

void cutOne(const Judge* judge, const raster::DrawData& draw, const LineItems& lines,
            const Line& item, int width, int height, double guardX, double guardY, bool keepHidden,
            std::vector<Run>& out, std::vector<std::pair<double, int>>& pieces) {
    if (item.knownHidden && !keepHidden) return;
    WindowPoint p0, p1;
    std::uint32_t keyA = kUniqueEnd, keyB = kUniqueEnd;
    if (!((item.a | item.b) & kPointEnd) && (draw.outcode[item.a] | draw.outcode[item.b]) == 0) {
        // Both ends in the viewport: their window positions are known, nothing is cut off.
        const raster::WindowVertex &wa = draw.window[item.a], &wb = draw.window[item.b];
        p0 = {wa.fx, wa.fy, wa.z}, p1 = {wb.fx, wb.fy, wb.z};
        keyA = item.a, keyB = item.b;
    } else {
        const glm::dvec4 ca(lines.clipOf(draw, item.a)), cb(lines.clipOf(draw, item.b));
        double t0, t1;
        if (!clipSegment(ca, cb, guardX, guardY, t0, t1)) return;
        p0 = toWindow(ca + t0 * (cb - ca), width, height);
        p1 = toWindow(ca + t1 * (cb - ca), width, height);
        if (t0 == 0.0 && !(item.a & kPointEnd)) keyA = item.a;
        if (t1 == 1.0 && !(item.b & kPointEnd)) keyB = item.b;
        if (!std::isfinite(p0.x + p0.y + p1.x + p1.y)) return;  // an end at the eye itself
    }
    const glm::vec2 a(float(p0.x), float(p0.y)), b(float(p1.x), float(p1.y));
    if (!judge || item.knownHidden) {
        addRun(out, a, b, keyA, keyB, !item.knownHidden);
        return;
    }
    const Owners owners(item);

    // Pieces of equal length, at most a pixel along the major axis (√2 px), each judged at its
    // midpoint.
    const double dx = p1.x - p0.x, dy = p1.y - p0.y, dz = p1.z - p0.z;
    const int count = std::max(1, int(std::ceil(std::max(std::abs(dx), std::abs(dy)))));
    const double step = 1.0 / count;
    std::uint32_t lastHider = kNoRecord;
    auto stateOf = [&](int i) {
        const double tm = (i + 0.5) * step;
        const double px = p0.x + tm * dx, py = p0.y + tm * dy;
        return judge->visibleAt(owners, px, py, p0.z + tm * dz, lastHider);
    };
    // Most lines keep one state throughout: one run, nothing to merge.
    const int first = stateOf(0);
    int i = 1;
    while (i < count && stateOf(i) == first) ++i;
    if (i == count) {
        if (first != 0 || keepHidden) addRun(out, a, b, keyA, keyB, first != 0);
        return;
    }
    // pieces: (end parameter, state) of each stretch of one state.
    pieces.clear();
    pieces.emplace_back(i * step, first);
    for (; i < count; ++i) {
        const int state = stateOf(i);
        const double tEnd = i + 1 == count ? 1.0 : (i + 1) * step;
        if (pieces.back().second == state)
            pieces.back().first = tEnd;
        else
            pieces.emplace_back(tEnd, state);
    }
    pieces.back().first = 1.0;
    // Pieces outside the image take the state of the piece before them (or after, at the start).
    for (std::size_t i = 0; i < pieces.size(); ++i)
        if (pieces[i].second < 0) pieces[i].second = i > 0 ? pieces[i - 1].second : -1;
    for (std::size_t i = pieces.size(); i-- > 0;)
        if (pieces[i].second < 0)
            pieces[i].second = i + 1 < pieces.size() ? pieces[i + 1].second : 1;

    double start = 0.0;
    glm::vec2 from = a;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        if (i + 1 < pieces.size() && pieces[i + 1].second == pieces[i].second) continue;
        const double end = pieces[i].first;
        const bool atEnd = end >= 1.0;
        const glm::vec2 to = atEnd ? b : glm::vec2(float(p0.x + end * dx), float(p0.y + end * dy));
        const bool visible = pieces[i].second == 1;
        if (visible || keepHidden)
            addRun(out, from, to, start == 0.0 ? keyA : kUniqueEnd, atEnd ? keyB : kUniqueEnd,
                   visible);
        start = end, from = to;
    }
}

}  // namespace

void cutIntoRuns(const LineItems& lines, const raster::DrawData& draw, const Frame& frame,
                 const raster::SurfaceIds* ids, bool keepHidden, float margin, RunBlocks& parts) {
    const int width = frame.width, height = frame.height;
    const double guardX = 1.0 + 2.0 * margin / width, guardY = 1.0 + 2.0 * margin / height;
    // Tasks of consecutive lines: each mesh's edges, then the items; their runs in that order.
    struct Task {
        const MeshLines* mesh;  // null: items
        std::size_t begin, end;
    };
    std::vector<Task> tasks;
    auto split = [&](const MeshLines* mesh, std::size_t count) {
        for (std::size_t begin = 0; begin < count; begin += kItemsPerTask)
            tasks.push_back({mesh, begin, std::min(count, begin + kItemsPerTask)});
    };
    for (const MeshLines& mesh : lines.meshes)
        if (mesh.cached) split(&mesh, mesh.cached->edges.edges.size());
    split(nullptr, lines.items.size());
    parts.resize(tasks.size());
    std::optional<Judge> judge;
    if (ids) judge.emplace(Judge{frame, *ids});
    tbb::parallel_for(std::size_t(0), tasks.size(), [&](std::size_t t) {
        const Task& task = tasks[t];
        std::vector<std::pair<double, int>> pieces;
        std::vector<Run>& out = parts[t];
        out.clear();
        for (std::size_t i = task.begin; i < task.end; ++i) {
            Line line;
            if (task.mesh) {
                // Ask for the window positions of the ends of a line a little ahead.
                if (i + 16 < task.end) {
                    const MeshEdges::Edge& ahead = task.mesh->cached->edges.edges[i + 16];
                    for (std::uint32_t v : {ahead.v0, ahead.v1}) {
                        __builtin_prefetch(&draw.window[task.mesh->firstVertex + v]);
                        __builtin_prefetch(&draw.outcode[task.mesh->firstVertex + v]);
                    }
                }
                const std::uint8_t choice = task.mesh->choice[i];
                if (choice == kNotDrawn) continue;
                const MeshEdges& edges = task.mesh->cached->edges;
                const MeshEdges::Edge& e = edges.edges[i];
                line = {task.mesh->firstVertex + e.v0, task.mesh->firstVertex + e.v1,
                        &edges.faces[e.firstFace],     e.faceCount,
                        task.mesh->firstTriangle,      choice == kKnownHidden};
            } else {
                const LineItem& item = lines.items[i];
                line = {item.a,          item.b, &lines.owners[item.ownerBegin],
                        item.ownerCount, 0,      item.knownHidden};
            }
            cutOne(judge ? &*judge : nullptr, draw, lines, line, width, height, guardX, guardY,
                   keepHidden, out, pieces);
        }
    });
}

}  // namespace facet::lines
