// The OpenGL 1.x lighting equation (GL 2.1 spec §2.14.1), in one place. Evaluated per vertex for
// flat and gouraud, per pixel for phong; everything here is in eye space.
//
//   c = e_cm + a_cm·a_cs
//     + Σ_i att_i · spot_i · [ a_cm·a_cli + (n⊙L_i)·d_cm·d_cli + f_i·(n⊙H_i)^s·s_cm·s_cli ]
//
// with ⊙ the dot product clamped at 0, L_i the unit vector to light i, f_i = 1 when n·L_i > 0,
// H_i = normalize(L_i + V), V = (0,0,1) for the infinite viewer or the unit vector to the eye for
// the local one, and the result clamped to [0,1]; 0^0 is 1, as in GL (shininess 0 gives the
// whole specular color wherever n·L > 0). With SpecularModel::phong the highlight is the
// lecture's (V⊙R)^s with R = 2(n·L)n − L instead.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <facet/light.hpp>
#include <facet/material.hpp>

namespace facet::shade {

struct EyeLight {
    glm::vec3 position;       // eye space; for a directional light, the unit vector toward it
    bool positional = false;  // GL_POSITION's w ≠ 0
    glm::vec3 ambient, diffuse, specular;
    glm::vec3 spotDirection;  // unit, eye space
    bool spot = false;        // cutoff ≠ 180
    float spotCosCutoff = -1.0f;
    float spotExponent = 0.0f;
    float k0 = 1.0f, k1 = 0.0f, k2 = 0.0f;  // constant, linear, quadratic attenuation
    bool castsShadows = true;
};

// At most this many lights cast shadows: which of them a point is in the shadow of is a bit mask.
inline constexpr int kMaxShadowLights = 32;

// How much of each light reaches a point: all of it, except for the lights `dimmed` names
// (bit i: light i), of which the fraction `fraction[i]` does (0: the point is in its shadow).
struct LightReach {
    std::uint32_t dimmed = 0;
    float fraction[kMaxShadowLights];
    void dim(int light, float f) { dimmed |= 1u << light, fraction[light] = f; }
};

// A material with the products of the equation that do not depend on the light precomputed.
struct SurfaceMaterial {
    glm::vec3 emissionAndAmbient;  // e_cm + a_cm·a_cs
    glm::vec3 emission;            // e_cm
    glm::vec3 ambient, diffuse, specular;
    float shininess = 0.0f;
    float alpha = 1.0f;  // the diffuse alpha, as GL takes it
};

struct Lighting {
    std::vector<EyeLight> lights;
    glm::vec3 sceneAmbient{0.2f};
    bool localViewer = false;
    SpecularModel specularModel = SpecularModel::blinn;
};

// Lights moved into eye space by the view matrix, as glLightfv does with the modelview current
// at the call. No lights means GL's default LIGHT0: white, directional, from the viewer.
Lighting makeLighting(const std::vector<Light>& lights, const LightModel& model,
                      const glm::mat4& view);
// The same into `lighting`, whose arrays are reused (a renderer's frames allocate nothing).
void makeLighting(const std::vector<Light>& lights, const LightModel& model, const glm::mat4& view,
                  Lighting& lighting);

SurfaceMaterial makeSurfaceMaterial(const Material& material, const Lighting& lighting);

// A vertex's color where it has none (a mesh without colors drawn with colored ones): its
// triangle's material lights it.
inline constexpr glm::vec4 kNoVertexColor{-1.0f};

// The material at a vertex (or fragment) of color c under glColorMaterial(GL_FRONT_AND_BACK,
// GL_AMBIENT_AND_DIFFUSE): c its ambient and diffuse, c's alpha the diffuse alpha.
inline SurfaceMaterial withColor(const SurfaceMaterial& m, const glm::vec4& c,
                                 const Lighting& lighting) {
    SurfaceMaterial out = m;
    out.ambient = out.diffuse = glm::vec3(c);
    out.emissionAndAmbient = m.emission + out.ambient * lighting.sceneAmbient;
    out.alpha = c.a;
    return out;
}

// The material at weights w of the triangle with corners v, lit with `m`: with vertex colors
// (`colors` not null, the corners' not kNoVertexColor), their interpolation as its ambient and
// diffuse.
inline SurfaceMaterial materialAt(const SurfaceMaterial& m, const glm::vec4* colors, glm::uvec3 v,
                                  glm::vec3 w, const Lighting& lighting) {
    if (!colors || colors[v.x].a < 0.0f) return m;
    // (in the order the SIMD lighting interpolates them: w0·c0 + w1·c1 + w2·c2)
    return withColor(m, w.x * colors[v.x] + w.y * colors[v.y] + w.z * colors[v.z], lighting);
}

// The unit vector from `p` toward `light`, and for a positional light the distance to it.
inline glm::vec3 towardLight(const EyeLight& light, glm::vec3 p, float& distance) {
    if (!light.positional) return light.position;
    const glm::vec3 toLight = light.position - p;
    distance = glm::length(toLight);
    return toLight / distance;
}

// Whether `light`, in the direction `toLight` (towardLight), adds a diffuse or specular term
// where the normal is `n` (eye space), decided as evaluateLighting decides it: outside a spot's
// cone, or facing away, it adds none, and a shadow there takes nothing away.
inline bool lightsDirectly(const EyeLight& light, glm::vec3 toLight, glm::vec3 n) {
    if (light.spot && glm::dot(-toLight, light.spotDirection) < light.spotCosCutoff) return false;
    return glm::dot(n, toLight) > 0.0f;
}

// The lit color of a point at `p` with unit normal `n`, both in eye space. Of the lights that
// `reach` dims, the diffuse and specular terms are scaled by the fraction that reaches the
// point (0 in shadow) and the ambient term stays (GL's per-light ambient is not occluded).
inline glm::vec4 evaluateLighting(const Lighting& lighting, const SurfaceMaterial& m, glm::vec3 p,
                                  glm::vec3 n, const LightReach* reach = nullptr) {
    glm::vec3 c = m.emissionAndAmbient;
    const glm::vec3 toEye = lighting.localViewer ? glm::normalize(-p) : glm::vec3(0, 0, 1);
    for (std::size_t i = 0; i < lighting.lights.size(); ++i) {
        const EyeLight& light = lighting.lights[i];
        float d = 0.0f;
        const glm::vec3 toLight = towardLight(light, p, d);
        float attenuation = 1.0f;
        // att = 1 / (k0 + k1·d + k2·d²)
        if (light.positional) attenuation = 1.0f / (light.k0 + d * (light.k1 + d * light.k2));
        if (light.spot) {
            // spot = (−L⊙s)^exponent inside the cone, 0 outside; GL applies it to directional
            // lights too, where L is the same everywhere (Mesa's llvmpipe does)
            const float cosAngle = glm::dot(-toLight, light.spotDirection);
            if (cosAngle < light.spotCosCutoff) continue;
            attenuation *= std::pow(std::max(cosAngle, 0.0f), light.spotExponent);
        }
        glm::vec3 term = m.ambient * light.ambient;  // a_cm·a_cli, not limited by n·L
        const float nDotL = glm::dot(n, toLight);
        // 1 unless a shadow dims the light (1·x is x: unshadowed, the terms are GL's); 0, in
        // its shadow, where its terms would add 0 (the highlight's power is not taken).
        const float reached =
            reach && i < kMaxShadowLights && (reach->dimmed >> i & 1u) ? reach->fraction[i] : 1.0f;
        if (nDotL > 0.0f && reached > 0.0f) {
            term += reached * (nDotL * m.diffuse * light.diffuse);  // Lambert: (n⊙L)·d_cm·d_cli
            float highlight;
            if (lighting.specularModel == SpecularModel::blinn) {
                highlight = glm::dot(n, glm::normalize(toLight + toEye));  // n·H
            } else {
                highlight = glm::dot(toEye, 2.0f * nDotL * n - toLight);  // V·R
            }
            // (n⊙H)^s with 0^0 = 1: shininess 0 lights the whole lit side, as GL does.
            term += reached * (std::pow(std::max(highlight, 0.0f), m.shininess) * m.specular *
                               light.specular);
        }
        c += attenuation * term;
    }
    return {glm::clamp(c, 0.0f, 1.0f), glm::clamp(m.alpha, 0.0f, 1.0f)};
}

}  // namespace facet::shade
