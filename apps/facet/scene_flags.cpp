#include "scene_flags.hpp"

#include "errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>

#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

namespace facet::cli {
namespace {

glm::vec3 vec3Of(const std::vector<float>& v) {
    return {v[0], v[1], v[2]};
}
glm::vec4 colorOf(const std::vector<float>& v) {
    return {v[0], v[1], v[2], v.size() > 3 ? v[3] : 1.0f};
}

void checkUnit(const glm::vec4& c, const std::string& flag) {
    for (int k = 0; k < 4; ++k)
        if (c[k] < 0.0f || c[k] > 1.0f)
            throw UsageError(flag, "color components must lie in [0, 1]");
}

// The number a flag's text holds, if it is one: strtod's reading of the whole text.
std::optional<double> numberIn(const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size()) return std::nullopt;
    return v;
}

// A bound as a user would write it: 64, 0.05, 1e+06.
std::string boundText(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

}  // namespace

CLI::Validator finiteIn(double min, double max, const std::string& unit) {
    const std::string range =
        "[" + boundText(min) + ", " + boundText(max) + "]" + (unit.empty() ? "" : " " + unit);
    return CLI::Validator(
        [min, max, range](std::string& text) -> std::string {
            const std::optional<double> v = numberIn(text);
            if (!v || !std::isfinite(*v)) return "'" + text + "' is not a finite number";
            if (*v < min || *v > max) return "'" + text + "' is outside " + range;
            return "";
        },
        "NUMBER in " + range);
}

CLI::Validator finitePositive() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            const std::optional<double> v = numberIn(text);
            if (!v || !std::isfinite(*v)) return "'" + text + "' is not a finite number";
            if (!(*v > 0.0)) return "'" + text + "' is not above 0";
            if (*v > 1e30) return "'" + text + "' is beyond 1e30";
            return "";
        },
        "POSITIVE NUMBER");
}

glm::vec4 parseColor(const std::string& text, const std::string& flag) {
    const glm::vec4 color = colorOf(parseNumbers(text, 3, 4, flag));
    checkUnit(color, flag);
    return color;
}

