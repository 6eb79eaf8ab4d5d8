// An OpenGL 1.x material (glMaterialfv): RGBA ambient, diffuse, specular and emission, and the
// shininess exponent on GL's 0–128 scale. The defaults are GL's.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec4.hpp>

namespace facet {

struct Texture;

// How a material's alpha (the diffuse alpha) is taken: as GL blending takes it, or as glTF's
// alphaMode says (MASK: opaque where it reaches the cutoff, not drawn where it does not;
// OPAQUE: ignored).
enum class AlphaMode { blend, mask, opaque };

struct Material {
    std::string name = "default";
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};
    glm::vec4 diffuse{0.8f, 0.8f, 0.8f, 1.0f};
    glm::vec4 specular{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 emission{0.0f, 0.0f, 0.0f, 1.0f};
    float shininess = 0.0f;  // GL_SHININESS, in [0, 128]
    AlphaMode alphaMode = AlphaMode::blend;
    float alphaCutoff = 0.5f;  // mask: the least alpha drawn
    // A base color image (OBJ's map_Kd, glTF's baseColorTexture) or none: each texel multiplies
    // the color lighting gives, alpha too (GL_MODULATE), where the mesh has texture
    // coordinates (Mesh::uvs).
    std::shared_ptr<const Texture> texture{};
    // An emissive image (glTF's emissiveTexture) or none: the emission is multiplied by its
    // texels, and added to the rest of the lit color as glTF adds it.
    std::shared_ptr<const Texture> emissionTexture{};
};

// One row of the classic material library (McReynolds & Blythe, Hill, lightlab.c's slate).
struct LibraryMaterial {
    Material material;
    int demoNumber = 0;  // 1–10 in the lecture's materials demo, 0 when not in it
};

// The named library, in the order of data/materials.csv.
const std::vector<LibraryMaterial>& materialLibrary();

// Looks a material up by name; "black plastic", "black-plastic" and "Black_Plastic" all match.
std::optional<Material> findMaterial(std::string_view name);

}  // namespace facet
