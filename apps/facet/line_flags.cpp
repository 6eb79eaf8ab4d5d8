#include "line_flags.hpp"

#include "scene_flags.hpp"

namespace facet::cli {

void addLineFlags(CLI::App& app, LineFlags& f) {
    app.add_option("--edges", f.edges,
                   "Edges over a shaded mode: all, feature (silhouettes, creases, borders, "
                   "material boundaries) or none")
        ->check(CLI::IsMember(allNames<EdgeSet>()))
        ->default_val("none");
    app.add_option("--hidden", f.hidden,
                   "Hidden parts of edges: off, dashed or faint (hidden-line, outline, --edges)")
        ->check(CLI::IsMember(allNames<HiddenStyle>()))
        ->default_val("off");
    app.add_option("--line-width", f.width, "Line width in pixels (fractional, antialiased)")
        ->check(finiteIn(0.05, 64.0, "pixels"))
        ->default_val(1);
    app.add_option("--line-color", f.color, "Line color R,G,B[,A] in [0,1] (default black)");
    app.add_option("--crease-angle", f.creaseAngle,
                   "Edges whose faces meet at more than DEG degrees are creases")
        ->check(finiteIn(0.0, 180.0, "degrees"))
        ->default_val(30);
    app.add_flag("--intersections", f.intersections,
                 "Also draw the lines where surfaces pass through each other");
}

void applyLineFlags(const CLI::App& app, const LineFlags& f, RenderOptions& options) {
    LineOptions& lines = options.lines;
    const bool lineMode = options.shading == Shading::none;  // a line mode chose its edges
    if (lineMode && app.count("--edges"))
        throw UsageError("--edges",
                         "line modes choose their own edges; use it with flat, "
                         "gouraud or phong");
    if (!lineMode) lines.edges = nameValue<EdgeSet>(f.edges, "--edges");
    lines.hidden = nameValue<HiddenStyle>(f.hidden, "--hidden");
    const bool decided = options.decidesVisibility();
    if (lines.hidden != HiddenStyle::off && !decided)
        throw UsageError("--hidden", lineMode
                                         ? "a wire frame hides nothing; use hidden-line or outline"
                                         : "needs --edges all or feature");
    if (f.intersections && !decided)
        throw UsageError("--intersections",
                         "needs --mode hidden-line or outline, or --edges over a shaded mode");
    lines.width = f.width;
    lines.creaseAngleDeg = f.creaseAngle;
    lines.intersections = f.intersections;
    if (!f.color.empty()) lines.color = parseColor(f.color, "--line-color");
    if (lineMode && !app.count("--background")) options.background = {1.0f, 1.0f, 1.0f, 1.0f};
}

}  // namespace facet::cli
