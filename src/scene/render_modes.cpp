// The classic modes as points in the space of choices: a line mode shades nothing and draws
// edges; a shaded mode draws no edges of its own (LineOptions may add them).
#include <facet/render.hpp>

namespace facet {

void applyMode(RenderOptions& options, RenderMode mode) {
    LineOptions& lines = options.lines;
    lines.removeHidden = true;
    switch (mode) {
        case RenderMode::wireframe:
            options.shading = Shading::none;
            lines.edges = EdgeSet::all;
            lines.removeHidden = false;
            break;
        case RenderMode::hiddenLine:
            options.shading = Shading::none;
            lines.edges = EdgeSet::all;
            break;
        case RenderMode::outline:
            options.shading = Shading::none;
            lines.edges = EdgeSet::feature;
            break;
        case RenderMode::flat:
            options.shading = Shading::flat;
            lines.edges = EdgeSet::none;
            break;
        case RenderMode::gouraud:
            options.shading = Shading::gouraud;
            lines.edges = EdgeSet::none;
            break;
        case RenderMode::phong:
            options.shading = Shading::phong;
            lines.edges = EdgeSet::none;
            break;
    }
}

}  // namespace facet
