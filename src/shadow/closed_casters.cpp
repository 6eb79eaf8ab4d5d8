#include "shadow/closed_casters.hpp"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <glm/geometric.hpp>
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
            s.faceNormals.clear();
            if (s.closure == Closure::open) return;
            s.faceNormals.resize(mesh.triangles.size());
            tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 16384),
                              [&](const auto& range) {
                                  for (std::size_t t = range.begin(); t != range.end(); ++t) {
                                      const glm::uvec3 v = mesh.triangles[t];
                                      const glm::vec3 a = mesh.positions[v.x];
                                      s.faceNormals[t] = glm::cross(mesh.positions[v.y] - a,
                                                                    mesh.positions[v.z] - a);
                                  }
                              });
        });
        const glm::mat4 modelView = view * instance.model;
        // Only an affine placement that keeps a volume a volume keeps a closed surface's inside
        // where its box says (one that flattens it leaves a sheet, both of whose sides cast).
        const bool affine = modelView[0][3] == 0.0f && modelView[1][3] == 0.0f &&
                            modelView[2][3] == 0.0f && modelView[3][3] == 1.0f;
        const float det = glm::determinant(glm::mat3(modelView));
        if (shape.closure == Closure::open || !affine || !(std::abs(det) > 0.0f) ||
            !std::isfinite(det))
            continue;
        Caster c;
        c.firstTriangle = draw.firstTriangle[n];
        c.triangleCount = std::uint32_t(instance.mesh->triangles.size());
        const bool mirrored = draw.mirrored[c.firstTriangle] != 0;
        c.closure =
            (shape.closure == Closure::outward) != mirrored ? Closure::outward : Closure::inward;
        c.eyeToModel = glm::inverse(modelView);
        c.shape = &shape;
        closed_.push_back(c);
    }
    shapes_.dropUnused();
}

void ClosedCasters::facesToDrop(glm::vec4 light, std::vector<std::uint8_t>& drops) const {
    drops.clear();
    for (const Caster& c : closed_) {
        const Bounds& box = c.shape->bounds;
        if (light.w != 0.0f) {
            // A light inside the box, or near enough to it for rounding to matter, may be inside.
            const glm::vec4 p = c.eyeToModel * light;
            const glm::vec3 q = glm::vec3(p) / p.w;
            const glm::vec3 margin = 1e-3f * (box.max - box.min) + 1e-6f;
            if (glm::all(glm::greaterThan(q, box.min - margin)) &&
                glm::all(glm::lessThan(q, box.max + margin)))
                continue;
        }
        if (drops.empty()) drops.assign(triangles_, raster::kKeepFaces);
        if (light.w != 0.0f) {
            std::fill_n(
                drops.begin() + c.firstTriangle, c.triangleCount,
                c.closure == Closure::outward ? raster::kDropBackFacing : raster::kDropFrontFacing);
            continue;
        }
        // The direction in model space: a face is turned toward the light when its outward
        // normal has a positive part along it. (A mirroring placement turns both the normal's
        // image and the closure, so the mesh's own are compared.)
        const glm::vec3 toLight = glm::vec3(c.eyeToModel * light);
        const bool outward = c.shape->closure == Closure::outward;
        const glm::vec3* normals = c.shape->faceNormals.data();
        std::uint8_t* out = drops.data() + c.firstTriangle;
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, c.triangleCount, 65536), [&](const auto& range) {
                for (std::size_t t = range.begin(); t != range.end(); ++t) {
                    const float along = glm::dot(normals[t], toLight);
                    out[t] = (outward ? along > 0.0f : along < 0.0f) ? raster::kKeepFaces
                                                                     : raster::kDropTriangle;
                }
            });
    }
}

}  // namespace facet::shadow
