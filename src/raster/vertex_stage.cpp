#include "raster/vertex_stage.hpp"

#include <tbb/parallel_for.h>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <facet/error.hpp>

namespace facet::raster {
namespace {

constexpr std::size_t kVertexGrain = 4096;

glm::vec3 normalizedOrZero(glm::vec3 v) {
    const float len = glm::length(v);
    return len > 0.0f ? v / len : glm::vec3(0.0f);
}

}  // namespace

void runVertexStage(const Scene& scene, const RenderOptions& options, DrawData& draw) {
    const float aspect = float(options.width) / float(options.height);
    const glm::mat4 view = scene.camera.viewMatrix();
    const glm::mat4 projection = scene.camera.projectionMatrix(aspect);
    const bool gouraud = options.mode == ShadeMode::gouraud;

    draw.options = options;
    draw.twoSided = scene.lightModel.twoSided;
    draw.lighting = shade::makeLighting(scene.lights, scene.lightModel, view);
    draw.materials.clear();
    draw.triangles.clear();
    draw.materialOf.clear();
    draw.mirrored.clear();

    std::size_t vertexCount = 0;
    for (const Instance& instance : scene.instances) vertexCount += instance.mesh->positions.size();
    draw.clip.resize(vertexCount);
    draw.eyePosition.resize(vertexCount);
    draw.eyeNormal.resize(vertexCount);
    draw.frontColor.resize(gouraud ? vertexCount : 0);
    draw.backColor.resize(gouraud && draw.twoSided ? vertexCount : 0);

    std::size_t firstVertex = 0;
    std::vector<std::uint32_t> vertexMaterial;
    for (const Instance& instance : scene.instances) {
        if (!instance.mesh) throw Error("scene", "an instance has no mesh");
        const Mesh& mesh = *instance.mesh;
        validateMesh(mesh);
        const glm::mat4 modelView = view * instance.model;
        const glm::mat4 mvp = projection * modelView;
        const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(modelView)));
        const std::uint8_t mirrored = glm::determinant(glm::mat3(modelView)) < 0.0f ? 1 : 0;

        // This instance's materials, appended to the frame's list.
        const std::uint32_t firstMaterial = std::uint32_t(draw.materials.size());
        if (instance.material) {
            draw.materials.push_back(shade::makeSurfaceMaterial(*instance.material, draw.lighting));
        } else if (mesh.materials.empty()) {
            draw.materials.push_back(shade::makeSurfaceMaterial(Material{}, draw.lighting));
        } else {
            for (const Material& m : mesh.materials)
                draw.materials.push_back(shade::makeSurfaceMaterial(m, draw.lighting));
        }
        // No per-triangle materials: every triangle has the first (or only) one.
        const bool oneMaterial = instance.material || mesh.triangleMaterials.empty();
        auto materialOfTriangle = [&](std::size_t t) {
            return oneMaterial ? firstMaterial : firstMaterial + mesh.triangleMaterials[t];
        };

        for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
            draw.triangles.push_back(mesh.triangles[t] + glm::uvec3(std::uint32_t(firstVertex)));
            draw.materialOf.push_back(materialOfTriangle(t));
            draw.mirrored.push_back(mirrored);
        }
        // A vertex takes the material of the triangles that use it (prepareNormals splits
        // vertices shared across materials, so there is one).
        if (gouraud) {
            vertexMaterial.assign(mesh.positions.size(), firstMaterial);
            for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
                for (int k = 0; k < 3; ++k)
                    vertexMaterial[mesh.triangles[t][k]] = materialOfTriangle(t);
        }

        const bool haveNormals = mesh.normals.size() == mesh.positions.size();
        if (!haveNormals && options.mode != ShadeMode::flat && !mesh.triangles.empty())
            throw Error("mesh",
                        "has no normals for smooth shading (facet::prepareNormals computes them)");
        tbb::parallel_for(
            tbb::blocked_range<std::size_t>(0, mesh.positions.size(), kVertexGrain),
            [&](const tbb::blocked_range<std::size_t>& range) {
                for (std::size_t i = range.begin(); i != range.end(); ++i) {
                    const std::size_t out = firstVertex + i;
                    const glm::vec4 p(mesh.positions[i], 1.0f);
                    draw.clip[out] = mvp * p;
                    const glm::vec4 eye = modelView * p;
                    draw.eyePosition[out] = glm::vec3(eye) / eye.w;
                    draw.eyeNormal[out] = haveNormals
                                              ? normalizedOrZero(normalMatrix * mesh.normals[i])
                                              : glm::vec3(0);
                    if (!gouraud) continue;
                    const shade::SurfaceMaterial& m = draw.materials[vertexMaterial[i]];
                    draw.frontColor[out] = shade::evaluateLighting(
                        draw.lighting, m, draw.eyePosition[out], draw.eyeNormal[out]);
                    if (draw.twoSided)
                        draw.backColor[out] = shade::evaluateLighting(
                            draw.lighting, m, draw.eyePosition[out], -draw.eyeNormal[out]);
                }
            });
        firstVertex += mesh.positions.size();
    }
}

}  // namespace facet::raster
