#include "lines/line_judge.hpp"

#include <memory>

#include <algorithm>
#include <cmath>

#include <glm/vec4.hpp>

#include "lines/owner_test.hpp"
#include "raster/clip.hpp"
#include "raster/viewport.hpp"

namespace facet::lines {
namespace {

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

inline constexpr std::uint32_t kNoRecord = UINT32_MAX;

// A line of the batch being judged, clipped and projected. Built in place, field by field (one
// built whole and copied in stalls on the partial stores), as are queries.
struct ProjectedLine : WindowLine {
    ProjectedLine() {}  // (nothing to clear)
    Line line;
    std::uint32_t firstPiece, pieceCount;      // its pieces' states; no pieces: drawn whole
    std::uint32_t firstStretch, stretchCount;  // a long line's stretches (its states unstored)
    bool visible;                              // (no pieces) whether it is drawn visible
};

// The pixel centers around a point: its own cell's and the 2×2 surrounding it.
struct Neighbours {
    std::uint32_t around[4];  // cells of the 2×2 centers
    std::uint32_t seenAt[4];  // the triangle each shows (kNoSurface: none)
    std::uint32_t own;        // p's own cell among the four
};

// A piece none of whose 2×2 centers shows one of its line's faces: it is asked of the surfaces
// seen there, by their setup records, once the records are on their way to the cache.
struct Query {
    Query() {}
    double px, py, z;
    std::uint32_t piece, line;  // its state's place, and its line's, in the batch
    std::uint32_t cell[4];      // centers whose records are asked (p's own where one shows none)
    std::uint32_t ownCells;     // bit k: cell[k] is p's own cell (stands for a clipped fan);
                                // kFirstOfLine: no piece of its line was queued before it
};
inline constexpr std::uint32_t kFirstOfLine = 1u << 4;

}  // namespace

// A thread's batch: a task is as small as a mesh, and growing these afresh for each of a CAD
// model's hundreds of parts cost more than judging them.
struct JudgeBatches::Batch {
    // Short lines' pieces waiting for the owner test, by lane (kPendingRoom each).
    struct Pending {
        std::vector<double> px, py;
        std::vector<std::uint32_t> first, second;  // the line's first two faces
        std::vector<std::uint32_t> line;           // the line, in the batch
        std::vector<std::int32_t> state;
        std::vector<std::int32_t> asked;  // the pieces the owner test leaves asked
    };
    Pending pending;
    std::vector<ProjectedLine> cuts;
    std::vector<std::int8_t> states;
    std::vector<Query> queries;
    std::vector<Stretch> stretches;  // long lines'
    std::vector<Stretch> pieces;     // the short line being emitted
};

JudgeBatches::JudgeBatches() = default;
JudgeBatches::~JudgeBatches() = default;

namespace {

// Lines are judged in batches, in three passes, so that the memory each one reads is asked for
// before it is needed: (1) clip and project each line and cut it into pieces; a short line's
// pieces wait in a block that the owner test settles many at once (owner_test.hpp: the pieces
// its own faces show, reading the item buffer), the rest are queued and their centers' record
// names asked for; a long line's pieces are judged at once; (2) answer the queue, asking a few
// queries ahead for the records themselves; (3) merge each line's piece states into runs, in
// line order.
class LineJudge {
  public:
    LineJudge(const JudgeContext& c, std::vector<Run>& out, JudgeBatches::Batch& batch)
        : draw_(c.draw),
          lines_(c.lines),
          ids_(c.ids),
          width_(c.width),
          height_(c.height),
          guardX_(c.guardX),
          guardY_(c.guardY),
          keepHidden_(c.keepHidden),
          out_(out),
          batch_(batch) {}

    // Makes a batch's room: for a batch and a long line more, at once (grown as tasks come, a
    // batch would allocate again in whichever later frame first hands its thread a larger one).
    static void makeRoom(JudgeBatches::Batch& b) {
        JudgeBatches::Batch::Pending& p = b.pending;
        p.px.resize(kPendingRoom), p.py.resize(kPendingRoom);
        p.first.resize(kPendingRoom), p.second.resize(kPendingRoom);
        p.line.resize(kPendingRoom), p.state.resize(kPendingRoom);
        p.asked.resize(kPendingRoom);
        b.cuts.reserve(kBatchPieces);
        b.states.reserve(kBatchRoom), b.queries.reserve(kBatchRoom);
        b.stretches.reserve(kBatchRoom), b.pieces.reserve(kBatchRoom);
    }

