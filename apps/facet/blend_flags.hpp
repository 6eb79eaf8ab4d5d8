// The flags of translucent surfaces: what the alpha channel holds, or no blending at all.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include <facet/facet.hpp>

namespace facet::cli {

struct BlendFlags {
    std::string alphaMode;
    bool opaque = false;
};

void addBlendFlags(CLI::App& app, BlendFlags& flags);

// Fills options.blending from the flags; refuses them without shaded surfaces.
void applyBlendFlags(const CLI::App& app, const BlendFlags& flags, RenderOptions& options);

}  // namespace facet::cli
