// The classic OpenGL material library, transcribed from data/materials.csv (the test
// material_library_test checks the two agree). Sources of the numbers: McReynolds & Blythe,
// "Advanced Graphics Programming Using OpenGL", table "Parameters for Common Materials"; F.S. Hill,
// "Computer Graphics Using OpenGL" 2nd ed. p. 423; Nate Robins' lightmaterial tutor. Slate comes
// from Mark Kilgard's GLUT demo lightlab.c, whose shininess 0.78125 is passed to GL as it is and
// whose three-float arrays leave alpha undefined (taken as 1). Shininess is in GL units (0–128).
#include <facet/material.hpp>

#include <algorithm>
#include <cctype>

namespace facet {

const std::vector<LibraryMaterial>& materialLibrary() {
    // name, ambient, diffuse, specular, emission (RGBA), shininess; then the demo number.
    static const std::vector<LibraryMaterial> library = {
        {{"bronze", {0.2125f, 0.1275f, 0.054f, 1.0f}, {0.714f, 0.4284f, 0.18144f, 1.0f}, {0.393548f, 0.271906f, 0.166721f, 1.0f}, {0.0f, 0.0f, 0.0f, 1.0f}, 25.6f}, 1},
        {{"black_plastic", {0.0f, 0.0f, 0.0f, 1.0f}, {0.01f, 0.01f, 0.01f, 1.0f}, {0.50f, 0.50f, 0.50f, 1.0f}, {0.0f, 0.0f, 0.0f, 1.0f}, 32.0f}, 2},
        {{"brass", {0.329412f, 0.223529f, 0.027451f, 1.0f}, {0.780392f, 0.568627f, 0.113725f, 1.0f}, {0.992157f, 0.941176f, 0.807843f, 1.0f}, {0.0f, 0.0f, 0.0f, 1.0f}, 27.8974f}, 3},
        {{"pewter", {0.105882f, 0.058824f, 0.113725f, 1.0f}, {0.427451f, 0.470588f, 0.541176f, 1.0f}, {0.333333f, 0.333333f, 0.521569f, 1.0f}, {0.0f, 0.0f, 0.0f, 1.0f}, 9.84615f}, 4},
        {{"silver", {0.19225f, 0.19225f, 0.19225f, 1.0f}, {0.50754f, 0.50754f, 0.50754f, 1.0f}, {0.508273f, 0.508273f, 0.508273f, 1.0f}, {0.0f, 0.0f, 0.0f, 1.0f}, 51.2f}, 5},
        {{"polished_silver", {0.23125f, 0.23125f, 0.23125f, 1.0f}, {0.2775f, 0.2775f, 0.2775f, 1.0f}, {0.773911f, 0.773911f, 0.773911f, 1.0f}, {0.0f, 0.0f, 0.0f, 1.0f}, 89.6f}, 6},
        {{"gold", {0.24725f, 0.1995f, 0.0745f, 1.0f}, {0.75164f, 0.60648f, 0.22648f, 1.0f}, {0.628281f, 0.555802f, 0.366065f, 1.0f}, {0.0f, 0.0f, 0.0f, 1.0f}, 51.2f}, 7},
        {{"chrome", {0.25f, 0.25f, 0.25f, 1.0f}, {0.4f, 0.4f, 0.4f, 1.0f}, {0.774597f, 0.774597f, 0.774597f, 1.0f}, {0.0f, 0.0f, 0.0f, 1.0f}, 76.8f}, 8},
        {{"copper", {0.19125f, 0.0735f, 0.0225f, 1.0f}, {0.7038f, 0.27048f, 0.0828f, 1.0f}, {0.256777f, 0.137622f, 0.086014f, 1.0f}, {0.0f, 0.0f, 0.0f, 1.0f}, 12.8f}, 9},
        {{"slate", {0.02f, 0.02f, 0.02f, 1.0f}, {0.02f, 0.01f, 0.01f, 1.0f}, {0.4f, 0.4f, 0.4f, 1.0f}, {0.0f, 0.0f, 0.0f, 1.0f}, 0.78125f}, 10},
        {{"polished_bronze", {0.25f, 0.148f, 0.06475f, 1.0f}, {0.4f, 0.2368f, 0.1036f, 1.0f}, {0.774597f, 0.458561f, 0.200621f, 1.0f}, {0.0f, 0.0f, 0.0f, 1.0f}, 76.8f}, 0},
        {{"polished_copper", {0.2295f, 0.08825f, 0.0275f, 1.0f}, {0.5508f, 0.2118f, 0.066f, 1.0f}, {0.580594f, 0.223257f, 0.0695701f, 1.0f}, {0.0f, 0.0f, 0.0f, 1.0f}, 51.2f}, 0},
        {{"polished_gold", {0.24725f, 0.2245f, 0.0645f, 1.0f}, {0.34615f, 0.3143f, 0.0903f, 1.0f}, {0.797357f, 0.723991f, 0.208006f, 1.0f}, {0.0f, 0.0f, 0.0f, 1.0f}, 83.2f}, 0},
        {{"emerald", {0.0215f, 0.1745f, 0.0215f, 0.55f}, {0.07568f, 0.61424f, 0.07568f, 0.55f}, {0.633f, 0.727811f, 0.633f, 0.55f}, {0.0f, 0.0f, 0.0f, 1.0f}, 76.8f}, 0},
        {{"jade", {0.135f, 0.2225f, 0.1575f, 0.95f}, {0.54f, 0.89f, 0.63f, 0.95f}, {0.316228f, 0.316228f, 0.316228f, 0.95f}, {0.0f, 0.0f, 0.0f, 1.0f}, 12.8f}, 0},
        {{"obsidian", {0.05375f, 0.05f, 0.06625f, 0.82f}, {0.18275f, 0.17f, 0.22525f, 0.82f}, {0.332741f, 0.328634f, 0.346435f, 0.82f}, {0.0f, 0.0f, 0.0f, 1.0f}, 38.4f}, 0},
        {{"pearl", {0.25f, 0.20725f, 0.20725f, 0.922f}, {1.0f, 0.829f, 0.829f, 0.922f}, {0.296648f, 0.296648f, 0.296648f, 0.922f}, {0.0f, 0.0f, 0.0f, 1.0f}, 11.264f}, 0},
        {{"ruby", {0.1745f, 0.01175f, 0.01175f, 0.55f}, {0.61424f, 0.04136f, 0.04136f, 0.55f}, {0.727811f, 0.626959f, 0.626959f, 0.55f}, {0.0f, 0.0f, 0.0f, 1.0f}, 76.8f}, 0},
        {{"turquoise", {0.1f, 0.18725f, 0.1745f, 0.8f}, {0.396f, 0.74151f, 0.69102f, 0.8f}, {0.297254f, 0.30829f, 0.306678f, 0.8f}, {0.0f, 0.0f, 0.0f, 1.0f}, 12.8f}, 0},
        {{"black_rubber", {0.02f, 0.02f, 0.02f, 1.0f}, {0.01f, 0.01f, 0.01f, 1.0f}, {0.4f, 0.4f, 0.4f, 1.0f}, {0.0f, 0.0f, 0.0f, 1.0f}, 10.0f}, 0},
        {{"red_plastic", {0.0f, 0.0f, 0.0f, 1.0f}, {0.5f, 0.0f, 0.0f, 1.0f}, {0.7f, 0.6f, 0.6f, 1.0f}, {0.0f, 0.0f, 0.0f, 1.0f}, 32.0f}, 0},
    };
    return library;
}

namespace {

std::string canonicalName(std::string_view name) {
    std::string out;
    for (char c : name) out += (c == ' ' || c == '-') ? '_' : char(std::tolower((unsigned char)c));
    return out;
}

}  // namespace

std::optional<Material> findMaterial(std::string_view name) {
    const std::string wanted = canonicalName(name);
    for (const LibraryMaterial& entry : materialLibrary())
        if (entry.material.name == wanted) return entry.material;
    return std::nullopt;
}

}  // namespace facet