    // The line from end a to end b, lying on triangles ownerBase + owners[k].
    void add(std::uint32_t a, std::uint32_t b, const std::uint32_t* owners,
             std::uint32_t ownerCount, std::uint32_t ownerBase, bool knownHidden) {
        if (knownHidden && !keepHidden_) return;
        ProjectedLine& cut = cuts_.emplace_back();
        cut.line.a = a, cut.line.b = b, cut.line.owners = owners;
        cut.line.ownerCount = ownerCount, cut.line.ownerBase = ownerBase;
        cut.line.knownHidden = knownHidden;
        if (!project(cut)) {
            cuts_.pop_back();
            return;
        }
        cut.firstPiece = std::uint32_t(states_.size());
        cut.pieceCount = 0;
        cut.firstStretch = std::uint32_t(stretches_.size());
        cut.stretchCount = 0;
        cut.visible = !knownHidden;
        if (ids_ && !knownHidden) settleOwnPieces(cut);
        if (states_.size() >= kBatchPieces) flush();
    }

    void flush() {
        settlePending();
        if (!queries_.empty()) answerQueries();  // (none without an item buffer)
        for (const ProjectedLine& cut : cuts_) emitRuns(cut);
        cuts_.clear(), states_.clear(), queries_.clear(), stretches_.clear();
    }

  private:
    static constexpr std::size_t kBatchPieces = 4096;
    static constexpr std::size_t kBatchRoom = 4 * kBatchPieces;
    static constexpr std::size_t kRecordsAhead = 8;  // queries
    static constexpr int kQueuedUpTo = 8;            // pieces
    static constexpr std::size_t kPendingPieces = 512;
    static constexpr std::size_t kPendingRoom = kPendingPieces + kQueuedUpTo + kOwnerTestPadding;
    // Most lines of a dense mesh are a piece or two: their step without a division (the same
    // value), which everything after waits on.
    static constexpr double kSteps[] = {1.0,     1.0,     1.0 / 2, 1.0 / 3, 1.0 / 4,
                                        1.0 / 5, 1.0 / 6, 1.0 / 7, 1.0 / 8};

    // The line's ends in the window, clipped. False when nothing of it is left.
    bool project(ProjectedLine& cut) const {
        const Line& item = cut.line;
        cut.keyA = cut.keyB = kUniqueEnd;
        if (!((item.a | item.b) & kPointEnd) &&
            (draw_.outcode[item.a] | draw_.outcode[item.b]) == 0) {
            // Both ends in the viewport: their window positions are known, nothing is cut off.
            const raster::WindowVertex &wa = draw_.window[item.a], &wb = draw_.window[item.b];
            cut.p0 = {wa.fx, wa.fy, wa.z}, cut.p1 = {wb.fx, wb.fy, wb.z};
            cut.keyA = item.a, cut.keyB = item.b;
        } else {
            const glm::dvec4 ca(lines_.clipOf(draw_, item.a)), cb(lines_.clipOf(draw_, item.b));
            double t0, t1;
            if (!raster::clipSegment(ca, cb, guardX_, guardY_, t0, t1)) return false;
            cut.p0 = raster::windowPointOf(ca + t0 * (cb - ca), width_, height_);
            cut.p1 = raster::windowPointOf(ca + t1 * (cb - ca), width_, height_);
            if (t0 == 0.0 && !(item.a & kPointEnd)) cut.keyA = item.a;
            if (t1 == 1.0 && !(item.b & kPointEnd)) cut.keyB = item.b;
            // An end at the eye itself.
            if (!std::isfinite(cut.p0.x + cut.p0.y + cut.p1.x + cut.p1.y)) return false;
        }
        return true;
    }

