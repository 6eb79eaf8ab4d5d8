// The materials chart: ten spheres under an orthographic camera, so that every sphere is the
// same round shape and only the material tells them apart.
#include <facet/chart.hpp>
#include <facet/text.hpp>

#include <algorithm>
#include <cmath>
#include <memory>

#include <glm/ext/matrix_transform.hpp>

namespace facet {
namespace {

constexpr int kColumns = 5, kRows = 2;
constexpr float kCellWidth = 3.0f, kCellHeight = 3.2f;  // world units; the sphere's radius is 1
constexpr float kSphereAboveCellBottom = 2.05f;         // leaves the cell's foot for the label
constexpr float kLabelAboveCellBottom = 0.4f;

std::string displayName(std::string name) {
    std::replace(name.begin(), name.end(), '_', ' ');
    return name;
}

}  // namespace

std::vector<LibraryMaterial> demoMaterials() {
    std::vector<LibraryMaterial> demo;
    for (const LibraryMaterial& m : materialLibrary())
        if (m.demoNumber > 0) demo.push_back(m);
    std::sort(demo.begin(), demo.end(), [](const LibraryMaterial& a, const LibraryMaterial& b) {
        return a.demoNumber < b.demoNumber;
    });
    return demo;
}

Frame renderMaterialsChart(const ChartOptions& options) {
    const RenderOptions& ro = options.render;
    validateImageSize(ro.width, ro.height);
    const float aspect = float(ro.width) / float(ro.height);
    const float gridWidth = kColumns * kCellWidth, gridHeight = kRows * kCellHeight;
    const float viewHeight = std::max(gridHeight, gridWidth / aspect);

    Scene scene;
    scene.camera.projection = Projection::orthographic;
    scene.camera.eye = {0, 0, 10};
    scene.camera.target = {0, 0, 0};
    scene.camera.orthoHeight = viewHeight;
    scene.camera.near = 5.0f;
    scene.camera.far = 15.0f;
    scene.lightModel = options.lightModel;
    if (options.lights) {
        scene.lights = *options.lights;
    } else {
        Light light;  // teapots.c: directional from (0,3,3), diffuse and specular white
        light.position = {0, 3, 3, 0};
        scene.lights = {light};
    }

    auto sphere = std::make_shared<const Mesh>(makeSphere(4));
    const std::vector<LibraryMaterial> demo = demoMaterials();
    struct Label {
        std::string text;
        float x, y;  // world position of the label's center on its baseline
    };
    std::vector<Label> labels;
    for (std::size_t i = 0; i < demo.size(); ++i) {
        const int column = int(i) % kColumns, row = int(i) / kColumns;
        const float cellLeft = -0.5f * gridWidth + column * kCellWidth;
        const float cellBottom = 0.5f * gridHeight - (row + 1) * kCellHeight;
        Instance instance;
        instance.mesh = sphere;
        instance.material = demo[i].material;
        instance.model = glm::translate(glm::mat4(1.0f), {cellLeft + 0.5f * kCellWidth,
                                                          cellBottom + kSphereAboveCellBottom, 0});
        scene.instances.push_back(instance);
        std::string text = std::to_string(demo[i].demoNumber);
        if (options.labels) text += "  " + displayName(demo[i].material.name);
        labels.push_back({text, cellLeft + 0.5f * kCellWidth, cellBottom + kLabelAboveCellBottom});
    }

    Frame frame = render(scene, ro);
    const float pixelsPerUnit = float(ro.height) / viewHeight;
    const int textHeight = std::max(8, int(std::lround(0.32f * pixelsPerUnit)));
    const glm::vec4& bg = ro.background;
    const float luminance = 0.2126f * bg.r + 0.7152f * bg.g + 0.0722f * bg.b;
    const glm::vec4 ink = luminance > 0.5f ? glm::vec4(0, 0, 0, 1) : glm::vec4(1, 1, 1, 1);
    for (const Label& label : labels) {
        const int cx = int(std::lround(0.5f * ro.width + label.x * pixelsPerUnit));
        const int baseline = int(std::lround(0.5f * ro.height - label.y * pixelsPerUnit));
        drawText(frame, label.text, cx - textWidth(label.text, textHeight) / 2, baseline,
                 textHeight, ink);
    }
    return frame;
}

}  // namespace facet
