// Mesh import through Assimp: every format it reads, node transforms applied, polygons
// triangulated, points and lines dropped. Assimp reports what it cannot parse; the checks after
// it catch what it lets through (no triangles, indices out of range, non-finite coordinates).
#include <facet/error.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

#include <assimp/GltfMaterial.h>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "io/assimp_refusals.hpp"
#include "io/gltf_counts.hpp"
#include "io/importers.hpp"
#include "io/obj_guard.hpp"
#include "io/texture_files.hpp"

namespace facet::io {
namespace {

glm::vec4 toVec4(const aiColor4D& c) {
    return {c.r, c.g, c.b, c.a};
}

// glTF's physically based materials as GL ones (GL lighting has no environment to reflect,
// so this follows the classic tables, whose metals keep most of their color in the diffuse
// term: gold's diffuse is 0.75 of its color, its specular near its color):
// - metallic/roughness: diffuse = base·(1 − metallic/4), specular = F0 = mix(0.04, base,
//   metallic) (the reflectance at normal incidence that glTF's BRDF starts from), ambient =
//   0.2·diffuse (GL's default 0.2 in the material's own color);
// - KHR_materials_pbrSpecularGlossiness: diffuse and specular as given, roughness = 1 −
//   glossiness;
// - shininess from roughness r: glTF's GGX α = r², and the Blinn-Phong exponent whose lobe
//   is as wide, 2/α² − 2 (Walter et al. 2007, eq. 30), within GL's [1, 128] (1 for the
//   roughest, where 0 would light every face with the full specular color);
// - emission = the emissive factor; alpha = the base color's, as alphaMode says.
// Returns false when the material is not physically based (no metallic or glossiness factor).
bool fromPhysicallyBased(const aiMaterial& in, Material& m) {
    float metallic = 0.0f, roughness = 1.0f, glossiness = 1.0f;
    const bool metallicRoughness = in.Get(AI_MATKEY_METALLIC_FACTOR, metallic) == AI_SUCCESS;
    const bool specularGlossiness = in.Get(AI_MATKEY_GLOSSINESS_FACTOR, glossiness) == AI_SUCCESS;
    if (!metallicRoughness && !specularGlossiness) return false;
    aiColor4D base(1, 1, 1, 1), specular(1, 1, 1, 1);
    if (in.Get(AI_MATKEY_BASE_COLOR, base) != AI_SUCCESS) in.Get(AI_MATKEY_COLOR_DIFFUSE, base);
    const glm::vec4 color = toVec4(base);
    if (specularGlossiness) {  // the extension's factors, where assimp puts them
        in.Get(AI_MATKEY_COLOR_DIFFUSE, base);
        in.Get(AI_MATKEY_COLOR_SPECULAR, specular);
        m.diffuse = toVec4(base);
        m.specular = glm::vec4(toVec4(specular).r, toVec4(specular).g, toVec4(specular).b, 1);
        roughness = 1.0f - std::clamp(glossiness, 0.0f, 1.0f);
    } else {
        in.Get(AI_MATKEY_ROUGHNESS_FACTOR, roughness);
        metallic = std::isfinite(metallic) ? std::clamp(metallic, 0.0f, 1.0f) : 0.0f;
        m.diffuse = glm::vec4(glm::vec3(color) * (1.0f - 0.25f * metallic), color.a);
        m.specular = glm::vec4(glm::mix(glm::vec3(0.04f), glm::vec3(color), metallic), 1.0f);
    }
    roughness = std::isfinite(roughness) ? std::clamp(roughness, 0.0f, 1.0f) : 1.0f;
    const float alpha = roughness * roughness;
    const float exponent = alpha > 0.0f ? 2.0f / (alpha * alpha) - 2.0f : 128.0f;
    m.shininess = std::clamp(exponent, 1.0f, 128.0f);
    m.ambient = glm::vec4(0.2f * glm::vec3(m.diffuse), 1.0f);
    return true;
}

// An OBJ/MTL, glTF or 3DS material as a GL one (glTF's physically based factors, where the
// file has them, as fromPhysicallyBased maps them): Ka, Kd, Ks, Ke, Ns (clamped to GL's 0–128),
// and d (opacity; Tr is 1 − d) as the diffuse alpha, which is the alpha GL lighting produces,
// taken as glTF's alphaMode says. A file's
// specular color with no shininess, or shininess 0 (MTL without Ns or with Ns 0; 3DS, LWO and
// LWS files that leave it out), is read as no highlight: GL's (N·H)^0 = 1 would light every
// pixel facing a light with the full specular color (white models where other viewers show
// the diffuse color). A shininess of 0 that a user gives keeps GL's rule.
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
    if (!(m.shininess > 0.0f)) m.specular = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    fromPhysicallyBased(in, m);
    float opacity = 1.0f;
    if (in.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS && std::isfinite(opacity))
        m.diffuse.a = std::clamp(opacity, 0.0f, 1.0f);
    // glTF's alphaMode (its default, OPAQUE, ignores the base color's alpha).
    aiString alphaMode;
    if (in.Get(AI_MATKEY_GLTF_ALPHAMODE, alphaMode) == AI_SUCCESS) {
        const std::string mode = alphaMode.C_Str();
        m.alphaMode = mode == "BLEND"  ? AlphaMode::blend
                      : mode == "MASK" ? AlphaMode::mask
                                       : AlphaMode::opaque;
        float cutoff = 0.5f;
        if (in.Get(AI_MATKEY_GLTF_ALPHACUTOFF, cutoff) == AI_SUCCESS && std::isfinite(cutoff))
            m.alphaCutoff = cutoff;
    }
    m.ambient.a = m.specular.a = m.emission.a = 1.0f;
    for (glm::vec4* v : {&m.ambient, &m.diffuse, &m.specular, &m.emission})
        for (int k = 0; k < 4; ++k)
            if (!std::isfinite((*v)[k])) (*v)[k] = 0.0f;
    return m;
}

// The images the materials name for their color and alpha (each once), and whether any mesh has
// texture coordinates, into the report.
void reportTextures(const std::string& path, const aiScene& scene, LoadReport& report) {
    for (unsigned i = 0; i < scene.mNumMaterials; ++i)
        for (aiTextureType type : {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE,
                                   aiTextureType_OPACITY, aiTextureType_EMISSIVE}) {
            aiString name;
            if (scene.mMaterials[i]->GetTexture(type, 0, &name) != AI_SUCCESS) continue;
            const std::string file = name.C_Str();
            if (file.empty() || std::any_of(report.textures.begin(), report.textures.end(),
                                            [&](const TextureFile& t) { return t.name == file; }))
                continue;
            const bool embedded = file[0] == '*' || scene.GetEmbeddedTexture(file.c_str());
            std::string relative = file;  // (OBJ files from Windows write .\name.jpg)
            std::replace(relative.begin(), relative.end(), '\\', '/');
            std::error_code ignored;
            const bool beside =
                !embedded && std::filesystem::is_regular_file(
                                 std::filesystem::path(path).parent_path() / relative, ignored);
            report.textures.push_back({file, embedded, embedded || beside});
        }
    for (unsigned i = 0; i < scene.mNumMeshes; ++i)
        report.textureCoordinates |= scene.mMeshes[i]->HasTextureCoords(0);
}

// What glTF's sampler (a GL enum, Assimp's value for it) asks for: a minifying filter of
// GL_NEAREST or GL_LINEAR is that filter; one with mipmaps trilinear.
std::optional<TextureFilter> filterOf(int minFilter) {
    switch (minFilter) {
        case 0x2600:
            return TextureFilter::nearest;  // GL_NEAREST
        case 0x2601:
            return TextureFilter::linear;  // GL_LINEAR
        case 0x2700:
        case 0x2701:
        case 0x2702:
        case 0x2703:
            return TextureFilter::trilinear;
        default:
            return std::nullopt;
    }
}

TextureWrap wrapOf(aiTextureMapMode mode) {
    return mode == aiTextureMapMode_Clamp    ? TextureWrap::clampToEdge
           : mode == aiTextureMapMode_Mirror ? TextureWrap::mirroredRepeat
                                             : TextureWrap::repeat;
}

// The image a material names for `type`: embedded in the file (a GLB buffer, a data URI; a
// compressed PNG or JPEG, or Assimp's raw BGRA texels) or a file beside it; null for none or
// one that cannot be read (a warning says which).
std::shared_ptr<const Texture> imageOf(const aiScene& scene, const aiMaterial& material,
                                       aiTextureType type, ModelTextures& textures,
                                       aiTextureMapMode (&modes)[2]) {
    aiString name;
    if (material.GetTexture(type, 0, &name) != AI_SUCCESS || name.length == 0) return nullptr;
    modes[0] = modes[1] = aiTextureMapMode_Wrap;
    material.Get(AI_MATKEY_MAPPINGMODE_U(type, 0), modes[0]);
    material.Get(AI_MATKEY_MAPPINGMODE_V(type, 0), modes[1]);
    const aiTexture* inside = scene.GetEmbeddedTexture(name.C_Str());
    if (!inside) {
        if (name.C_Str()[0] == '*') {
            textures.embedded(name.C_Str(), {});  // (warns: an index past the file's images)
            return nullptr;
        }
        return textures.beside(name.C_Str());
    }
    if (inside->mHeight == 0)  // compressed: mWidth bytes of a PNG or JPEG file
        return textures.embedded(
            name.C_Str(), {reinterpret_cast<const std::uint8_t*>(inside->pcData), inside->mWidth});
    std::vector<std::uint8_t> rgba;
    if (inside->mWidth <= unsigned(kMaxTextureSize) &&
        inside->mHeight <= unsigned(kMaxTextureSize)) {
        rgba.reserve(std::size_t(inside->mWidth) * inside->mHeight * 4);
        for (std::size_t i = 0; i < std::size_t(inside->mWidth) * inside->mHeight; ++i) {
            const aiTexel& t = inside->pcData[i];
            rgba.insert(rgba.end(), {t.r, t.g, t.b, t.a});
        }
    }
    // (too large: refused with a warning, by its size)
    return textures.texels(name.C_Str(), int(std::min(inside->mWidth, 1u << 30)),
                           int(std::min(inside->mHeight, 1u << 30)), rgba);
}

// A copy of `color` whose alpha is the first channel of `alpha` (OBJ's map_d: a gray image), or
// a white image of that alpha when there is no color image; `color` itself when the two differ
// in size (a warning says so).
std::shared_ptr<const Texture> withAlpha(std::shared_ptr<const Texture> color, const Texture& alpha,
                                         LoadReport& report) {
    const TextureLevel& a = alpha.levels.front();
    if (color && (color->width() != a.width || color->height() != a.height)) {
        report.warnings.push_back("texture " + alpha.name +
                                  ": its alpha image is not the size of " + color->name +
                                  "; alpha left out");
        return color;
    }
    std::vector<std::uint8_t> rgba(a.rgba.size(), 255);
    for (int y = 0; y < a.height; ++y)  // (back to the file's order: top row first)
        for (int x = 0; x < a.width; ++x) {
            const std::size_t from = (std::size_t(a.height - 1 - y) * a.width + x) * 4;
            const std::size_t to = (std::size_t(y) * a.width + x) * 4;
            if (color) std::copy_n(&color->levels.front().rgba[from], 3, &rgba[to]);
            rgba[to + 3] = a.rgba[from];
        }
    return makeTexture(color ? color->name : alpha.name, a.width, a.height, rgba);
}

// `image` with the wrap and filter modes its material's sampler gives it for `type`: a copy of
// its own when they differ from the image's (one image may be read by several samplers).
std::shared_ptr<const Texture> withSampler(std::shared_ptr<const Texture> image,
                                           const aiMaterial& in, aiTextureType type,
                                           const aiTextureMapMode (&modes)[2]) {
    int minFilter = 0;
    in.Get(AI_MATKEY_GLTF_MAPPINGFILTER_MIN(type, 0), minFilter);
    const TextureWrap s = wrapOf(modes[0]), t = wrapOf(modes[1]);
    const std::optional<TextureFilter> filter = filterOf(minFilter);
    if (s == image->wrapS && t == image->wrapT && filter == image->filter) return image;
    auto own = std::make_shared<Texture>(*image);
    own->wrapS = s, own->wrapT = t, own->filter = filter;
    return own;
}

// Each material's textures: its base color image (glTF's baseColorTexture, OBJ's map_Kd) with
// its sampler's wrap and filter modes, OBJ's map_d as its alpha, and glTF's emissiveTexture.
void attachTextures(const aiScene& scene, Mesh& mesh, ModelTextures& textures, LoadReport& report) {
    for (unsigned i = 0; i < scene.mNumMaterials && i < mesh.materials.size(); ++i) {
        const aiMaterial& in = *scene.mMaterials[i];
        aiTextureMapMode modes[2], alphaModes[2], emissiveModes[2];
        aiTextureType type = aiTextureType_BASE_COLOR;
        std::shared_ptr<const Texture> color = imageOf(scene, in, type, textures, modes);
        if (!color) color = imageOf(scene, in, type = aiTextureType_DIFFUSE, textures, modes);
        if (const auto alpha = imageOf(scene, in, aiTextureType_OPACITY, textures, alphaModes))
            if (!color || color->name != alpha->name) color = withAlpha(color, *alpha, report);
        if (color) mesh.materials[i].texture = withSampler(std::move(color), in, type, modes);
        if (auto emissive = imageOf(scene, in, aiTextureType_EMISSIVE, textures, emissiveModes))
            mesh.materials[i].emissionTexture =
                withSampler(std::move(emissive), in, aiTextureType_EMISSIVE, emissiveModes);
    }
}

// glTF's KHR_texture_transform of a material's base color: its coordinates scaled, rotated
// about the origin and offset, in glTF's own coordinates (v down from the image's top).
struct UvTransform {
    glm::vec2 offset{0.0f}, scale{1.0f};
    float rotation = 0.0f;
    // Texture coordinates as Assimp gives them (v up) transformed.
    glm::vec2 operator()(glm::vec2 uv) const {
        glm::vec2 g(uv.x, 1.0f - uv.y);
        g *= scale;
        const float c = std::cos(rotation), s = std::sin(rotation);
        g = glm::vec2(c * g.x + s * g.y, -s * g.x + c * g.y) + offset;
        return {g.x, 1.0f - g.y};
    }
};

// The material's transform, as glTF gives it: Assimp 5.2 hands it over as an aiUVTransform of
// its own making (the scale, the rotation negated, and a translation that moves its rotation
// about the image's center and its flipped v back to glTF's), which is turned back here.
std::optional<UvTransform> gltfUvTransform(const aiMaterial& material) {
    aiUVTransform t;
    if (material.Get(AI_MATKEY_UVTRANSFORM(aiTextureType_BASE_COLOR, 0), t) != AI_SUCCESS &&
        material.Get(AI_MATKEY_UVTRANSFORM(aiTextureType_DIFFUSE, 0), t) != AI_SUCCESS)
        return std::nullopt;
    UvTransform g;
    g.scale = {t.mScaling.x, t.mScaling.y};
    g.rotation = -t.mRotation;
    const float c = std::cos(g.rotation), s = std::sin(g.rotation);
    g.offset.x = t.mTranslation.x - 0.5f * g.scale.x * (1.0f - c + s);
    g.offset.y = 0.5f * g.scale.y * (s + c - 1.0f) + 1.0f - g.scale.y - t.mTranslation.y;
    if (!std::isfinite(g.offset.x + g.offset.y + g.scale.x + g.scale.y + g.rotation))
        return std::nullopt;
    return g;
}

// One mesh placed by a node: the mesh, and the node's transform to the file's world.
struct Placement {
    const aiMesh* mesh;
    aiMatrix4x4 transform;
};

// Every mesh the node graph places, depth first, each node's meshes in its order (the order
// aiProcess_PreTransformVertices gives for files of one material). Iterative: a file may nest
// nodes deeper than a stack can recurse.
std::vector<Placement> placements(const std::string& path, const aiScene& scene) {
    std::vector<Placement> out;
    if (!scene.mRootNode) return out;
    std::vector<std::pair<const aiNode*, aiMatrix4x4>> stack = {
        {scene.mRootNode, scene.mRootNode->mTransformation}};
    while (!stack.empty()) {
        const auto [node, transform] = stack.back();
        stack.pop_back();
        for (unsigned i = 0; i < node->mNumMeshes; ++i) {
            if (node->mMeshes[i] >= scene.mNumMeshes)
                throw Error(path, "a node refers to mesh " + std::to_string(node->mMeshes[i]) +
                                      " of " + std::to_string(scene.mNumMeshes));
            out.push_back({scene.mMeshes[node->mMeshes[i]], transform});
        }
        // Children pushed last to first, so that they are visited first to last.
        for (unsigned c = node->mNumChildren; c-- > 0;)
            if (node->mChildren[c])
                stack.emplace_back(node->mChildren[c],
                                   transform * node->mChildren[c]->mTransformation);
    }
    return out;
}

}  // namespace

