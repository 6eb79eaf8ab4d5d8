// The options of a render, as `facet render` takes them: the flags of the image, the camera, the
// lights, the materials, the lines, shadows and blending, and what makes a scene of one loaded
// mesh with them. One definition for every front end that takes them by name: the command line,
// and the Python module, which hands its keywords over as these flags (line_width=2 is
// --line-width 2), so that the two draw the same bytes for the same options.
#pragma once

#include <compare>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <facet/facet.hpp>

#include "blend_flags.hpp"
#include "line_flags.hpp"
#include "scene_flags.hpp"
#include "shadow_flags.hpp"

namespace facet::cli {

struct RenderFlags {
    ImageFlags image;
    LightingFlags lighting;
    MaterialFlags material;
    CameraFlags camera;
    LineFlags lines;
    ShadowFlags shadows;
    BlendFlags blending;
    std::optional<float> smoothAngle;
    bool keepWinding = false;
    bool floor = false;
};

// Which of the flags: all of them, or those of the frame alone (image, lines, shadows,
// blending), for a scene made elsewhere that brings its own camera, lights and materials.
enum class FlagGroups { all, frame };

void addRenderFlags(CLI::App& app, RenderFlags& flags, FlagGroups groups = FlagGroups::all);

// The render options the parsed flags ask for (the frame's groups); `lights` are the scene's,
// whose castsShadows the shadow flags set (GL's headlight made explicit when there is none).
RenderOptions renderOptionsOf(const CLI::App& app, const RenderFlags& flags,
                              std::vector<Light>& lights);

// A mesh read as the flags say (--keep-winding), its warnings in the report.
Mesh loadModel(const std::string& path, const RenderFlags& flags, LoadReport& report);

struct PreparedRender {
    Scene scene;
    RenderOptions options;
    std::vector<std::string> advice;    // about the flags (a light without color)
    std::vector<std::string> warnings;  // about the model (rescaled, no texture coordinates)
};

// The options and lights the flags ask for: what can be refused before any file is read.
PreparedRender prepareOptions(const CLI::App& app, RenderFlags& flags);

// How a mesh is made ready to be drawn, as the flags and the shading ask: what the jobs of one
// model that ask the same can share.
struct MeshPreparation {
    bool normals = false;              // vertex normals, for smooth shading
    std::optional<float> smoothAngle;  // made anew, averaged within this angle
    auto operator<=>(const MeshPreparation&) const = default;
};
MeshPreparation meshPreparationOf(const RenderFlags& flags, const RenderOptions& options);

// The mesh rescaled if out of float's range and given the normals `preparation` asks for; what
// was done to it told in `warnings`.
Mesh prepareMesh(Mesh mesh, const MeshPreparation& preparation, std::vector<std::string>& warnings);

// The scene `facet render` draws of a prepared mesh: the material, lights and light model of
// the flags, the camera framed or placed as they say, and a floor under it with --floor. The
// mesh is drawn as it is, shared, unless the flags override its file's materials.
void prepareScene(const CLI::App& app, RenderFlags& flags, std::shared_ptr<const Mesh> mesh,
                  PreparedRender& prepared);
// The same of a mesh as it was read: prepareMesh, then the scene.
void prepareScene(const CLI::App& app, RenderFlags& flags, Mesh mesh, PreparedRender& prepared);

// The camera of a prepared scene seen from another azimuth and elevation (degrees, as the
// flags take them): as `facet render --azimuth A --elevation E` with the same other flags
// places it, floor or not.
Camera cameraFor(const RenderFlags& flags, const PreparedRender& prepared, float azimuthDeg,
                 float elevationDeg);

}  // namespace facet::cli
