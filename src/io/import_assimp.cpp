// Mesh import through Assimp: every format it reads, node transforms applied, polygons
// triangulated, points and lines dropped. Assimp reports what it cannot parse; the checks after
// it catch what it lets through (no triangles, indices out of range, non-finite coordinates).
#include <facet/error.hpp>
#include <facet/io.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "io/declared_sizes.hpp"

namespace facet {
namespace {

constexpr const char* kNoTriangles = "has no triangles (only points, lines or nothing)";

glm::vec4 toVec4(const aiColor4D& c) {
    return {c.r, c.g, c.b, c.a};
}

// An OBJ/MTL, glTF or 3DS material as a GL one: Ka, Kd, Ks, Ke, Ns (clamped to GL's 0–128),
// and d (opacity) as the diffuse alpha, which is the alpha GL lighting produces.
Material toGlMaterial(const aiMaterial& in) {
    Material m;
    aiString name;
    if (in.Get(AI_MATKEY_NAME, name) == AI_SUCCESS) m.name = name.C_Str();
    aiColor4D c;
    if (in.Get(AI_MATKEY_COLOR_AMBIENT, c) == AI_SUCCESS) m.ambient = toVec4(c);
    if (in.Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS) m.diffuse = toVec4(c);
    if (in.Get(AI_MATKEY_COLOR_SPECULAR, c) == AI_SUCCESS) m.specular = toVec4(c);
    if (in.Get(AI_MATKEY_COLOR_EMISSIVE, c) == AI_SUCCESS) m.emission = toVec4(c);
    float shininess = 0.0f;
    if (in.Get(AI_MATKEY_SHININESS, shininess) == AI_SUCCESS && std::isfinite(shininess))
        m.shininess = std::clamp(shininess, 0.0f, 128.0f);
    float opacity = 1.0f;
    if (in.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS && std::isfinite(opacity))
        m.diffuse.a = std::clamp(opacity, 0.0f, 1.0f);
    m.ambient.a = m.specular.a = m.emission.a = 1.0f;
    for (glm::vec4* v : {&m.ambient, &m.diffuse, &m.specular, &m.emission})
        for (int k = 0; k < 4; ++k)
            if (!std::isfinite((*v)[k])) (*v)[k] = 0.0f;
    return m;
}

bool finite(const aiVector3D& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

Mesh loadMesh(const std::string& path, LoadReport* report) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::exists(path, ec)) throw Error(path, "no such file");
    if (fs::is_directory(path, ec)) throw Error(path, "is a directory, not a mesh file");
    if (!std::ifstream(path, std::ios::binary)) throw Error(path, "cannot be opened for reading");
    const std::uintmax_t fileSize = fs::file_size(path, ec);
    if (fileSize == 0) throw Error(path, "is empty");
    std::string extension = fs::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
    if (!extension.empty()) extension.erase(0, 1);
    io::checkDeclaredSizes(path, extension, fileSize);

    Assimp::Importer importer;
    // Mixed meshes are split by primitive type; the point and line parts are skipped below.
    const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                           aiProcess_SortByPType | aiProcess_PreTransformVertices |
                           aiProcess_ValidateDataStructure;
    const aiScene* scene = importer.ReadFile(path, flags);
    if (!scene) {
        std::string why = importer.GetErrorString();
        // Assimp's validation refuses a mesh of bare vertices; to the user that is a file with
        // no triangles.
        if (why.find("contains no faces") != std::string::npos) throw Error(path, kNoTriangles);
        if (why.empty()) why = "not a mesh file Assimp can read";
        throw Error(path, "cannot be read: " + why);
    }
    if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) {
        // Assimp marks files without any mesh (animations, skeletons, cameras) incomplete.
        if (scene->mNumMeshes == 0) throw Error(path, kNoTriangles);
        throw Error(path, "is incomplete (Assimp could not read all of it)");
    }

    LoadReport local;
    LoadReport& out = report ? *report : local;
    out = LoadReport{};
    out.format = extension;

    Mesh mesh;
    // Assimp names the material it invents for formats without any (PLY, STL, OFF) this way.
    bool anyRealMaterial = false;
    for (unsigned i = 0; i < scene->mNumMaterials; ++i) {
        mesh.materials.push_back(toGlMaterial(*scene->mMaterials[i]));
        anyRealMaterial |= mesh.materials.back().name != AI_DEFAULT_MATERIAL_NAME;
    }
    mesh.materialsFromFile = anyRealMaterial;
    if (!anyRealMaterial) mesh.materials.assign(1, Material{});

    bool allHaveNormals = true;
    std::size_t skipped = 0;
    for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) {
        const aiMesh& am = *scene->mMeshes[mi];
        if (!(am.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        const std::uint32_t first = std::uint32_t(mesh.positions.size());
        const std::uint32_t material =
            anyRealMaterial ? std::min(am.mMaterialIndex, scene->mNumMaterials - 1) : 0;
        allHaveNormals &= am.HasNormals();
        for (unsigned v = 0; v < am.mNumVertices; ++v) {
            const aiVector3D& p = am.mVertices[v];
            mesh.positions.emplace_back(p.x, p.y, p.z);
            if (am.HasNormals()) {
                const aiVector3D& n = am.mNormals[v];
                mesh.normals.emplace_back(n.x, n.y, n.z);
            }
        }
        for (unsigned f = 0; f < am.mNumFaces; ++f) {
            const aiFace& face = am.mFaces[f];
            if (face.mNumIndices != 3) continue;
            bool usable = true;
            for (int k = 0; k < 3; ++k) {
                if (face.mIndices[k] >= am.mNumVertices)
                    throw Error(path, "a face refers to vertex " +
                                          std::to_string(face.mIndices[k]) + " of a mesh with " +
                                          std::to_string(am.mNumVertices) + " vertices");
                usable &= finite(am.mVertices[face.mIndices[k]]);
            }
            if (!usable) {
                ++skipped;
                continue;
            }
            mesh.triangles.push_back(
                {first + face.mIndices[0], first + face.mIndices[1], first + face.mIndices[2]});
            mesh.triangleMaterials.push_back(material);
        }
    }
    if (!allHaveNormals) mesh.normals.clear();
    for (const glm::vec3& n : mesh.normals)
        if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) {
            out.warnings.push_back(
                "the file's normals are not all finite; computing normals instead");
            mesh.normals.clear();
            break;
        }
    // STL stores one normal per facet, repeated at its corners: those are face normals, not
    // vertex normals, and its corners are not shared. Weld them and compute real normals.
    if (out.format == "stl") mesh.normals.clear();

    out.skippedTriangles = skipped;
    if (skipped > 0)
        out.warnings.push_back("skipped " + std::to_string(skipped) +
                               " triangles with NaN or infinite coordinates");
    if (mesh.triangles.empty())
        throw Error(path, skipped > 0 ? "has no triangle with finite coordinates" : kNoTriangles);
    // Drop positions no triangle uses (they would only widen the bounds).
    std::vector<std::uint32_t> remap(mesh.positions.size(), UINT32_MAX);
    std::vector<glm::vec3> positions, normals;
    for (glm::uvec3& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t& r = remap[t[k]];
            if (r == UINT32_MAX) {
                r = std::uint32_t(positions.size());
                positions.push_back(mesh.positions[t[k]]);
                if (!mesh.normals.empty()) normals.push_back(mesh.normals[t[k]]);
            }
            t[k] = r;
        }
    mesh.positions = std::move(positions);
    mesh.normals = std::move(normals);
    return mesh;
}

}  // namespace facet
