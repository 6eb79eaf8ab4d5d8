#include "blend_flags.hpp"

#include "scene_flags.hpp"

namespace facet::cli {

void addBlendFlags(CLI::App& app, BlendFlags& f) {
    app.add_option("--alpha-mode", f.alphaMode,
                   "The alpha channel where translucent surfaces are: compositing (the default: "
                   "As + Ad(1-As), the straight alpha of the surfaces over what is behind) or gl "
                   "(As*As + Ad(1-As), what GL's blend function writes)")
        ->check(CLI::IsMember(allNames<AlphaChannel>()));
    app.add_flag("--opaque", f.opaque,
                 "Draw translucent materials opaque, as GL does without GL_BLEND");
}

void applyBlendFlags(const CLI::App& app, const BlendFlags& f, RenderOptions& options) {
    for (const char* flag : {"--alpha-mode", "--opaque"})
        if (app.count(flag) && options.shading == Shading::none)
            throw UsageError(flag,
                             "applies to shaded modes (flat, gouraud or phong); line drawings "
                             "draw no translucent surface");
    if (app.count("--alpha-mode") && f.opaque)
        throw UsageError("--alpha-mode", "has nothing to write with --opaque");
    options.blending.enabled = !f.opaque;
    if (!f.alphaMode.empty())
        options.blending.alphaChannel = nameValue<AlphaChannel>(f.alphaMode, "--alpha-mode");
}

}  // namespace facet::cli
