#include "render_flags.hpp"

#include <cstdio>
#include <memory>

#include <glm/geometric.hpp>

namespace facet::cli {
namespace {

// A model too large or too small for the single-precision pipeline (its squares and products
// leave float's range, or it is framed as a speck) is moved, in double, to 2 units across
// about its center: "" when it needs no rescaling, else what was done, for a warning. Past
// 1e18 units the view matrix overflows and below 1e-7 the framing's floor swallows it, each
// once a silent blank image.
std::string rescaleIfOutOfRange(Mesh& mesh) {
    if (mesh.positions.empty()) return "";
    glm::dvec3 lo(mesh.positions.front()), hi(lo);
    for (const glm::vec3& p : mesh.positions)
        lo = glm::min(lo, glm::dvec3(p)), hi = glm::max(hi, glm::dvec3(p));
    const glm::dvec3 center = 0.5 * (lo + hi);
    double radius = 0;
    for (const glm::vec3& p : mesh.positions)
        radius = std::max(radius, glm::length(glm::dvec3(p) - center));
    const double farthest = std::max(glm::length(lo), glm::length(hi));
    if (radius == 0 || (radius >= 1e-6 && farthest <= 1e17)) return "";
    for (glm::vec3& p : mesh.positions) p = glm::vec3((glm::dvec3(p) - center) / radius);
    ++mesh.version;
    char across[32];
    std::snprintf(across, sizeof across, "%.3g", 2 * radius);
    return std::string("the model is ") + across +
           " units across, beyond what facet's single-precision pipeline frames (1e-6 to "
           "1e17): drawn scaled to 2 units about its center, the units --eye, --target, "
           "--near, --far and light positions are taken in";
}

// The camera the flags place (with `camera` for their camera flags) for the scene's model, its
// first instance; with a floor, the depth range reaches over it too.
Camera placeCamera(const CameraFlags& camera, const Scene& scene, bool floor, float aspect) {
    Scene model;
    model.instances = {scene.instances.front()};
    Camera placed = makeCamera(camera, model, aspect);
    if (floor && !camera.near && !camera.far) {
        const float height = placed.orthoHeight;
        fitDepthRange(placed, scene.boundingSphere(), aspect);
        placed.orthoHeight = height;
    }
    return placed;
}

}  // namespace

void addRenderFlags(CLI::App& app, RenderFlags& f, FlagGroups groups) {
    addImageFlags(app, f.image, "800x600", "0,0,0,1");
    app.get_option("--size")->description(
        "Image size WxH, 1 to 16384 a side. Memory: 8 bytes a pixel for shaded images, 16 with "
        "hidden lines, up to 16.8 megapixels (4096x4096: 145 or 280 MB); a larger image is "
        "drawn in bands of that size and written as it is drawn (16384x16384: 145 to 350 MB, "
        "8 to 10 s on 2 cores)");
    if (groups == FlagGroups::all) {
        addCameraFlags(app, f.camera);
        addLightingFlags(app, f.lighting);
        addMaterialFlags(app, f.material);
    }
    addLineFlags(app, f.lines);
    addShadowFlags(app, f.shadows);
    addBlendFlags(app, f.blending);
    if (groups == FlagGroups::frame) return;
    app.add_option("--smooth-angle", f.smoothAngle,
                   "Recompute normals, averaging only across edges flatter than DEG degrees")
        ->check(finiteIn(0.0, 180.0, "degrees"));
    app.add_flag("--floor", f.floor,
                 "Stand the model on a floor (a square 4 bounding radii across, "
                 "perpendicular to --up, under its lowest point): for its shadows to fall "
                 "on");
    app.add_flag("--keep-winding", f.keepWinding,
                 "Keep the file's winding and normals as they are (by default a closed "
                 "surface wound inside out, and normals pointing into it, are turned)");
}

RenderOptions renderOptionsOf(const CLI::App& app, const RenderFlags& f,
                              std::vector<Light>& lights) {
    RenderOptions options = makeRenderOptions(f.image);  // refuses absurd sizes before any work
    applyLineFlags(app, f.lines, options);
    applyShadowFlags(app, f.shadows, options, lights);
    applyBlendFlags(app, f.blending, options);
    return options;
}

Mesh loadModel(const std::string& path, const RenderFlags& f, LoadReport& report) {
    LoadOptions options;
    options.orient = !f.keepWinding;
    return loadMesh(path, &report, options);
}

PreparedRender prepareOptions(const CLI::App& app, RenderFlags& f) {
    PreparedRender prepared;
    prepared.scene.lights = makeLights(app, f.lighting, prepared.advice);
    prepared.options = renderOptionsOf(app, f, prepared.scene.lights);
    prepared.scene.lightModel = makeLightModel(f.lighting);
    return prepared;
}

MeshPreparation meshPreparationOf(const RenderFlags& f, const RenderOptions& options) {
    // Only smooth shading reads vertex normals: line drawings light nothing, and flat shading
    // lights each face by its own normal.
    MeshPreparation preparation;
    preparation.normals = options.shading == Shading::gouraud || options.shading == Shading::phong;
    if (preparation.normals) preparation.smoothAngle = f.smoothAngle;
    return preparation;
}

Mesh prepareMesh(Mesh mesh, const MeshPreparation& preparation,
                 std::vector<std::string>& warnings) {
    if (std::string rescaled = rescaleIfOutOfRange(mesh); !rescaled.empty())
        warnings.push_back(std::move(rescaled));
    NormalOptions normalOptions;
    if (preparation.smoothAngle) normalOptions = {true, *preparation.smoothAngle};
    if (preparation.normals) prepareNormals(mesh, normalOptions);
    return mesh;
}

void prepareScene(const CLI::App& app, RenderFlags& f, std::shared_ptr<const Mesh> mesh,
                  PreparedRender& prepared) {
    std::vector<std::string>& warnings = prepared.warnings;
    const RenderOptions& options = prepared.options;
    const float aspect = float(options.width) / float(options.height);
    Scene& scene = prepared.scene;
    Instance instance;
    std::vector<Material> materials = mesh->materials;
    instance.material = makeMaterial(f.material, materials);
    if (!instance.material && overridesMaterials(f.material)) {
        // The file's own materials changed for this job alone: a mesh of its own.
        auto own = std::make_shared<Mesh>(*mesh);
        own->materials = std::move(materials);
        mesh = std::move(own);
    }
    if (!f.material.texture.empty() && mesh->uvs.empty())
        warnings.push_back("has no texture coordinates, so --texture is not drawn");
    instance.mesh = std::move(mesh);
    scene.instances.push_back(instance);
    f.camera.viewGiven = app.count("--eye") || app.count("--azimuth") || app.count("--elevation");
    // The floor under the model as the camera's up sees it, framed as the model alone.
    if (f.floor)
        scene.instances.push_back(floorUnder(scene, makeCamera(f.camera, scene, aspect).up));
    scene.camera = placeCamera(f.camera, scene, f.floor, aspect);
}

void prepareScene(const CLI::App& app, RenderFlags& f, Mesh mesh, PreparedRender& prepared) {
    mesh = prepareMesh(std::move(mesh), meshPreparationOf(f, prepared.options), prepared.warnings);
    prepareScene(app, f, std::make_shared<const Mesh>(std::move(mesh)), prepared);
}

Camera cameraFor(const RenderFlags& f, const PreparedRender& prepared, float azimuthDeg,
                 float elevationDeg) {
    CameraFlags camera = f.camera;
    camera.azimuth = azimuthDeg;
    camera.elevation = elevationDeg;
    camera.viewGiven = true;
    const float aspect = float(prepared.options.width) / float(prepared.options.height);
    return placeCamera(camera, prepared.scene, f.floor, aspect);
}

}  // namespace facet::cli
