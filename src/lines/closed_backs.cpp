#include "lines/closed_backs.hpp"

#include <atomic>

#include <tbb/parallel_for.h>

namespace facet::lines {

std::vector<std::uint8_t> closedPiecesSeenWhole(const Mesh& mesh, const MeshEdges& edges,
                                                const raster::DrawData& draw,
                                                std::uint32_t firstVertex) {
    std::vector<std::uint8_t> whole(edges.closedPiece);
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 16384), [&](const auto& range) {
            for (std::size_t f = range.begin(); f != range.end(); ++f) {
                std::atomic_ref<std::uint8_t> w(whole[edges.piece[f]]);
                if (!w.load(std::memory_order_relaxed)) continue;
                for (int k = 0; k < 3; ++k) {
                    const glm::vec4& c = draw.clip[firstVertex + mesh.triangles[f][k]];
                    if (!(c.z > -c.w && c.w > 0.0f)) w.store(0, std::memory_order_relaxed);
                }
            }
        });
    return whole;
}

void markHiddenBackFaces(const Mesh& mesh, const MeshEdges& edges,
                         const std::vector<std::uint8_t>& seenWhole, const TriangleViews& views,
                         const raster::DrawData& draw, std::uint32_t firstTriangle,
                         std::vector<std::uint8_t>& hidden) {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 16384), [&](const auto& range) {
            for (std::size_t f = range.begin(); f != range.end(); ++f) {
                const std::uint32_t t = firstTriangle + std::uint32_t(f);
                hidden[t] = seenWhole[edges.piece[f]] && !towardViewer(views, draw, t);
            }
        });
}

}  // namespace facet::lines
