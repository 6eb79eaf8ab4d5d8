#include "lines/intersections.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <tbb/parallel_for.h>

#include <facet/error.hpp>
#include <glm/geometric.hpp>

namespace facet::lines {
namespace {

// Cell side over the mean triangle size. Frames of the 940k-triangle bunny with intersections:
// 0.75 → 4.1 s, 1.5 → 0.69 s, 3 → 0.39 s, 6 → 0.32 s, 12 → 0.51 s (small cells repeat the
// overlap test of a pair in every cell both reach).
constexpr double kCellScale = 5.0;
// The most pairs of triangles tested for one frame: a few seconds of work on two cores.
constexpr double kPairBudget = 400e6;

struct Box {
    glm::vec3 min, max;
};

struct Segment3 {
    glm::vec3 a, b;
    std::uint32_t first, second;  // the triangles
};

// Where the triangle (corners p, signed distances d to the other's plane) meets that plane.
bool crossing(const glm::dvec3 (&p)[3], const double (&d)[3], glm::dvec3& from, glm::dvec3& to) {
    glm::dvec3 found[3];
    int n = 0;
    for (int k = 0; k < 3 && n < 3; ++k) {
        const int j = (k + 1) % 3;
        if (d[k] == 0.0) found[n++] = p[k];
        if ((d[k] < 0.0 && d[j] > 0.0) || (d[k] > 0.0 && d[j] < 0.0))
            found[n++] = p[k] + (p[j] - p[k]) * (d[k] / (d[k] - d[j]));
    }
    if (n < 2) return false;
    from = found[0], to = found[1];
    return true;
}

double side(const glm::dvec3& n, double offset, const glm::dvec3& p) {
    return glm::dot(n, p) - offset;
}

// The segment two triangles share, when they cross (not merely touch at a point, not coplanar).
bool intersect(const glm::dvec3 (&a)[3], const glm::dvec3 (&b)[3], glm::dvec3& from,
               glm::dvec3& to) {
    const glm::dvec3 na = glm::cross(a[1] - a[0], a[2] - a[0]);
    const glm::dvec3 nb = glm::cross(b[1] - b[0], b[2] - b[0]);
    const double oa = glm::dot(na, a[0]), ob = glm::dot(nb, b[0]);
    double db[3], da[3];
    for (int k = 0; k < 3; ++k) db[k] = side(na, oa, b[k]), da[k] = side(nb, ob, a[k]);
    auto oneSide = [](const double(&d)[3]) {
        return (d[0] > 0 && d[1] > 0 && d[2] > 0) || (d[0] < 0 && d[1] < 0 && d[2] < 0);
    };
    if (oneSide(db) || oneSide(da)) return false;
    if (da[0] == 0 && da[1] == 0 && da[2] == 0) return false;  // coplanar: no line to draw
    glm::dvec3 a0, a1, b0, b1;
    if (!crossing(a, da, a0, a1) || !crossing(b, db, b0, b1)) return false;
    const glm::dvec3 dir = glm::cross(na, nb);
    double ta0 = glm::dot(dir, a0), ta1 = glm::dot(dir, a1);
    double tb0 = glm::dot(dir, b0), tb1 = glm::dot(dir, b1);
    if (ta0 > ta1) std::swap(ta0, ta1), std::swap(a0, a1);
    if (tb0 > tb1) std::swap(tb0, tb1), std::swap(b0, b1);
    const double lo = std::max(ta0, tb0), hi = std::min(ta1, tb1);
    if (!(lo < hi)) return false;
    from = ta0 >= tb0 ? a0 : b0;
    to = ta1 <= tb1 ? a1 : b1;
    return true;
}

bool shareCorner(const glm::vec3 (&a)[3], const glm::vec3 (&b)[3]) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (a[i] == b[j]) return true;
    return false;
}

}  // namespace