    // Pieces of equal length, at most a pixel along the major axis (√2 px), each judged at its
    // midpoint. A short line's (most of a dense mesh) wait for the owner test; a long line's
    // lie side by side and read the same surfaces, so they are judged at once, while those
    // are at hand.
    void settleOwnPieces(ProjectedLine& cut) {
        const Owners owners(cut.line);
        const double dx = cut.p1.x - cut.p0.x, dy = cut.p1.y - cut.p0.y;
        const int count = std::max(1, int(std::ceil(std::max(std::abs(dx), std::abs(dy)))));
        cut.pieceCount = std::uint32_t(count);
        if (count > kQueuedUpTo) {
            judgeLongLine(cut, owners, count);
            return;
        }
        // The pieces wait for the owner test of many at once (settlePending), 8 lanes a line
        // whatever its count: no loop of a length the branch predictor cannot foresee.
        const std::size_t at = pendingCount_;
        // (pointOf's arithmetic, on copies: the stores into the block could alias `cut`, whose
        // ends would be read again for every lane)
        const double x0 = cut.p0.x, y0 = cut.p0.y, step = kSteps[count];
        for (int i = 0; i < kQueuedUpTo; ++i) {
            const double t = (i + 0.5) * step;
            pending_.px[at + i] = x0 + t * dx, pending_.py[at + i] = y0 + t * dy;
            pending_.first[at + i] = owners.first, pending_.second[at + i] = owners.second;
            pending_.line[at + i] = std::uint32_t(cuts_.size() - 1);
        }
        pendingCount_ += std::size_t(count);
        states_.resize(states_.size() + std::size_t(count));  // (set by settlePending)
        if (pendingCount_ >= kPendingPieces) settlePending();
    }

    // The pending pieces' owner test, then, for those it leaves asked, the one-by-one test
    // (other owners of a line on many faces) and their queries, each line's first query's
    // record names asked for.
    void settlePending() {
        if (pendingCount_ == 0) return;
        const std::size_t askedCount =
            testOwners(pending_.px.data(), pending_.py.data(), pending_.first.data(),
                       pending_.second.data(), pendingCount_, ids_->triangle.data(), width_,
                       height_, pending_.state.data(), pending_.asked.data());
        // The pending pieces are the batch's last states, in order.
        std::int8_t* const states = states_.data() + (states_.size() - pendingCount_);
        for (std::size_t j = 0; j < pendingCount_; ++j) states[j] = std::int8_t(pending_.state[j]);
        std::uint32_t lastLine = UINT32_MAX;
        for (std::size_t k = 0; k < askedCount; ++k) {
            const std::size_t j = std::size_t(pending_.asked[k]);
            const std::uint32_t line = pending_.line[j];
            const ProjectedLine& cut = cuts_[line];
            const std::uint32_t piece = std::uint32_t(&states[j] - states_.data());
            const raster::WindowPoint p =
                pointOf(cut, (piece - cut.firstPiece + 0.5) * kSteps[cut.pieceCount]);
            Query& q = queries_.emplace_back();
            q.px = p.x, q.py = p.y, q.z = p.z;
            states[j] = ownState(Owners(cut.line), q);
            if (states[j] != kAsked) {
                queries_.pop_back();
                continue;
            }
            q.piece = piece, q.line = line;
            // Only a line's first query is fetched for ahead: the surface that hides it mostly
            // hides the line's next pieces too, and is at hand by then (behind a wall,
            // fetching every query's four records cost more than it saved).
            if (line != lastLine) {
                q.ownCells |= kFirstOfLine;
                for (std::uint32_t cell : q.cell) __builtin_prefetch(&ids_->record[cell]);
                lastLine = line;
            }
        }
        pendingCount_ = 0;
    }

    // A long line's pieces judged one after another, their states kept in registers and
    // stored as the line's stretches (lines behind a wall are thousands of pieces).
    void judgeLongLine(ProjectedLine& cut, const Owners& owners, int count) {
        const double step = 1.0 / count;
        std::uint32_t lastHider = kNoRecord;
        auto stateOf = [&](int i) {
            const raster::WindowPoint p = pointOf(cut, (i + 0.5) * step);
            return judgeNow(owners, p.x, p.y, p.z, lastHider);
        };
        int state = stateOf(0);
        for (int i = 1; i < count; ++i) {
            const int next = stateOf(i);
            if (next == state) continue;
            stretches_.emplace_back(i * step, state);
            state = next;
        }
        stretches_.emplace_back(1.0, state);
        cut.stretchCount = std::uint32_t(stretches_.size() - cut.firstStretch);
    }

