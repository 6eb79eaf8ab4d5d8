#include "reference_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

#include <assimp/cimport.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <glm/geometric.hpp>

namespace facet::testing {
namespace {

glm::vec4 colorOr(const aiMaterial& m, const char* key, unsigned type, unsigned index,
                  glm::vec4 fallback) {
    aiColor4D c;
    if (aiGetMaterialColor(&m, key, type, index, &c) != AI_SUCCESS) return fallback;
    return {c.r, c.g, c.b, 1.0f};
}

Material glMaterialOf(const aiMaterial& in) {
    Material m;  // GL's defaults where the file says nothing
    m.ambient = colorOr(in, AI_MATKEY_COLOR_AMBIENT, m.ambient);
    m.diffuse = colorOr(in, AI_MATKEY_COLOR_DIFFUSE, m.diffuse);
    m.specular = colorOr(in, AI_MATKEY_COLOR_SPECULAR, m.specular);
    m.emission = colorOr(in, AI_MATKEY_COLOR_EMISSIVE, m.emission);
    ai_real value = 0;
    unsigned count = 1;
    if (aiGetMaterialFloatArray(&in, AI_MATKEY_SHININESS, &value, &count) == AI_SUCCESS)
        m.shininess = std::min(std::max(float(value), 0.0f), 128.0f);
    // As the README documents: a file's specular color without a shininess above 0 is no
    // highlight (GL's (N·H)^0 = 1 would light every pixel facing a light with all of it).
    if (!(m.shininess > 0.0f)) m.specular = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    count = 1;
    if (aiGetMaterialFloatArray(&in, AI_MATKEY_OPACITY, &value, &count) == AI_SUCCESS)
        m.diffuse.a = std::min(std::max(float(value), 0.0f), 1.0f);
    return m;
}

bool isStl(const std::string& path) {
    std::string ext = path.substr(path.find_last_of('.') + 1);
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    return ext == "stl";
}

}  // namespace

std::shared_ptr<const Mesh> loadReferenceMesh(const std::string& path) {
    const aiScene* scene =
        aiImportFile(path.c_str(), aiProcess_Triangulate | aiProcess_PreTransformVertices |
                                       aiProcess_SortByPType);
    if (!scene) throw std::runtime_error(path + ": the reference cannot read it");
    auto mesh = std::make_shared<Mesh>();
    bool named = false;  // a material of the file's own, not the one Assimp makes up
    for (unsigned i = 0; i < scene->mNumMaterials; ++i) {
        aiString name;
        aiGetMaterialString(scene->mMaterials[i], AI_MATKEY_NAME, &name);
        named |= std::string(name.C_Str()) != AI_DEFAULT_MATERIAL_NAME;
    }
    if (named)
        for (unsigned i = 0; i < scene->mNumMaterials; ++i)
            mesh->materials.push_back(glMaterialOf(*scene->mMaterials[i]));
    else
        mesh->materials = {Material{}};
    bool fileNormals = !isStl(path), fileColors = true;
    for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
        const aiMesh& part = *scene->mMeshes[i];
        if (!(part.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        fileNormals &= part.mNormals != nullptr;
        fileColors &= part.mColors[0] != nullptr;
        const std::uint32_t base = std::uint32_t(mesh->positions.size());
        for (unsigned v = 0; v < part.mNumVertices; ++v) {
            mesh->positions.push_back(
                {part.mVertices[v].x, part.mVertices[v].y, part.mVertices[v].z});
            if (part.mNormals)
                mesh->normals.push_back(
                    {part.mNormals[v].x, part.mNormals[v].y, part.mNormals[v].z});
            if (part.mColors[0]) {
                const aiColor4D& c = part.mColors[0][v];
                mesh->colors.push_back({c.r, c.g, c.b, c.a});
            }
        }
        for (unsigned f = 0; f < part.mNumFaces; ++f) {
            const aiFace& face = part.mFaces[f];
            if (face.mNumIndices != 3) continue;
            mesh->triangles.push_back(
                {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
            mesh->triangleMaterials.push_back(named ? part.mMaterialIndex : 0);
        }
    }
    aiReleaseImport(scene);
    if (!fileColors) mesh->colors.clear();
    if (!fileNormals) {
        // Every corner at one position gets the same normal: the sum of the cross products of
        // the triangles there (twice their area times their unit normals), normalized.
        std::map<std::tuple<float, float, float>, glm::dvec3> sums;
        auto key = [](const glm::vec3& p) { return std::make_tuple(p.x, p.y, p.z); };
        for (const glm::uvec3& t : mesh->triangles) {
            const glm::dvec3 a(mesh->positions[t.x]), b(mesh->positions[t.y]),
                c(mesh->positions[t.z]);
            const glm::dvec3 n = glm::cross(b - a, c - a);
            for (int k = 0; k < 3; ++k) sums[key(mesh->positions[t[k]])] += n;
        }
        mesh->normals.clear();
        for (const glm::vec3& p : mesh->positions) {
            const glm::dvec3 n = sums[key(p)];
            const double length = glm::length(n);
            mesh->normals.push_back(length > 0 ? glm::vec3(n / length) : glm::vec3(0));
        }
    }
    return mesh;
}

std::shared_ptr<const Mesh> withSphereNormals(const Mesh& sphere) {
    auto mesh = std::make_shared<Mesh>(sphere);
    for (std::size_t i = 0; i < mesh->positions.size(); ++i)
        mesh->normals[i] = glm::normalize(mesh->positions[i]);
    return mesh;
}

}  // namespace facet::testing
