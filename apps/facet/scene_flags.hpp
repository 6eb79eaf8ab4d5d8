// The flags every drawing subcommand shares (camera, lights, materials, image), each a field of
// a library struct once parsed: the CLI holds no rendering logic of its own.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <facet/facet.hpp>

namespace facet::cli {

// A mistake in how facet was called (exit code 2), as opposed to bad input (exit code 1).
struct UsageError : Error {
    using Error::Error;
};

struct ImageFlags {
    std::string size;
    std::string mode = "gouraud";
    std::string flatAt = "vertex";
    bool cull = false;
    std::string background;
    int threads = 0;
    int pngLevel = kDefaultPngLevel;
    int samples = 1;
    bool noVertexColors = false;
    bool noTextures = false;
    std::string textureFilter;  // empty: each texture's own
};

struct LightingFlags {
    std::vector<std::string> light, lightAmbient, lightDiffuse, lightSpecular, attenuation, spot;
    std::string ambient;
    std::string specular = "blinn";
    bool localViewer = false;
    bool twoSided = false;
};

struct MaterialFlags {
    std::string name;
    std::string ka, kd, ks, ke;
    std::optional<float> shininess;
    std::optional<float> alpha;
    std::string texture;  // an image for every material
};

struct CameraFlags {
    std::string eye, target, up = "0,1,0";
    float fov = 30.0f;
    std::optional<float> near, far;
    bool ortho = false;
    float azimuth = 0.0f, elevation = 0.0f;
    bool viewGiven = false;  // --eye, --azimuth or --elevation was given
};

void addImageFlags(CLI::App& app, ImageFlags& flags, const std::string& defaultSize,
                   const std::string& defaultBackground);
void addLightingFlags(CLI::App& app, LightingFlags& flags);
void addMaterialFlags(CLI::App& app, MaterialFlags& flags);
void addCameraFlags(CLI::App& app, CameraFlags& flags);

RenderOptions makeRenderOptions(const ImageFlags& flags);
// The lights in the order given, each --light-* flag applied to the --light before it. Needs the
// parsed app for that order. Advice for the user (a light left without color) goes to `warnings`.
std::vector<Light> makeLights(const CLI::App& app, const LightingFlags& flags,
                              std::vector<std::string>& warnings);
LightModel makeLightModel(const LightingFlags& flags);
// The material every instance gets, if the flags ask for one: --material, then the overrides.
// With overrides but no --material, `fileMaterials` are overridden in place instead.
std::optional<Material> makeMaterial(const MaterialFlags& flags,
                                     std::vector<Material>& fileMaterials);
// Whether the flags change a material's colors, shininess, alpha or texture.
bool overridesMaterials(const MaterialFlags& flags);
// The camera for the scene's instances: given by the flags, or framed automatically.
Camera makeCamera(const CameraFlags& flags, const Scene& scene, float aspect);

// The names of a kind of choice (facet/names.hpp), for CLI::IsMember.
template <class Enum>
std::vector<std::string> allNames() {
    std::vector<std::string> names;
    for (const NamedValue<Enum>& v : namedValues<Enum>()) names.emplace_back(v.name);
    return names;
}

// The value a flag names, or a UsageError listing the names it takes.
template <class Enum>
Enum nameValue(const std::string& name, const std::string& flag) {
    const std::optional<Enum> value = parseName<Enum>(name);
    if (!value) throw UsageError(flag, "'" + name + "' is not one of " + nameList<Enum>());
    return *value;
}

// A file name's extension, lowercased, with its dot (".png"; "" for none).
std::string extensionOf(const std::string& path);

// Refuses an -o that is neither "-" nor a .png file.
void requirePngOutput(const std::string& output);
// What an -o asks for by its extension: .svg, else .png or "-" (anything else is refused).
enum class OutputFormat { png, svg };
OutputFormat outputFormat(const std::string& output);

// The check of a number flag: a finite number in [min, max] (CLI11's Range lets NaN through,
// and an infinity prints as 309 digits). `unit` follows the number in the message ("degrees").
CLI::Validator finiteIn(double min, double max, const std::string& unit = "");
// A finite number above 0.
CLI::Validator finitePositive();

// "R,G,B[,A]" with every component in [0, 1], or a UsageError naming the flag.
glm::vec4 parseColor(const std::string& text, const std::string& flag);

// "X,Y,Z" and the like: between minCount and maxCount finite numbers, or a UsageError naming
// the flag.
std::vector<float> parseNumbers(const std::string& text, std::size_t minCount, std::size_t maxCount,
                                const std::string& flag);

}  // namespace facet::cli
