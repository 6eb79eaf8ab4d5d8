// The classic modes as points in the space of choices: a line mode shades nothing and draws
// edges; a shaded mode draws no edges of its own (LineOptions may add them).
#include <facet/render.hpp>

namespace facet {
namespace {

struct Preset {
    RenderMode mode;
    Shading shading;
    EdgeSet edges;
    bool removeHidden;
};

constexpr Preset kPresets[] = {
    {RenderMode::wireframe, Shading::none, EdgeSet::all, false},
    {RenderMode::hiddenLine, Shading::none, EdgeSet::all, true},
    {RenderMode::outline, Shading::none, EdgeSet::feature, true},
    {RenderMode::flat, Shading::flat, EdgeSet::none, true},
    {RenderMode::gouraud, Shading::gouraud, EdgeSet::none, true},
    {RenderMode::phong, Shading::phong, EdgeSet::none, true},
};

}  // namespace

void applyMode(RenderOptions& options, RenderMode mode) {
    for (const Preset& p : kPresets)
        if (p.mode == mode) {
            options.shading = p.shading;
            options.lines.edges = p.edges;
            options.lines.removeHidden = p.removeHidden;
        }
}

}  // namespace facet
