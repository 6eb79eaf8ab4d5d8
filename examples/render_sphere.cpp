// libfacet in a dozen lines: a gold sphere under one light, written as sphere.png.
// (The README shows this file; the build compiles it, so it stays true.)
#include <facet/facet.hpp>

#include <memory>

int main() {
    facet::Scene scene;
    auto sphere = std::make_shared<const facet::Mesh>(facet::makeSphere(4));
    scene.instances.push_back({sphere, glm::mat4(1.0f), facet::findMaterial("gold")});
    facet::Light light;
    light.position = {1, 2, 3, 0};  // directional, from the upper right front (world space)
    scene.lights = {light};
    facet::frameSphere(scene.camera, scene.boundingSphere(), facet::orbitDirection(30, 20),
                       4.0f / 3.0f);

    facet::RenderOptions options;
    options.width = 640;
    options.height = 480;
    options.shading = facet::Shading::phong;
    const facet::Frame frame = facet::render(scene, options);
    facet::writeFileAtomically("sphere.png", facet::encodePng(frame, false));
}
