// The flags of shadows: which method, which lights cast, the maps' size and softness.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <facet/facet.hpp>

namespace facet::cli {

struct ShadowFlags {
    std::string method;           // "" with a bare --shadows: map
    std::vector<int> notCasting;  // --no-shadow-light K, counted from 1
    std::optional<int> mapSize;
    std::optional<float> softness;
};

void addShadowFlags(CLI::App& app, ShadowFlags& flags);

// Fills options.shadows, and each light's castsShadows (no --light: GL's headlight, made
// explicit), from the flags; refuses shadows without shading, a light that is not there, and
// map settings without maps.
void applyShadowFlags(const CLI::App& app, const ShadowFlags& flags, RenderOptions& options,
                      std::vector<Light>& lights);

}  // namespace facet::cli
