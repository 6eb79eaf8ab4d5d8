#include "shadow_flags.hpp"

#include "scene_flags.hpp"

namespace facet::cli {

void addShadowFlags(CLI::App& app, ShadowFlags& f) {
    app.add_option("--shadows", f.method,
                   "Shadows from every light: map (the default; shadow maps, rasterized) or "
                   "exact (a ray per pixel and light)")
        ->expected(0, 1)
        ->type_name("[map|exact]");
    app.add_option("--no-shadow-light", f.notCasting,
                   "Light K (1 for the first --light, or the headlight) casts no shadow; "
                   "repeatable")
        ->allow_extra_args(false)
        ->check(CLI::Range(1, 1 << 20));
    app.add_option("--shadow-size", f.mapSize,
                   "Shadow map texels on a side (default: the image's longer side rounded up to a "
                   "power of two, 1024 to 8192; memory: 4 bytes a texel, a point light 6 maps)")
        ->check(CLI::Range(1, kMaxShadowMapSize));
    app.add_option("--shadow-softness", f.softness,
                   "Soften shadow map edges over a radius of R texels (percentage-closer "
                   "filtering; 0, the default, is hard)")
        ->check(finiteIn(0.0, kMaxShadowSoftness, "texels"));
}

void applyShadowFlags(const CLI::App& app, const ShadowFlags& f, RenderOptions& options,
                      std::vector<Light>& lights) {
    const bool asked = app.count("--shadows") > 0;
    for (const char* flag : {"--no-shadow-light", "--shadow-size", "--shadow-softness"})
        if (!asked && app.count(flag))
            throw UsageError(flag, "applies to shadows; give --shadows too");
    if (!asked) return;
    const ShadowMethod method =
        f.method.empty() ? ShadowMethod::map : nameValue<ShadowMethod>(f.method, "--shadows");
    if (options.shading == Shading::none)
        throw UsageError("--shadows",
                         "needs a shaded mode (flat, gouraud or phong); line drawings have none");
    if (options.samples > 1)
        throw UsageError("--samples",
                         "does not combine with --shadows yet: shadows are drawn "
                         "with one sample a pixel");
    if (method == ShadowMethod::exact)
        for (const char* flag : {"--shadow-size", "--shadow-softness"})
            if (app.count(flag))
                throw UsageError(flag, "applies to shadow maps, not to --shadows exact");
    options.shadows.method = method;
    if (f.mapSize) options.shadows.mapSize = *f.mapSize;
    if (f.softness) options.shadows.softness = *f.softness;
    if (f.notCasting.empty()) return;
    if (lights.empty()) {
        Light headlight;  // what the renderer lights an unlit scene with, made explicit
        headlight.eyeSpace = true;
        lights.push_back(headlight);
    }
    for (int k : f.notCasting) {
        if (k > int(lights.size()))
            throw UsageError("--no-shadow-light", "there is no light " + std::to_string(k) +
                                                      " (the scene has " +
                                                      std::to_string(lights.size()) + ")");
        lights[std::size_t(k) - 1].castsShadows = false;
    }
}

}  // namespace facet::cli
