// facet materials: the material library, and the lecture's materials chart.
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>

#include <facet/chart.hpp>

#include "commands.hpp"
#include "scene_flags.hpp"

namespace facet::cli {
namespace {

struct MaterialsFlags {
    std::string output;
    bool list = false;
    bool quiz = false;
    ImageFlags image;
    LightingFlags lighting;
};

void printLibrary() {
    std::cout << std::left << std::setw(17) << "name" << std::setw(6) << "demo"
              << "ambient | diffuse | specular (RGBA), shininess (GL 0-128)\n";
    auto rgba = [](const glm::vec4& c) {
        std::ostringstream s;
        s << c.r << "," << c.g << "," << c.b << "," << c.a;
        return s.str();
    };
    for (const LibraryMaterial& m : materialLibrary()) {
        std::cout << std::left << std::setw(17) << m.material.name << std::setw(6)
                  << (m.demoNumber ? std::to_string(m.demoNumber) : "-") << rgba(m.material.ambient)
                  << " | " << rgba(m.material.diffuse) << " | " << rgba(m.material.specular) << ", "
                  << m.material.shininess << "\n";
    }
}

int runMaterials(const CLI::App& command, MaterialsFlags& f) {
    if (f.list) {
        printLibrary();
        if (f.output.empty()) return 0;
    }
    if (f.output.empty()) throw UsageError("-o", "give -o CHART.png to draw the chart, or --list");
    requirePngOutput(f.output);
    ChartOptions options;
    options.render = makeRenderOptions(f.image);
    options.labels = !f.quiz;
    std::vector<std::string> advice;
    if (!f.lighting.light.empty()) options.lights = makeLights(command, f.lighting, advice);
    for (const std::string& w : advice) std::cerr << "facet: warning: " << w << "\n";
    options.lightModel = makeLightModel(f.lighting);
    const Frame frame = renderMaterialsChart(options);
    writeFileAtomically(f.output,
                        encodePng(frame, options.render.background.a < 1.0f, f.image.pngLevel));
    if (f.quiz) {
        for (const LibraryMaterial& m : demoMaterials()) {
            std::string name = m.material.name;
            std::replace(name.begin(), name.end(), '_', ' ');
            // The key goes to standard error when the chart itself goes to standard output.
            (f.output == "-" ? std::cerr : std::cout) << m.demoNumber << " " << name << "\n";
        }
    }
    return 0;
}

}  // namespace

Run addMaterialsCommand(CLI::App& app) {
    auto flags = std::make_shared<MaterialsFlags>();
    CLI::App* command = app.add_subcommand(
        "materials",
        "List the material library, or draw the lecture's chart of its ten classic materials");
    command->add_option("-o,--output", flags->output,
                        "The chart PNG to write, or - for standard output");
    command->add_flag("--list", flags->list,
                      "Print the library: name, demo number, colors, shininess");
    command->add_flag("--quiz", flags->quiz,
                      "Leave the names off the chart; print the answer key (N name a line)");
    // A mid-dark gray, so that black plastic still shows against it.
    addImageFlags(*command, flags->image, "1250x540", "0.3,0.3,0.3,1");
    addLightingFlags(*command, flags->lighting);
    return [command, flags] { return runMaterials(*command, *flags); };
}

}  // namespace facet::cli