    // False outside the image (no surface known there).
    bool neighbours(double px, double py, Neighbours& n) const {
        const int width = width_, height = height_;
        // Cells from one conversion each: points lie within the clipping guard band, well above
        // −kShift, where truncation is the floor.
        constexpr int kShift = 1 << 16;
        const int cx = int(px + kShift) - kShift, cy = int(py + kShift) - kShift;
        if (cx < 0 || cy < 0 || cx >= width || cy >= height) return false;
        const int x0 = std::max(0, int(px + (kShift - 0.5)) - kShift);
        const int y0 = std::max(0, int(py + (kShift - 0.5)) - kShift);
        const int x1 = std::min(width - 1, x0 + 1), y1 = std::min(height - 1, y0 + 1);
        const std::uint32_t* triangles = ids_->triangle.data();
        n.around[0] = std::uint32_t(y0 * width + x0), n.around[1] = std::uint32_t(y0 * width + x1);
        n.around[2] = std::uint32_t(y1 * width + x0), n.around[3] = std::uint32_t(y1 * width + x1);
        for (int k = 0; k < 4; ++k) n.seenAt[k] = triangles[n.around[k]];
        n.own = (cx - x0) + 2 * (cy - y0);
        return true;
    }

    // Whether p's own cell shows no surface or one of the 2×2 centers shows one of the line's
    // faces, all asked together, without a branch per center: most pieces end here.
    bool ownerNear(const Owners& owners, const Neighbours& n) const {
        // (p's own center read again, not picked from seenAt: that stalls on its stores)
        bool near = ids_->triangle[n.around[n.own]] == raster::SurfaceIds::kNoSurface;
        for (std::uint32_t t : n.seenAt) near |= (t == owners.first) | (t == owners.second);
        if (near) return true;
        if (owners.many())
            for (std::uint32_t t : n.seenAt)
                if (owners.has(t)) return true;
        return false;
    }

    // kOutside, kVisible by the line's own faces, else kAsked with q's cells filled: a center
    // showing no surface is asked as the own cell (which changes nothing).
    std::int8_t ownState(const Owners& owners, Query& q) const {
        Neighbours n;
        if (!neighbours(q.px, q.py, n)) return kOutside;
        if (ownerNear(owners, n)) return kVisible;
        q.ownCells = 0;
        for (std::size_t k = 0; k < 4; ++k) {
            q.cell[k] =
                n.seenAt[k] == raster::SurfaceIds::kNoSurface ? n.around[n.own] : n.around[k];
            q.ownCells |= std::uint32_t(q.cell[k] == n.around[n.own]) << k;
        }
        return kAsked;
    }

    // A long line's piece: its own faces, then the surfaces seen around it, as ownState and
    // answer ask them, but without a Query in memory between the two (through one, the engine's
    // hidden-line frame took 48.5 ms instead of 47.4).
    std::int8_t judgeNow(const Owners& owners, double px, double py, double z,
                         std::uint32_t& lastHider) const {
        Neighbours n;
        if (!neighbours(px, py, n)) return kOutside;
        if (ownerNear(owners, n)) return kVisible;
        if (lastHider != kNoRecord && ids_->hidesPoint(lastHider, px, py, z, false)) return kHidden;
        std::uint32_t hider = kNoRecord;
        for (std::size_t k = 4; k-- > 0;) {
            const std::uint32_t cell =
                n.seenAt[k] == raster::SurfaceIds::kNoSurface ? n.around[n.own] : n.around[k];
            hider = hiderAt(cell, px, py, z, cell == n.around[n.own], hider);
        }
        if (hider == kNoRecord) return kVisible;
        lastHider = hider;
        return kHidden;
    }

    // The record drawn at `cell` if it hides p, else `hider`. Without a branch: four are asked
    // alike.
    std::uint32_t hiderAt(std::uint32_t cell, double px, double py, double z, bool ownCell,
                          std::uint32_t hider) const {
        const std::uint32_t record = ids_->record[cell];
        return ids_->hidesPoint(record, px, py, z, ownCell) ? record : hider;
    }

