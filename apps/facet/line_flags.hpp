// The flags of line drawing: which edges, how hidden parts look, and the stroke.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include <facet/facet.hpp>

namespace facet::cli {

struct LineFlags {
    std::string edges = "none";
    std::string hidden = "off";
    float width = 1.0f;
    std::string color;
    float creaseAngle = 30.0f;
    bool intersections = false;
};

void addLineFlags(CLI::App& app, LineFlags& flags);

// Fills options.lines from the flags and refuses combinations that mean nothing (hidden parts
// of a wire frame, --edges on a line mode). A line drawing is black on white unless the user
// gave --background or --line-color; lines over shading are black.
void applyLineFlags(const CLI::App& app, const LineFlags& flags, RenderOptions& options);

}  // namespace facet::cli
