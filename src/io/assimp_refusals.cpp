#include "io/assimp_refusals.hpp"

#include <fstream>
#include <string_view>

#include "io/importers.hpp"

namespace facet::io {
namespace {

bool has(const std::string& text, std::string_view part) {
    return text.find(part) != std::string::npos;
}

// Formats that turn up among model files and that no reader here reads (Debian's Assimp 5.2 is
// built without M3D, and has never read these), by extension.
struct KnownFormat {
    std::string_view extension, name;
};
constexpr KnownFormat kUnreadable[] = {
    {"wrl", "VRML 97"},
    {"vrml", "VRML 97"},
    {"x3d", "X3D"},
    {"m3d", "Model 3D"},
    {"a3d", "Model 3D (ASCII)"},
    {"max", "a 3ds Max scene"},
    {"jt", "JT"},
    {"glsl", "a GLSL shader, not a model"},
    {"vert", "a GLSL shader, not a model"},
    {"frag", "a GLSL shader, not a model"},
    {"material", "an Ogre material script, not a model"},
};

// Whether the file starts with a UTF-16 byte order mark.
bool isUtf16(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    unsigned char bom[2] = {};
    in.read(reinterpret_cast<char*>(bom), 2);
    return in && ((bom[0] == 0xFF && bom[1] == 0xFE) || (bom[0] == 0xFE && bom[1] == 0xFF));
}

// Assimp's text without the path it repeats (the message names the file already).
std::string detailOf(std::string text, const std::string& path) {
    for (std::size_t at; (at = text.find(path)) != std::string::npos;) text.erase(at, path.size());
    while (!text.empty() && (text.back() == '.' || text.back() == ' ')) text.pop_back();
    return text.empty() ? "" : " (Assimp: " + text + ")";
}

}  // namespace

std::string refusalOf(const std::string& path, const std::string& extension,
                      const std::string& assimpText) {
    const std::string detail = detailOf(assimpText, path);
    // Readers that a file of another format reached by its contents or extension.
    for (const KnownFormat& f : kUnreadable)
        if (extension == f.extension)
            return "is " + std::string(f.name) +
                   (f.name.find("not a model") == std::string::npos ? ", a format facet cannot read"
                                                                    : "");
    if (isUtf16(path))
        return "is UTF-16 text, which Assimp's readers cannot parse (save it as UTF-8)" + detail;
    if (has(assimpText, "No suitable reader found"))
        return "is not a model file facet can read (no reader recognises its contents)";
    if (has(assimpText, "mNumMeshes is 0") || has(assimpText, "contains no vertices") ||
        has(assimpText, "has no faces") || has(assimpText, "contains no faces"))
        return kNoTriangles;
    if (has(assimpText, "has no corresponding node") || has(assimpText, "scene-graph is nullptr") ||
        has(assimpText, "valid node graph"))
        return "has a broken scene graph (a node or light that refers to nothing: corrupt, or "
               "made by a writer Assimp does not follow)";
    if (has(assimpText, "End of file or read limit was reached"))
        return "ends in the middle of its data (truncated or corrupt)" + detail;
    if (has(assimpText, "XML parse error") || has(assimpText, "malformed XML"))
        return "is not well-formed XML" + detail;
    if (has(assimpText, "MDL sequence file"))
        return "is a Half-Life sequence file (animations for a model kept in another .mdl file), "
               "not a model";
    if (has(assimpText, "Invalid face index"))
        return "has a face that refers to a vertex it does not have" + detail;
    if (has(assimpText, "was not of type")) return "is not valid glTF" + detail;
    return "cannot be read" + detail;
}

}  // namespace facet::io
