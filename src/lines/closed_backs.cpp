#include "lines/closed_backs.hpp"

#include <atomic>

#include <tbb/parallel_for.h>

#include "raster/draw_data.hpp"

namespace facet::lines {

void closedPiecesSeenWhole(const MeshEdges& edges, const TriangleViews& views,
                           const std::vector<std::uint8_t>& translucent,
                           std::uint32_t firstTriangle, std::vector<std::uint8_t>& whole) {
    whole.assign(edges.closedPiece.begin(), edges.closedPiece.end());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, edges.piece.size(), 16384),
                      [&](const auto& range) {
                          for (std::size_t f = range.begin(); f != range.end(); ++f) {
                              const std::size_t t = firstTriangle + f;
                              if ((views.flags[t] & TriangleViews::kBeforeNear) &&
                                  (translucent.empty() || !translucent[t]))
                                  continue;
                              // Idempotent stores of 0 from any thread.
                              std::atomic_ref<std::uint8_t>(whole[edges.piece[f]])
                                  .store(0, std::memory_order_relaxed);
                          }
                      });
}

void markUnseenBackFaces(const Mesh& mesh, const MeshEdges& edges,
                         const std::vector<std::uint8_t>& seenWhole, std::uint32_t firstTriangle,
                         TriangleViews& views, std::vector<std::uint8_t>* hidden) {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 16384), [&](const auto& range) {
            for (std::size_t f = range.begin(); f != range.end(); ++f) {
                const std::uint32_t t = firstTriangle + std::uint32_t(f);
                std::uint8_t& flags = views.flags[t];
                // The piece's outside faces the viewer where the face is toward the viewer,
                // unless the piece is wound inside out.
                const std::uint32_t piece = edges.piece[f];
                const bool outsideToward =
                    ((flags & TriangleViews::kTowardViewer) != 0) != (edges.insideOut[piece] != 0);
                const bool unseen = seenWhole[piece] && !outsideToward;
                if (unseen) flags |= TriangleViews::kUnseenBack;
                if (hidden) (*hidden)[t] = unseen ? raster::kDropTriangle : raster::kKeepFaces;
            }
        });
}

}  // namespace facet::lines
