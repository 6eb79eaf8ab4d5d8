// An OpenGL 1.x light (glLightfv) and the light model (glLightModelfv). The defaults are GL's,
// except that the position is given in world space (w = 1 positional, w = 0 directional).
#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace facet {

struct Light {
    glm::vec4 position{0.0f, 0.0f, 1.0f, 0.0f};  // GL_POSITION, world space
    glm::vec4 ambient{0.0f, 0.0f, 0.0f, 1.0f};
    glm::vec4 diffuse{1.0f, 1.0f, 1.0f, 1.0f};  // GL's LIGHT0 default; other GL lights have 0
    glm::vec4 specular{1.0f, 1.0f, 1.0f, 1.0f};
    glm::vec3 spotDirection{0.0f, 0.0f, -1.0f};  // world space
    float spotExponent = 0.0f;                   // [0, 128]
    float spotCutoff = 180.0f;                   // degrees: [0, 90], or 180 for no cone
    float constantAttenuation = 1.0f;
    float linearAttenuation = 0.0f;
    float quadraticAttenuation = 0.0f;
    // When set, position and spotDirection are in eye space, as GL's own default LIGHT0 (a
    // headlight shining from the viewer) is.
    bool eyeSpace = false;
    // Whether it casts shadows where RenderOptions::shadows asks for them.
    bool castsShadows = true;
};

// Throws facet::Error for a light GL would refuse or that lights nothing: a value not finite, a
// position's w not 0 or 1, a direction of zero, attenuation factors negative or all zero, a
// spot's cutoff outside [0, 90] (but for 180, no cone) or exponent outside [0, 128], or a spot
// direction of zero (subjects "light.position", "light.ambient", "light.diffuse",
// "light.specular", "light.attenuation", "light.spot").
void validateLight(const Light& light);

enum class SpecularModel {
    blinn,  // OpenGL's (N·H)^s, H = normalize(L + V); the material tables were tuned for it
    phong,  // the lecture's (V·R)^s, R = 2(N·L)N − L
};

struct LightModel {
    glm::vec4 ambient{0.2f, 0.2f, 0.2f, 1.0f};  // GL_LIGHT_MODEL_AMBIENT
    bool localViewer = false;                   // GL_LIGHT_MODEL_LOCAL_VIEWER; off: V = (0,0,1)
    bool twoSided = false;                      // GL_LIGHT_MODEL_TWO_SIDE
    SpecularModel specular = SpecularModel::blinn;
};

}  // namespace facet
