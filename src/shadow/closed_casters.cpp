#include "shadow/closed_casters.hpp"

#include <algorithm>

#include <glm/matrix.hpp>
#include <glm/vector_relational.hpp>

namespace facet::shadow {

void ClosedCasters::update(const Scene& scene, const glm::mat4& view,
                           const raster::DrawData& draw) {
    closed_.clear();
    triangles_ = draw.triangles.size();
    for (std::size_t n = 0; n < scene.instances.size(); ++n) {
        const Instance& instance = scene.instances[n];
        if (instance.mesh->triangles.empty()) continue;
        const Shape& shape = shapes_.get(instance.mesh, [](const Mesh& mesh, Shape& s) {
            s.closure = closureOf(mesh);
            s.bounds = computeBounds(mesh);
        });
        const glm::mat4 modelView = view * instance.model;
        // Only an affine placement keeps a closed surface's inside where the box says.
        const bool affine = modelView[0][3] == 0.0f && modelView[1][3] == 0.0f &&
                            modelView[2][3] == 0.0f && modelView[3][3] == 1.0f;
        if (shape.closure == Closure::open || !affine) continue;
        Caster c;
        c.firstTriangle = draw.firstTriangle[n];
        c.triangleCount = std::uint32_t(instance.mesh->triangles.size());
        const bool mirrored = draw.mirrored[c.firstTriangle] != 0;
        c.closure =
            (shape.closure == Closure::outward) != mirrored ? Closure::outward : Closure::inward;
        c.eyeToModel = glm::inverse(modelView);
        c.bounds = shape.bounds;
        closed_.push_back(c);
    }
    shapes_.dropUnused();
}

void ClosedCasters::facesToDrop(glm::vec4 light, std::vector<std::uint8_t>& drops) const {
    drops.clear();
    for (const Caster& c : closed_) {
        if (light.w != 0.0f) {
            // A light inside the box, or near enough to it for rounding to matter, may be inside.
            const glm::vec4 p = c.eyeToModel * light;
            const glm::vec3 q = glm::vec3(p) / p.w;
            const glm::vec3 margin = 1e-3f * (c.bounds.max - c.bounds.min) + 1e-6f;
            if (glm::all(glm::greaterThan(q, c.bounds.min - margin)) &&
                glm::all(glm::lessThan(q, c.bounds.max + margin)))
                continue;
        }
        if (drops.empty()) drops.assign(triangles_, raster::kKeepFaces);
        std::fill_n(
            drops.begin() + c.firstTriangle, c.triangleCount,
            c.closure == Closure::outward ? raster::kDropBackFacing : raster::kDropFrontFacing);
    }
}

}  // namespace facet::shadow