    // No face of the line's own near p: hidden iff a surface seen there is nearer at p and
    // holds it, as the setup record that drew it there tells. Along a line behind a wall the
    // surface that hid the last piece mostly hides this one: asked first (any surface that is
    // nearer and holds p hides it, seen at these centers or not).
    std::int8_t answer(const Query& q, std::uint32_t& lastHider) const {
        if (lastHider != kNoRecord && ids_->hidesPoint(lastHider, q.px, q.py, q.z, false))
            return kHidden;
        std::uint32_t hider = kNoRecord;
        for (std::size_t k = 4; k-- > 0;)
            hider = hiderAt(q.cell[k], q.px, q.py, q.z, (q.ownCells >> k) & 1, hider);
        if (hider == kNoRecord) return kVisible;
        lastHider = hider;
        return kHidden;
    }

    // The queued queries of short lines, each line's first fetched for a few queries ahead.
    void answerQueries() {
        const raster::SurfaceIds& ids = *ids_;
        std::uint32_t lastHider = kNoRecord, lastLine = UINT32_MAX;
        for (std::size_t n = 0; n < queries_.size(); ++n) {
            if (n + kRecordsAhead < queries_.size() &&
                (queries_[n + kRecordsAhead].ownCells & kFirstOfLine))
                for (std::uint32_t cell : queries_[n + kRecordsAhead].cell)
                    ids.prefetchRecord(ids.record[cell]);
            const Query& q = queries_[n];
            if (q.line != lastLine) lastHider = kNoRecord, lastLine = q.line;
            states_[q.piece] = answer(q, lastHider);
        }
    }

    // The line's runs: its pieces' or stretches' states, merged.
    void emitRuns(const ProjectedLine& cut) {
        if (cut.pieceCount == 0)
            addRun(out_, cut.p0, cut.p1, cut.keyA, cut.keyB, cut.visible);
        else if (cut.stretchCount == 0)
            addPieceRuns(cut, &states_[cut.firstPiece], cut.pieceCount, keepHidden_, pieces_, out_);
        else
            addStretchRuns(cut, &stretches_[cut.firstStretch], cut.stretchCount, keepHidden_, out_);
    }

    const raster::DrawData& draw_;
    const LineItems& lines_;
    const raster::SurfaceIds* ids_;
    int width_, height_;
    double guardX_, guardY_;
    bool keepHidden_;
    std::vector<Run>& out_;
    JudgeBatches::Batch& batch_;
    JudgeBatches::Batch::Pending& pending_ = batch_.pending;
    std::vector<ProjectedLine>& cuts_ = batch_.cuts;
    std::size_t pendingCount_ = 0;  // pieces pending
    std::vector<std::int8_t>& states_ = batch_.states;
    std::vector<Query>& queries_ = batch_.queries;
    std::vector<Stretch>& stretches_ = batch_.stretches;
    std::vector<Stretch>& pieces_ = batch_.pieces;
};

}  // namespace

void JudgeBatches::makeFor(std::size_t threads) {
    while (batches_.size() < threads) {
        batches_.push_back(std::make_unique<Batch>());
        LineJudge::makeRoom(*batches_.back());
    }
}

void judgeLines(const JudgeContext& context, const LineTask& task, std::vector<Run>& out,
                JudgeBatches::Batch& batch) {
    const raster::DrawData& draw = context.draw;
    LineJudge judge(context, out, batch);
    for (std::size_t i = task.begin; i < task.end; ++i) {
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
            judge.add(task.mesh->firstVertex + e.v0, task.mesh->firstVertex + e.v1,
                      &edges.faces[e.firstFace], e.faceCount, task.mesh->firstTriangle,
                      choice == kKnownHidden);
        } else {
            const LineItem& item = context.lines.items[i];
            judge.add(item.a, item.b, &context.lines.owners[item.ownerBegin], item.ownerCount, 0,
                      item.knownHidden);
        }
    }
    judge.flush();
}

}  // namespace facet::lines