std::vector<float> parseNumbers(const std::string& text, std::size_t minCount, std::size_t maxCount,
                                const std::string& flag) {
    std::vector<float> values;
    std::stringstream in(text);
    std::string part;
    while (std::getline(in, part, ',')) {
        std::size_t used = 0;
        float v = 0.0f;
        try {
            v = std::stof(part, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        while (used < part.size() && std::isspace((unsigned char)part[used])) ++used;
        if (part.empty() || used != part.size() || !std::isfinite(v))
            throw UsageError(flag, "'" + text + "' is not a list of numbers");
        values.push_back(v);
    }
    if (!text.empty() && text.back() == ',')
        throw UsageError(flag, "'" + text + "' ends with a comma");
    if (values.size() < minCount || values.size() > maxCount) {
        const std::string want = minCount == maxCount
                                     ? std::to_string(minCount)
                                     : std::to_string(minCount) + " or " + std::to_string(maxCount);
        throw UsageError(flag, "expects " + want + " comma-separated numbers, got '" + text + "'");
    }
    return values;
}

std::string extensionOf(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
    return extension;
}

OutputFormat outputFormat(const std::string& output) {
    const std::string extension = extensionOf(output);
    if (extension == ".svg") return OutputFormat::svg;
    if (output != "-" && extension != ".png")
        throw UsageError("-o", "'" + output +
                                   "': facet writes PNG (.png, or - for standard output) or "
                                   "SVG (.svg, line drawings)");
    return OutputFormat::png;
}

void requirePngOutput(const std::string& output) {
    if (output != "-" && extensionOf(output) != ".png")
        throw UsageError("-o",
                         "'" + output + "': facet writes PNG (.png, or - for standard output)");
}

void addImageFlags(CLI::App& app, ImageFlags& f, const std::string& defaultSize,
                   const std::string& defaultBackground) {
    f.size = defaultSize;
    f.background = defaultBackground;
    app.add_option("--size", f.size, "Image size WxH, 1 to 16384 a side")->default_val(defaultSize);
    app.add_option("--mode", f.mode,
                   "Lines: wireframe, hidden-line, outline; shading: flat, gouraud (GL_SMOOTH), "
                   "phong (per pixel)")
        ->check(CLI::IsMember(allNames<RenderMode>()))
        ->default_val("gouraud");
    app.add_option("--flat-at", f.flatAt,
                   "Where flat mode lights a face: vertex (GL_FLAT's provoking vertex) or centroid")
        ->check(CLI::IsMember(allNames<FlatLighting>()))
        ->default_val("vertex");
    app.add_flag("--cull", f.cull, "Cull back faces (counter-clockwise is front, as in GL)");
    app.add_option("--background", f.background,
                   "Background R,G,B[,A] in [0,1]; A = 0 gives a transparent PNG")
        ->default_val(defaultBackground);
    app.add_option("--samples", f.samples,
                   "Multisampling of shaded surfaces: 1 (GL's aliased default), 2, 4, 8 or 16 "
                   "samples a pixel (4 is GL_MULTISAMPLE's usual); lines are antialiased anyway")
        ->check(CLI::IsMember({1, 2, 4, 8, 16}))
        ->default_val(1);
    app.add_flag("--no-vertex-colors", f.noVertexColors,
                 "Light the model with its materials alone, not its vertex colors (which are "
                 "otherwise its ambient and diffuse, as GL_COLOR_MATERIAL makes them)");
    app.add_flag("--no-textures", f.noTextures,
                 "Draw the model's materials without their texture images");
    app.add_option("--texture-filter", f.textureFilter,
                   "Texture filtering: nearest, linear (bilinear) or trilinear (mipmapped); "
                   "default: as the file's sampler says, else trilinear")
        ->check(CLI::IsMember(allNames<TextureFilter>()));
    app.add_option("--png-level", f.pngLevel,
                   "PNG compression: 0 stores, 1-2 fast (ISA-L's igzip), 3-9 smaller and slower "
                   "(libdeflate), 9 smallest")
        ->check(CLI::Range(0, 9))
        ->default_val(kDefaultPngLevel);
    app.add_option("--threads", f.threads, "Render threads (default: every core)")
        ->check(CLI::Range(1, 1024));
}

void addLightingFlags(CLI::App& app, LightingFlags& f) {
    app.add_option(
           "--light", f.light,
           "Add a light at X,Y,Z,W in world space (W = 1 point, W = 0 directional); repeatable")
        ->allow_extra_args(false)
        ->type_name("X,Y,Z,W");
    app.add_option("--light-ambient", f.lightAmbient, "Ambient R,G,B of the --light before it")
        ->allow_extra_args(false);
    app.add_option("--light-diffuse", f.lightDiffuse, "Diffuse R,G,B of the --light before it")
        ->allow_extra_args(false);
    app.add_option("--light-specular", f.lightSpecular, "Specular R,G,B of the --light before it")
        ->allow_extra_args(false);
    app.add_option("--attenuation", f.attenuation,
                   "Constant, linear, quadratic attenuation C,L,Q of the --light before it")
        ->allow_extra_args(false);
    app.add_option("--spot", f.spot,
                   "Spot cone DX,DY,DZ,CUTOFF[,EXPONENT] of the --light before it")
        ->allow_extra_args(false);
    app.add_option("--ambient", f.ambient,
                   "The scene's ambient light R,G,B (GL default 0.2,0.2,0.2)");
    app.add_option("--specular", f.specular,
                   "Highlight model: blinn (OpenGL's N·H, default) or phong (the lecture's V·R)")
        ->check(CLI::IsMember(allNames<SpecularModel>()))
        ->default_val("blinn");
    app.add_flag("--local-viewer", f.localViewer,
                 "Local viewer (GL_LIGHT_MODEL_LOCAL_VIEWER) instead of V = (0,0,1)");
    app.add_flag("--two-sided", f.twoSided,
                 "Two-sided lighting: back faces lit with reversed normals");
}

void addMaterialFlags(CLI::App& app, MaterialFlags& f) {
    app.add_option("--material", f.name,
                   "A material of the library (see 'facet materials --list')");
    app.add_option("--ka", f.ka, "Ambient R,G,B[,A] (overrides the material's)");
    app.add_option("--kd", f.kd, "Diffuse R,G,B[,A]");
    app.add_option("--ks", f.ks, "Specular R,G,B[,A]");
    app.add_option("--ke", f.ke, "Emission R,G,B[,A]");
    app.add_option("--shininess", f.shininess, "Shininess exponent in [0, 128]")
        ->check(finiteIn(0.0, 128.0));
    app.add_option("--texture", f.texture,
                   "A PNG or JPEG image for every material, mapped by the model's texture "
                   "coordinates (a PLY's u,v), in place of the file's own");
    app.add_option("--alpha", f.alpha,
                   "Every material's alpha (GL's diffuse alpha), 0 to 1: below 1 translucent")
        ->check(finiteIn(0.0, 1.0));
}

void addCameraFlags(CLI::App& app, CameraFlags& f) {
    app.add_option("--eye", f.eye, "Eye position X,Y,Z (default: framed automatically)");
    app.add_option("--target", f.target,
                   "Point looked at X,Y,Z (default: the center of the bounds)");
    app.add_option("--up", f.up, "Up vector X,Y,Z")->default_val("0,1,0");
    app.add_option("--fov", f.fov, "Vertical field of view in degrees")
        ->check(finiteIn(0.1, 179.0, "degrees"))
        ->default_val(30);
    app.add_option("--near", f.near, "Near plane distance")->check(finitePositive());
    app.add_option("--far", f.far, "Far plane distance")->check(finitePositive());
    app.add_flag("--ortho", f.ortho, "Orthographic projection (glOrtho) instead of perspective");
    app.add_option("--azimuth", f.azimuth, "Orbit the eye about the up axis by DEG (0 = from +Z)")
        ->check(finiteIn(-36000.0, 36000.0, "degrees"))
        ->default_val(0);
    app.add_option("--elevation", f.elevation, "Raise the eye above the horizon by DEG")
        ->check(finiteIn(-89.9, 89.9, "degrees"))
        ->default_val(0);
}

RenderOptions makeRenderOptions(const ImageFlags& f) {
    RenderOptions o;
    int w = 0, h = 0;
    char x = 0, extra = 0;
    std::stringstream in(f.size);
    if (!(in >> w >> x >> h) || (x != 'x' && x != 'X') || (in >> extra))
        throw UsageError("--size", "expects WxH, e.g. 800x600, got '" + f.size + "'");
    try {
        validateImageSize(w, h);
    } catch (const Error& e) {
        throw UsageError("--size", e.problem());
    }
    o.width = w;
    o.height = h;
    applyMode(o, nameValue<RenderMode>(f.mode, "--mode"));
    o.flatLighting = nameValue<FlatLighting>(f.flatAt, "--flat-at");
    o.cullBackFaces = f.cull;
    o.background = parseColor(f.background, "--background");
    o.threads = f.threads;
    if (f.samples > 1 && o.shading == Shading::none)
        throw UsageError("--samples",
                         "applies to shaded modes (flat, gouraud or phong); a line drawing's "
                         "lines are antialiased by their coverage");
    o.samples = f.samples;
    if (f.noVertexColors && o.shading == Shading::none)
        throw UsageError("--no-vertex-colors",
                         "applies to shaded modes (flat, gouraud or phong); a line drawing lights "
                         "nothing");
    o.vertexColors = !f.noVertexColors;
    if ((f.noTextures || !f.textureFilter.empty()) && o.shading == Shading::none)
        throw UsageError(f.noTextures ? "--no-textures" : "--texture-filter",
                         "applies to shaded modes (flat, gouraud or phong); a line drawing draws "
                         "no texture");
    o.textures = !f.noTextures;
    if (!f.textureFilter.empty())
        o.textureFilter = nameValue<TextureFilter>(f.textureFilter, "--texture-filter");
    return o;
}

std::vector<Light> makeLights(const CLI::App& app, const LightingFlags& f,
                              std::vector<std::string>& warnings) {
    std::vector<Light> lights;
    std::map<std::string, std::size_t> used;  // how many values of each flag are consumed
    for (const CLI::Option* option : app.parse_order()) {
        const std::string name = option->get_name();
        const std::vector<std::string>* values = name == "--light"            ? &f.light
                                                 : name == "--light-ambient"  ? &f.lightAmbient
                                                 : name == "--light-diffuse"  ? &f.lightDiffuse
                                                 : name == "--light-specular" ? &f.lightSpecular
                                                 : name == "--attenuation"    ? &f.attenuation
                                                 : name == "--spot"           ? &f.spot
                                                                              : nullptr;
        if (!values) continue;
        const std::string& text = (*values)[used[name]++];
        // The light as this flag leaves it, checked by the library's rules.
        auto check = [&name](const Light& light) {
            try {
                validateLight(light);
            } catch (const Error& e) {
                throw UsageError(name, e.problem());
            }
        };
        if (name == "--light") {
            const std::vector<float> p = parseNumbers(text, 4, 4, name);
            Light light;
            light.position = {p[0], p[1], p[2], p[3]};
            check(light);
            if (!lights.empty())
                light.diffuse = light.specular = {0, 0, 0, 1};  // GL: only LIGHT0 is white
            lights.push_back(light);
            continue;
        }
        if (lights.empty())
            throw UsageError(name, "applies to the --light before it; give --light first");
        Light& light = lights.back();
        if (name == "--attenuation") {
            const std::vector<float> k = parseNumbers(text, 3, 3, name);
            light.constantAttenuation = k[0], light.linearAttenuation = k[1],
            light.quadraticAttenuation = k[2];
            check(light);
        } else if (name == "--spot") {
            const std::vector<float> s = parseNumbers(text, 4, 5, name);
            light.spotDirection = {s[0], s[1], s[2]};
            light.spotCutoff = s[3];
            light.spotExponent = s.size() > 4 ? s[4] : 0.0f;
            check(light);
        } else {
            const glm::vec4 c = colorOf(parseNumbers(text, 3, 4, name));
            (name == "--light-ambient"   ? light.ambient
             : name == "--light-diffuse" ? light.diffuse
                                         : light.specular) = c;
        }
    }
    for (std::size_t i = 1; i < lights.size(); ++i) {
        const Light& l = lights[i];
        if (glm::vec3(l.ambient + l.diffuse + l.specular) == glm::vec3(0.0f))
            warnings.push_back(
                "light " + std::to_string(i + 1) +
                " has no color (OpenGL's default for lights after the first); give it "
                "--light-diffuse and --light-specular");
    }
    return lights;
}

LightModel makeLightModel(const LightingFlags& f) {
    LightModel model;
    if (!f.ambient.empty()) {
        model.ambient = colorOf(parseNumbers(f.ambient, 3, 4, "--ambient"));
    }
    model.localViewer = f.localViewer;
    model.twoSided = f.twoSided;
    model.specular = nameValue<SpecularModel>(f.specular, "--specular");
    return model;
}

std::optional<Material> makeMaterial(const MaterialFlags& f, std::vector<Material>& fileMaterials) {
    std::optional<Material> chosen;
    std::shared_ptr<const Texture> texture;
    if (!f.texture.empty()) {
        try {
            texture = loadTexture(f.texture);
        } catch (const Error& e) {
            throw UsageError("--texture", e.what());
        }
    }
    if (!f.name.empty()) {
        chosen = findMaterial(f.name);
        if (!chosen)
            throw UsageError("--material",
                             "unknown material '" + f.name + "' (see 'facet materials --list')");
    }
    auto apply = [&](Material& m) {
        const std::pair<const std::string*, glm::vec4*> colors[] = {
            {&f.ka, &m.ambient}, {&f.kd, &m.diffuse}, {&f.ks, &m.specular}, {&f.ke, &m.emission}};
        const char* names[] = {"--ka", "--kd", "--ks", "--ke"};
        for (int i = 0; i < 4; ++i) {
            if (colors[i].first->empty()) continue;
            *colors[i].second = colorOf(parseNumbers(*colors[i].first, 3, 4, names[i]));
        }
        if (f.shininess) m.shininess = *f.shininess;
        if (f.alpha) m.diffuse.a = *f.alpha;
        if (texture) m.texture = texture;
    };
    if (chosen) {
        apply(*chosen);
    } else if (overridesMaterials(f)) {
        for (Material& m : fileMaterials) apply(m);
    }
    return chosen;
}

bool overridesMaterials(const MaterialFlags& f) {
    return !f.ka.empty() || !f.kd.empty() || !f.ks.empty() || !f.ke.empty() || f.shininess ||
           f.alpha || !f.texture.empty();
}

Camera makeCamera(const CameraFlags& f, const Scene& scene, float aspect) {
    Camera camera;
    camera.projection = f.ortho ? Projection::orthographic : Projection::perspective;
    camera.fovY = f.fov;
    ViewRequest request;
    request.up = vec3Of(parseNumbers(f.up, 3, 3, "--up"));
    if (!f.eye.empty()) request.eye = vec3Of(parseNumbers(f.eye, 3, 3, "--eye"));
    request.azimuthDeg = f.azimuth;
    request.elevationDeg = f.elevation;
    // Not asked for a view: the default one, unless it would see the model edge-on.
    const Bounds bounds = scene.bounds();
    if (!f.viewGiven) avoidEdgeOnView(request, bounds);
    const glm::vec3 target =
        f.target.empty() ? bounds.center() : vec3Of(parseNumbers(f.target, 3, 3, "--target"));
    // The sphere around the target that holds the model: framed whole, or hugged by near and far.
    try {
        aimCamera(camera, scene.boundingSphere(target), request, aspect);
    } catch (const Error& e) {
        throw UsageError("", describe(e));  // a view the flags ask for that cannot be aimed
    }
    if (f.near) camera.near = *f.near;
    if (f.far) camera.far = *f.far;
    try {
        validateCamera(camera);
    } catch (const Error& e) {
        throw UsageError("", describe(e));
    }
    // Window depth is a float in [0, 1]: past this ratio the far part of the view falls into a
    // handful of depth values (at 1e9 all of it is 1.0, the cleared depth, and nothing is
    // drawn).
    constexpr double kMaxDepthRatio = 1e6;
    if ((f.near || f.far) && double(camera.far) / camera.near > kMaxDepthRatio) {
        std::ostringstream ratio;
        ratio.precision(3);
        ratio << double(camera.far) / camera.near;
        throw UsageError(f.near ? "--near" : "--far",
                         "the far plane is " + ratio.str() +
                             " times as far as the near plane; depth tells surfaces apart up to " +
                             boundText(kMaxDepthRatio) + " (raise --near or lower --far)");
    }
    return camera;
}

}  // namespace facet::cli
