#include "lines/visibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <tbb/parallel_for.h>

#include <glm/vec4.hpp>

#include "raster/clip.hpp"

namespace facet::lines {
namespace {

constexpr double kDepthEpsilon = 1.0 / (1 << 20);
constexpr double kInsideSlack = 1e-3;  // pixels: a point on a shared side is inside both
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

struct WindowPoint {
    double x, y, z;  // pixels, y down; window depth
};

WindowPoint toWindow(const glm::dvec4& c, int width, int height) {
    return {(c.x / c.w + 1.0) * 0.5 * width, (1.0 - c.y / c.w) * 0.5 * height,
            (c.z / c.w + 1.0) * 0.5};
}

struct Judge {
    const LineItems& lines;
    const raster::DrawData& draw;
    const Frame& frame;
    const raster::SurfaceIds& ids;

    bool owns(const LineItem& item, std::uint32_t triangle) const {
        for (std::uint32_t k = 0; k < item.ownerCount; ++k)
            if (lines.owners[item.ownerBegin + k] == triangle) return true;
        return false;
    }

    // −1: outside the image (no surface known); 0 hidden; 1 visible.
    int visibleAt(const LineItem& item, double px, double py, double z, int cx, int cy) const {
        const int width = frame.width, height = frame.height;
        if (cx < 0 || cy < 0 || cx >= width || cy >= height) return -1;
        const std::size_t pixel = std::size_t(cy) * width + cx;
        const std::uint32_t t = ids.pixels[pixel].triangle;
        if (t == raster::SurfaceIds::kNoSurface || owns(item, t)) return 1;
        const int x0 = int(std::floor(px - 0.5)), y0 = int(std::floor(py - 0.5));
        for (int y = std::max(0, y0); y <= std::min(height - 1, y0 + 1); ++y)
            for (int x = std::max(0, x0); x <= std::min(width - 1, x0 + 1); ++x) {
                const std::uint32_t u = ids.pixels[std::size_t(y) * width + x].triangle;
                if (u != raster::SurfaceIds::kNoSurface && owns(item, u)) return 1;
            }

        // The surfaces nearest the eye at the four pixel centers around p (its own cell's first):
        // one that is nearer at p than the line and whose projection holds p hides it. The
        // setup record that drew the surface there gives both, from its depth and weight planes.
        std::uint32_t seen[5];
        int seenCount = 0;
        auto hides = [&](std::size_t n, bool center) {
            const raster::SurfaceIds::Pixel at = ids.pixels[n];
            if (at.triangle == raster::SurfaceIds::kNoSurface) return false;
            if (std::find(seen, seen + seenCount, at.record) != seen + seenCount) return false;
            seen[seenCount++] = at.record;
            if (owns(item, at.triangle)) return false;
            const raster::SetupTriangle& r = ids.record(at.record);
            const double dx = px - r.originX, dy = py - r.originY;
            const double l1 = r.l1dx * dx + r.l1dy * dy, l2 = r.l2dx * dx + r.l2dy * dy;
            const double zAt = r.z0 + l1 * r.dz1 + l2 * r.dz2;
            if (!(zAt < z - kDepthEpsilon)) return false;
            // Inside each side to within kInsideSlack pixels: a weight is the distance from the
            // opposite side over the height, and its gradient is one over the height.
            auto inside = [](double l, double gx, double gy) {
                return l >= 0.0 || l * l <= kInsideSlack * kInsideSlack * (gx * gx + gy * gy);
            };
            if (inside(l1, r.l1dx, r.l1dy) && inside(l2, r.l2dx, r.l2dy) &&
                inside(1.0 - l1 - l2, -(double(r.l1dx) + r.l2dx), -(double(r.l1dy) + r.l2dy)))
                return true;
            // A triangle cut by the clipping planes is drawn as a fan of records: p may lie in
            // a piece no center saw, and the one seen at p's own cell is taken to reach it.
            return center && r.baryIndex >= 0;
        };
        if (hides(pixel, true)) return 0;
        for (int y = std::max(0, y0); y <= std::min(height - 1, y0 + 1); ++y)
            for (int x = std::max(0, x0); x <= std::min(width - 1, x0 + 1); ++x)
                if (hides(std::size_t(y) * width + x, false)) return 0;
        return 1;
    }
};

void cutOne(const Judge* judge, const raster::DrawData& draw, const LineItems& lines,
            std::size_t index, int width, int height, double guardX, double guardY, bool keepHidden,
            std::vector<Run>& out, std::vector<std::pair<double, int>>& pieces) {
    const LineItem& item = lines.items[index];
    if (item.knownHidden && !keepHidden) return;
    const glm::dvec4 ca(lines.clipOf(draw, item.a)), cb(lines.clipOf(draw, item.b));
    double t0, t1;
    if (!clipSegment(ca, cb, guardX, guardY, t0, t1)) return;
    const WindowPoint p0 = toWindow(ca + t0 * (cb - ca), width, height);
    const WindowPoint p1 = toWindow(ca + t1 * (cb - ca), width, height);
    const std::uint32_t keyA = t0 == 0.0 && !(item.a & kPointEnd) ? item.a : kUniqueEnd;
    const std::uint32_t keyB = t1 == 1.0 && !(item.b & kPointEnd) ? item.b : kUniqueEnd;
    if (!std::isfinite(p0.x + p0.y + p1.x + p1.y)) return;  // an end at the eye itself
    const glm::vec2 a(float(p0.x), float(p0.y)), b(float(p1.x), float(p1.y));
    if (!judge || item.knownHidden) {
        out.push_back({a, b, keyA, keyB, !item.knownHidden});
        return;
    }

    // Walk the pixel cells from p0 to p1 (Amanatides–Woo); pieces: (end parameter, state).
    pieces.clear();
    const double dx = p1.x - p0.x, dy = p1.y - p0.y;
    int cx = int(std::floor(p0.x)), cy = int(std::floor(p0.y));
    const int endX = int(std::floor(p1.x)), endY = int(std::floor(p1.y));
    const int stepX = dx > 0 ? 1 : -1, stepY = dy > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    const double tDeltaX = dx != 0.0 ? std::abs(1.0 / dx) : inf;
    const double tDeltaY = dy != 0.0 ? std::abs(1.0 / dy) : inf;
    double tMaxX = dx > 0 ? (cx + 1 - p0.x) / dx : dx < 0 ? (cx - p0.x) / dx : inf;
    double tMaxY = dy > 0 ? (cy + 1 - p0.y) / dy : dy < 0 ? (cy - p0.y) / dy : inf;
    double t = 0.0;
    const int maxCells = std::abs(endX - cx) + std::abs(endY - cy) + 3;  // + rounding
    for (int n = 0; n < maxCells; ++n) {
        const bool last = cx == endX && cy == endY;
        const double tNext = last ? 1.0 : std::min({tMaxX, tMaxY, 1.0});
        const double tm = 0.5 * (t + tNext);
        const int state = judge->visibleAt(item, p0.x + tm * dx, p0.y + tm * dy,
                                           p0.z + tm * (p1.z - p0.z), cx, cy);
        if (!pieces.empty() && pieces.back().second == state)
            pieces.back().first = tNext;
        else
            pieces.emplace_back(tNext, state);
        if (last || tNext >= 1.0) break;
        if (tMaxX < tMaxY)
            cx += stepX, tMaxX += tDeltaX;
        else
            cy += stepY, tMaxY += tDeltaY;
        t = tNext;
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
            out.push_back(
                {from, to, start == 0.0 ? keyA : kUniqueEnd, atEnd ? keyB : kUniqueEnd, visible});
        start = end, from = to;
    }
}

}  // namespace

void cutIntoRuns(const LineItems& lines, const raster::DrawData& draw, const Frame& frame,
                 const raster::SurfaceIds* ids, bool keepHidden, float margin, RunBlocks& parts) {
    const int width = frame.width, height = frame.height;
    const double guardX = 1.0 + 2.0 * margin / width, guardY = 1.0 + 2.0 * margin / height;
    const std::size_t tasks = (lines.items.size() + kItemsPerTask - 1) / kItemsPerTask;
    parts.resize(tasks);
    std::optional<Judge> judge;
    if (ids) judge.emplace(Judge{lines, draw, frame, *ids});
    tbb::parallel_for(std::size_t(0), tasks, [&](std::size_t task) {
        std::vector<std::pair<double, int>> pieces;
        parts[task].clear();
        const std::size_t end = std::min(lines.items.size(), (task + 1) * kItemsPerTask);
        for (std::size_t i = task * kItemsPerTask; i < end; ++i)
            cutOne(judge ? &*judge : nullptr, draw, lines, i, width, height, guardX, guardY,
                   keepHidden, parts[task], pieces);
    });
}

}  // namespace facet::lines
