#include "pipeline/hidden_back_faces.hpp"

#include <algorithm>
#include <cmath>

#include <glm/matrix.hpp>

#include "raster/clip.hpp"

namespace facet::pipeline {
namespace {

constexpr std::uint32_t kBeyondNear = 1;  // outcode bit 0 (raster/clip.hpp)

// Whether any of the instance's triangles is translucent (the blend pass draws those, and a
// face turned away shows through one).
bool anyTranslucent(const raster::DrawData& draw, std::uint32_t first, std::size_t count) {
    if (draw.translucent.empty()) return false;
    const auto begin = draw.translucent.begin() + first;
    return std::find(begin, begin + std::ptrdiff_t(count), std::uint8_t(1)) !=
           begin + std::ptrdiff_t(count);
}

// Whether a vertex of the instance lies beyond the near plane (or has no finite position).
bool cutByNearPlane(const raster::DrawData& draw, std::size_t n) {
    const std::size_t begin = draw.firstVertex[n];
    const std::size_t end =
        n + 1 < draw.firstVertex.size() ? draw.firstVertex[n + 1] : draw.outcode.size();
    std::uint32_t any = 0;
    for (std::size_t v = begin; v < end; ++v) any |= draw.outcode[v];
    return (any & (kBeyondNear | raster::kNoProjection)) != 0;
}

}  // namespace

void HiddenBackFaces::mark(const Scene& scene, const glm::mat4& view, raster::DrawData& draw) {
    // Two-sided lighting lights a face turned away by its other side: where GL gives a
    // silhouette's tie to it, its color is far from the face in front (95/255 on the parity
    // test's rock), so such faces are drawn as GL draws them.
    if (draw.twoSided) return;
    for (std::size_t n = 0; n < scene.instances.size(); ++n) {
        const Instance& instance = scene.instances[n];
        const std::size_t count = instance.mesh->triangles.size();
        if (count == 0) continue;
        const Closure closure = closures_.get(
            instance.mesh, [](const Mesh& mesh, Closure& c) { c = solidClosureOf(mesh); });
        if (closure == Closure::open) continue;
        // Only an affine placement that keeps a volume a volume keeps the inside inside.
        const glm::mat4 modelView = view * instance.model;
        const bool affine = modelView[0][3] == 0.0f && modelView[1][3] == 0.0f &&
                            modelView[2][3] == 0.0f && modelView[3][3] == 1.0f;
        const float det = glm::determinant(glm::mat3(modelView));
        if (!affine || !(std::abs(det) > 0.0f) || !std::isfinite(det)) continue;
        const std::uint32_t first = draw.firstTriangle[n];
        if (anyTranslucent(draw, first, count) || cutByNearPlane(draw, n)) continue;
        // On screen a mirroring placement winds the outside clockwise.
        const bool mirrored = draw.mirrored[first] != 0;
        const bool outward = (closure == Closure::outward) != mirrored;
        if (draw.dropFaces.empty())
            draw.dropFaces.assign(draw.triangles.size(), raster::kKeepFaces);
        std::fill_n(draw.dropFaces.begin() + first, count,
                    outward ? raster::kDropBackFacing : raster::kDropFrontFacing);
    }
    closures_.dropUnused();
}

}  // namespace facet::pipeline
