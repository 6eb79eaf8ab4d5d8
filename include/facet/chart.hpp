// The lecture's materials demo: the ten classic materials, one sphere each, in a 5×2 grid
// numbered 1–10 in the demo's order and labelled with their names (or not, for the quiz).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <facet/light.hpp>
#include <facet/render.hpp>

namespace facet {

struct ChartOptions {
    RenderOptions render;  // size, mode, threads; width and height are the whole chart's
    bool labels = true;    // false for the quiz: numbers only
    // The lighting; unset, the tables' own: one white directional light from the upper front
    // (teapots.c's (0,3,3,0)), scene ambient 0.2, infinite viewer, Blinn specular.
    std::optional<std::vector<Light>> lights;
    LightModel lightModel;
};

// The ten demo materials in demo order (1 bronze … 10 slate).
std::vector<LibraryMaterial> demoMaterials();

Frame renderMaterialsChart(const ChartOptions& options);

}  // namespace facet
