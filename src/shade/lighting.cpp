#include "shade/lighting.hpp"

#include <glm/trigonometric.hpp>

namespace facet::shade {

Lighting makeLighting(const std::vector<Light>& lights, const LightModel& model,
                      const glm::mat4& view) {
    Lighting lighting;
    makeLighting(lights, model, view, lighting);
    return lighting;
}

void makeLighting(const std::vector<Light>& lights, const LightModel& model, const glm::mat4& view,
                  Lighting& lighting) {
    lighting.sceneAmbient = glm::vec3(model.ambient);
    lighting.localViewer = model.localViewer;
    lighting.specularModel = model.specular;
    lighting.lights.clear();
    auto add = [&](const Light& light) {
        const glm::mat4 toEye = light.eyeSpace ? glm::mat4(1.0f) : view;
        EyeLight e;
        const glm::vec4 p = toEye * light.position;
        e.positional = light.position.w != 0.0f;
        e.position = e.positional ? glm::vec3(p) / p.w : glm::normalize(glm::vec3(p));
        e.ambient = glm::vec3(light.ambient);
        e.diffuse = glm::vec3(light.diffuse);
        e.specular = glm::vec3(light.specular);
        // GL transforms the spot direction by the upper 3×3 of the modelview.
        e.spotDirection = glm::normalize(glm::mat3(toEye) * light.spotDirection);
        e.spot = light.spotCutoff != 180.0f;
        e.spotCosCutoff = std::cos(glm::radians(light.spotCutoff));
        e.spotExponent = light.spotExponent;
        e.k0 = light.constantAttenuation;
        e.k1 = light.linearAttenuation;
        e.k2 = light.quadraticAttenuation;
        e.castsShadows = light.castsShadows;
        lighting.lights.push_back(e);
    };
    if (lights.empty()) {
        Light headlight;  // GL's LIGHT0: position (0,0,1,0) in eye space, white
        headlight.eyeSpace = true;
        add(headlight);
    }
    for (const Light& light : lights) add(light);
}

SurfaceMaterial makeSurfaceMaterial(const Material& material, const Lighting& lighting) {
    SurfaceMaterial m;
    m.ambient = glm::vec3(material.ambient);
    m.diffuse = glm::vec3(material.diffuse);
    m.specular = glm::vec3(material.specular);
    m.emission = glm::vec3(material.emission);
    m.emissionAndAmbient = m.emission + m.ambient * lighting.sceneAmbient;
    m.shininess = material.shininess;
    switch (material.alphaMode) {
        case AlphaMode::blend:
            m.alpha = material.diffuse.a;
            break;
        case AlphaMode::mask:  // (0: drawn translucent, so nothing shows)
            m.alpha = material.diffuse.a >= material.alphaCutoff ? 1.0f : 0.0f;
            break;
        case AlphaMode::opaque:
            m.alpha = 1.0f;
            break;
    }
    return m;
}

}  // namespace facet::shade