void collectIntersections(const raster::DrawData& draw, LineItems& out) {
    const std::size_t count = draw.triangles.size();
    if (count < 2) return;
    std::vector<Box> boxes(count);
    Box all{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
    for (std::size_t t = 0; t < count; ++t) {
        const glm::uvec3 v = draw.triangles[t];
        const glm::vec3 &p = draw.eyePosition[v.x], &q = draw.eyePosition[v.y],
                        &r = draw.eyePosition[v.z];
        boxes[t] = {glm::min(p, glm::min(q, r)), glm::max(p, glm::max(q, r))};
        all.min = glm::min(all.min, boxes[t].min);
        all.max = glm::max(all.max, boxes[t].max);
    }
    // Cubic cells a few times the average triangle: most triangles fall in one cell or two.
    const glm::vec3 extent = glm::max(all.max - all.min, glm::vec3(1e-20f));
    double meanSize = 0.0;
    for (const Box& b : boxes) {
        const glm::vec3 size = b.max - b.min;
        meanSize += std::max({size.x, size.y, size.z});
    }
    meanSize /= double(count);
    float cell =
        std::max(float(kCellScale * meanSize), std::max({extent.x, extent.y, extent.z}) / 1024.0f);

    // Triangles per cell, in CSR order (triangles ascending within a cell). Cells grow until
    // there are at most a few per triangle and the memberships fit a budget, so that long
    // slivers or triangles scattered through a big volume cannot ask for gigabytes.
    glm::ivec3 dims;
    glm::vec3 scale;
    std::size_t cellCount = 0;
    std::vector<std::uint32_t> start, members;
    auto cellOf = [&](const glm::vec3& p) {
        return glm::clamp(glm::ivec3((p - all.min) * scale), glm::ivec3(0), dims - 1);
    };
    auto cellIndex = [&](int x, int y, int z) {
        return (std::size_t(z) * dims.y + y) * dims.x + x;
    };
    auto forCells = [&](std::size_t t, auto&& visit) {
        const glm::ivec3 lo = cellOf(boxes[t].min), hi = cellOf(boxes[t].max);
        for (int z = lo.z; z <= hi.z; ++z)
            for (int y = lo.y; y <= hi.y; ++y)
                for (int x = lo.x; x <= hi.x; ++x) visit(cellIndex(x, y, z));
    };
    const std::size_t cellBudget = std::max<std::size_t>(4096, 8 * count);
    const std::size_t memberBudget = std::max<std::size_t>(1u << 20, 16 * count);
    while (true) {
        for (int k = 0; k < 3; ++k)
            dims[k] = std::clamp(int(std::ceil(extent[k] / std::max(cell, 1e-20f))), 1, 1024);
        cellCount = std::size_t(dims.x) * dims.y * dims.z;
        scale = glm::vec3(dims) / extent;
        std::size_t memberships = 0;
        if (cellCount <= cellBudget) {
            for (std::size_t t = 0; t < count && memberships <= memberBudget; ++t) {
                const glm::ivec3 span = cellOf(boxes[t].max) - cellOf(boxes[t].min) + 1;
                memberships += std::size_t(span.x) * span.y * span.z;
            }
            if (memberships <= memberBudget || cellCount == 1) break;
        }
        cell *= 2.0f;
    }
    start.assign(cellCount + 1, 0);
    for (std::size_t t = 0; t < count; ++t) forCells(t, [&](std::size_t c) { ++start[c + 1]; });
    for (std::size_t c = 0; c < cellCount; ++c) start[c + 1] += start[c];
    members.resize(start[cellCount]);
    {
        std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
        for (std::size_t t = 0; t < count; ++t)
            forCells(t, [&](std::size_t c) { members[next[c]++] = std::uint32_t(t); });
    }

    // Crowded cells (a vertex shared by thousands of slivers, long slivers across each other)
    // would take minutes of pair tests: refused with a message rather than left to run.
    double pairs = 0.0;
    for (std::size_t c = 0; c < cellCount; ++c) {
        const double m = start[c + 1] - start[c];
        pairs += 0.5 * m * (m - 1.0);
    }
    if (pairs > kPairBudget)
        throw Error("lines.intersections",
                    "this mesh needs " + std::to_string(std::llround(pairs / 1e6)) +
                        " million triangle pairs tested (long slivers, or many triangles around "
                        "one vertex), more than the " +
                        std::to_string(std::llround(kPairBudget / 1e6)) + " million facet allows");

    // Pairs per cell, in parallel over runs of cells; each run keeps its segments in order.
    constexpr std::size_t kCellsPerTask = 4096;
    const std::size_t tasks = (cellCount + kCellsPerTask - 1) / kCellsPerTask;
    std::vector<std::vector<Segment3>> found(tasks);
    tbb::parallel_for(std::size_t(0), tasks, [&](std::size_t task) {
        const std::size_t end = std::min(cellCount, (task + 1) * kCellsPerTask);
        for (std::size_t c = task * kCellsPerTask; c < end; ++c) {
            for (std::uint32_t i = start[c]; i < start[c + 1]; ++i) {
                const std::uint32_t s = members[i];
                for (std::uint32_t j = i + 1; j < start[c + 1]; ++j) {
                    const std::uint32_t t = members[j];
                    const Box overlap{glm::max(boxes[s].min, boxes[t].min),
                                      glm::min(boxes[s].max, boxes[t].max)};
                    if (glm::any(glm::greaterThan(overlap.min, overlap.max))) continue;
                    const glm::ivec3 home = cellOf(overlap.min);
                    if (cellIndex(home.x, home.y, home.z) != c) continue;  // tested elsewhere
                    glm::vec3 ps[3], pt[3];
                    for (int k = 0; k < 3; ++k) {
                        ps[k] = draw.eyePosition[draw.triangles[s][k]];
                        pt[k] = draw.eyePosition[draw.triangles[t][k]];
                    }
                    if (shareCorner(ps, pt)) continue;
                    const glm::dvec3 a[3] = {ps[0], ps[1], ps[2]}, b[3] = {pt[0], pt[1], pt[2]};
                    glm::dvec3 from, to;
                    if (intersect(a, b, from, to))
                        found[task].push_back({glm::vec3(from), glm::vec3(to), s, t});
                }
            }
        }
    });

    for (const auto& segments : found) {
        for (const Segment3& s : segments) {
            LineItem item;
            item.a = kPointEnd | std::uint32_t(out.points.size());
            out.points.push_back(draw.projection * glm::vec4(s.a, 1.0f));
            item.b = kPointEnd | std::uint32_t(out.points.size());
            out.points.push_back(draw.projection * glm::vec4(s.b, 1.0f));
            item.ownerBegin = std::uint32_t(out.owners.size());
            item.ownerCount = 2;
            item.knownHidden = false;
            out.owners.push_back(s.first);
            out.owners.push_back(s.second);
            out.items.push_back(item);
        }
    }
}

}  // namespace facet::lines