Mesh importWithAssimp(const std::string& path, const std::string& extension, LoadReport& report) {
    Assimp::Importer importer;
    auto* files = new ObjGuard;  // (the importer owns it)
    importer.SetIOHandler(files);
    // Mixed meshes are split by primitive type; the point and line parts are skipped below.
    // Node transforms are applied here, not by aiProcess_PreTransformVertices, which keeps a
    // mirroring node's winding (glTF 2.0 §3.7.4: a negative determinant flips the front face).
    const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                           aiProcess_SortByPType | aiProcess_ValidateDataStructure;
    const aiScene* scene = importer.ReadFile(path, flags);
    report.warnings.insert(report.warnings.end(), files->notes.begin(), files->notes.end());
    if (!scene) throw Error(path, refusalOf(path, extension, importer.GetErrorString()));
    if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) {
        // Assimp marks files without any mesh (animations, skeletons, cameras) incomplete.
        if (scene->mNumMeshes == 0) throw Error(path, kNoTriangles);
        throw Error(path, refusalOf(path, extension, "it could not read all of the scene"));
    }

    // Triangles Assimp dropped without a word: glTF's with indices beyond their vertices.
    if (extension == "gltf" || extension == "glb") {
        std::uint64_t made = 0;
        for (unsigned i = 0; i < scene->mNumMeshes; ++i)
            for (unsigned f = 0; f < scene->mMeshes[i]->mNumFaces; ++f)
                made += scene->mMeshes[i]->mFaces[f].mNumIndices == 3;
        if (const std::optional<std::uint64_t> declared = declaredGltfTriangles(path);
            declared && made < *declared)
            throw Error(path, std::to_string(*declared - made) + " of its " +
                                  std::to_string(*declared) +
                                  " triangles refer to vertices their meshes do not have "
                                  "(indices out of range)");
    }

    Mesh mesh;
    // Assimp names the material it invents for formats without any (STL, OFF) this way.
    bool anyRealMaterial = false;
    for (unsigned i = 0; i < scene->mNumMaterials; ++i) {
        mesh.materials.push_back(toGlMaterial(*scene->mMaterials[i]));
        anyRealMaterial |= mesh.materials.back().name != AI_DEFAULT_MATERIAL_NAME;
    }
    mesh.materialsFromFile = anyRealMaterial;
    reportTextures(path, *scene, report);
    if (!anyRealMaterial) mesh.materials.assign(1, Material{});
    const bool gltf = extension == "gltf" || extension == "glb";
    ModelTextures textures(path, report);
    if (anyRealMaterial) attachTextures(*scene, mesh, textures, report);
    // A textured material's copy without its texture, for meshes without texture coordinates.
    std::vector<std::uint32_t> untexturedCopy(mesh.materials.size(), UINT32_MAX);
    bool anyHasUvs = false;
    for (unsigned i = 0; i < scene->mNumMeshes; ++i)
        anyHasUvs |= scene->mMeshes[i]->HasTextureCoords(0);

    bool allHaveNormals = true, allHaveColors = true, anyHasColors = false;
    for (const Placement& placed : placements(path, *scene)) {
        const aiMesh& am = *placed.mesh;
        if (!(am.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        const std::uint32_t first = std::uint32_t(mesh.positions.size());
        std::uint32_t material =
            anyRealMaterial ? std::min(am.mMaterialIndex, scene->mNumMaterials - 1) : 0;
        if (!am.HasTextureCoords(0) &&
            (mesh.materials[material].texture || mesh.materials[material].emissionTexture)) {
            if (untexturedCopy[material] == UINT32_MAX) {
                untexturedCopy[material] = std::uint32_t(mesh.materials.size());
                Material copy = mesh.materials[material];
                copy.texture = copy.emissionTexture = nullptr;
                mesh.materials.push_back(std::move(copy));
            }
            material = untexturedCopy[material];
        }
        const aiMatrix4x4& m = placed.transform;
        const bool identity = m.IsIdentity();
        // Normals by the inverse transpose; a mirroring transform turns the faces around.
        const aiMatrix3x3 normalMatrix = aiMatrix3x3(m).Inverse().Transpose();
        const bool mirrors = m.Determinant() < 0.0f;
        // glTF's texture transform of the mesh's material, baked into its coordinates.
        const std::optional<UvTransform> uvTransform =
            gltf && am.mMaterialIndex < scene->mNumMaterials
                ? gltfUvTransform(*scene->mMaterials[am.mMaterialIndex])
                : std::nullopt;
        allHaveNormals &= am.HasNormals();
        allHaveColors &= am.HasVertexColors(0);
        anyHasColors |= am.HasVertexColors(0);
        for (unsigned v = 0; v < am.mNumVertices; ++v) {
            if (am.HasVertexColors(0)) {  // glTF's COLOR_0, PLY's and OBJ's per-vertex colors
                const aiColor4D& c = am.mColors[0][v];
                mesh.colors.emplace_back(c.r, c.g, c.b, c.a);
            }
            if (anyHasUvs) {  // (zeros for a mesh without: its materials are untextured)
                aiVector3D uv = am.HasTextureCoords(0) ? am.mTextureCoords[0][v] : aiVector3D();
                if (uvTransform) {
                    const glm::vec2 moved = (*uvTransform)({uv.x, uv.y});
                    uv.x = moved.x, uv.y = moved.y;
                }
                mesh.uvs.emplace_back(std::isfinite(uv.x) ? uv.x : 0.0f,
                                      std::isfinite(uv.y) ? uv.y : 0.0f);
            }
            const aiVector3D p = identity ? am.mVertices[v] : m * am.mVertices[v];
            mesh.positions.emplace_back(p.x, p.y, p.z);
            if (am.HasNormals()) {
                aiVector3D n = am.mNormals[v];
                if (!identity) n = (normalMatrix * n).NormalizeSafe();
                mesh.normals.emplace_back(n.x, n.y, n.z);
            }
        }
        for (unsigned f = 0; f < am.mNumFaces; ++f) {
            const aiFace& face = am.mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (int k = 0; k < 3; ++k)
                if (face.mIndices[k] >= am.mNumVertices)
                    throw Error(path, "a face refers to vertex " +
                                          std::to_string(face.mIndices[k]) + " of a mesh with " +
                                          std::to_string(am.mNumVertices) + " vertices");
            const unsigned b = mirrors ? 2 : 1, c = mirrors ? 1 : 2;
            mesh.triangles.push_back(
                {first + face.mIndices[0], first + face.mIndices[b], first + face.mIndices[c]});
            mesh.triangleMaterials.push_back(material);
        }
    }
    if (!allHaveNormals) mesh.normals.clear();
    if (!allHaveColors) {
        mesh.colors.clear();
        if (anyHasColors)
            report.warnings.push_back(
                "vertex colors are left out: only some of its meshes have them");
    }
    for (glm::vec4& c : mesh.colors)  // (assimp leaves a file's NaN as it is)
        for (int k = 0; k < 4; ++k) c[k] = std::isfinite(c[k]) ? std::clamp(c[k], 0.0f, 1.0f) : 0;
    // STL stores one normal per facet, repeated at its corners: those are face normals, not
    // vertex normals, and its corners are not shared. Weld them and compute real normals.
    if (extension == "stl") mesh.normals.clear();
    return mesh;
}

}  // namespace facet::io
