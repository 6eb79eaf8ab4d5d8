#include "pipeline/surface_buffers.hpp"

#include <algorithm>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace facet::pipeline {
namespace {

// What each instance's pixels need: its place among the frame's triangles, and its matrices.
struct InstanceFrame {
    const Mesh* mesh = nullptr;
    std::uint32_t firstTriangle = 0;
    glm::dmat4 modelView{1.0};
    glm::dmat3 normalToWorld{1.0};  // inverse transpose of the model matrix's 3×3
};

glm::dvec3 eyePoint(const InstanceFrame& instance, std::uint32_t vertex) {
    const glm::dvec4 p =
        instance.modelView * glm::dvec4(glm::dvec3(instance.mesh->positions[vertex]), 1.0);
    return glm::dvec3(p) / p.w;
}

glm::dvec3 normalizedOrZero(const glm::dvec3& v) {
    const double length = glm::length(v);
    return length > 0.0 ? v / length : glm::dvec3(0.0);
}

}  // namespace

void fillSurfaceBuffers(const Scene& scene, const raster::DrawData& draw,
                        const raster::SurfaceIds& ids, const RenderOptions& options, Frame& frame) {
    const SurfaceBuffers& asked = options.buffers;
    const std::size_t pixels = std::size_t(frame.width) * frame.height;
    frame.eyeDepth.resize(asked.eyeDepth ? pixels : 0);
    frame.normals.resize(asked.normals ? pixels * 3 : 0);
    frame.instanceId.resize(asked.ids ? pixels : 0);
    frame.triangleId.resize(asked.ids ? pixels : 0);
    if (!asked.any()) return;

    const glm::dmat4 view(scene.camera.viewMatrix());
    std::vector<InstanceFrame> instances(scene.instances.size());
    for (std::size_t n = 0; n < instances.size(); ++n) {
        const Instance& instance = scene.instances[n];
        const glm::dmat4 model(instance.model);
        instances[n].mesh = instance.mesh.get();
        instances[n].firstTriangle = draw.firstTriangle[n];
        instances[n].modelView = view * model;
        instances[n].normalToWorld = glm::transpose(glm::inverse(glm::dmat3(model)));
    }
    // The whole image's projection: a band's pixel centers are the image's.
    const glm::dmat4 unproject = glm::inverse(
        glm::dmat4(scene.camera.projectionMatrix(float(options.width) / float(options.height))));
    const bool smooth = options.shading == Shading::gouraud || options.shading == Shading::phong;

    tbb::parallel_for(
        tbb::blocked_range<int>(0, frame.height), [&](const tbb::blocked_range<int>& rows) {
            for (int y = rows.begin(); y < rows.end(); ++y) {
                const double ndcY = 1.0 - 2.0 * (frame.firstRow + y + 0.5) / options.height;
                for (int x = 0; x < frame.width; ++x) {
                    const std::size_t i = std::size_t(y) * frame.width + x;
                    const std::uint32_t t = ids.triangle[i];
                    if (t == raster::SurfaceIds::kNoSurface) {
                        if (asked.eyeDepth) frame.eyeDepth[i] = 0.0f;
                        if (asked.normals) std::fill_n(&frame.normals[i * 3], 3, 0.0f);
                        if (asked.ids) frame.instanceId[i] = frame.triangleId[i] = -1;
                        continue;
                    }
                    // The instance: the last whose first triangle is t or before.
                    const auto after =
                        std::upper_bound(draw.firstTriangle.begin(), draw.firstTriangle.end(), t);
                    const std::size_t n = std::size_t(after - draw.firstTriangle.begin()) - 1;
                    const InstanceFrame& instance = instances[n];
                    const std::uint32_t triangle = t - instance.firstTriangle;
                    if (asked.ids) {
                        frame.instanceId[i] = std::int32_t(n);
                        frame.triangleId[i] = std::int32_t(triangle);
                    }
                    if (!asked.eyeDepth && !asked.normals) continue;

                    // The ray through the pixel center, from the near plane to the far one.
                    const double ndcX = 2.0 * (x + 0.5) / options.width - 1.0;
                    const glm::dvec4 nearPoint = unproject * glm::dvec4(ndcX, ndcY, -1.0, 1.0);
                    const glm::dvec4 farPoint = unproject * glm::dvec4(ndcX, ndcY, 1.0, 1.0);
                    const glm::dvec3 origin = glm::dvec3(nearPoint) / nearPoint.w;
                    const glm::dvec3 direction = glm::dvec3(farPoint) / farPoint.w - origin;
                    // Where it meets the triangle's plane (Möller and Trumbore's solve, either side
                    // facing): the point's barycentric weights (1 − u − v, u, v).
                    const glm::uvec3 corners = instance.mesh->triangles[triangle];
                    const glm::dvec3 a = eyePoint(instance, corners[0]);
                    const glm::dvec3 ab = eyePoint(instance, corners[1]) - a;
                    const glm::dvec3 ac = eyePoint(instance, corners[2]) - a;
                    const glm::dvec3 p = glm::cross(direction, ac);
                    const double determinant = glm::dot(ab, p);
                    // Seen edge-on, the plane holds the ray: the nearest corner's depth, and the
                    // weights of the middle.
                    double u = 1.0 / 3.0, v = 1.0 / 3.0;
                    double depth = -std::max({a.z, a.z + ab.z, a.z + ac.z});
                    if (determinant != 0.0) {
                        const glm::dvec3 s = origin - a;
                        const glm::dvec3 q = glm::cross(s, ab);
                        u = glm::dot(s, p) / determinant;
                        v = glm::dot(direction, q) / determinant;
                        depth = -(origin.z + glm::dot(ac, q) / determinant * direction.z);
                    }
                    if (asked.eyeDepth) frame.eyeDepth[i] = float(depth);
                    if (asked.normals) {
                        const Mesh& mesh = *instance.mesh;
                        glm::dvec3 normal;
                        if (smooth && mesh.normals.size() == mesh.positions.size()) {
                            normal = (1.0 - u - v) * glm::dvec3(mesh.normals[corners[0]]) +
                                     u * glm::dvec3(mesh.normals[corners[1]]) +
                                     v * glm::dvec3(mesh.normals[corners[2]]);
                        } else {
                            const glm::dvec3 p0(mesh.positions[corners[0]]);
                            normal = glm::cross(glm::dvec3(mesh.positions[corners[1]]) - p0,
                                                glm::dvec3(mesh.positions[corners[2]]) - p0);
                        }
                        const glm::dvec3 world = normalizedOrZero(instance.normalToWorld * normal);
                        for (int k = 0; k < 3; ++k) frame.normals[i * 3 + k] = float(world[k]);
                    }
                }
            }
        });
}

}  // namespace facet::pipeline
