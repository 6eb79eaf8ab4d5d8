#include <facet/error.hpp>
#include <facet/light.hpp>

#include <cmath>

namespace facet {

namespace {

bool isFinite(const glm::vec4& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

}  // namespace

void validateLight(const Light& l) {
    const glm::vec4 p = l.position;
    if (!isFinite(p)) throw Error("light.position", "holds a value that is not finite");
    const std::pair<const glm::vec4*, const char*> colors[] = {{&l.ambient, "light.ambient"},
                                                               {&l.diffuse, "light.diffuse"},
                                                               {&l.specular, "light.specular"}};
    for (const auto& [color, subject] : colors)
        if (!isFinite(*color)) throw Error(subject, "holds a value that is not finite");
    if (p.w != 0.0f && p.w != 1.0f)
        throw Error("light.position", "w must be 1 (point) or 0 (directional)");
    if (p.w == 0.0f && p.x == 0.0f && p.y == 0.0f && p.z == 0.0f)
        throw Error("light.position", "a directional light needs a nonzero direction");
    const float k0 = l.constantAttenuation, k1 = l.linearAttenuation, k2 = l.quadraticAttenuation;
    if (!(k0 >= 0 && k1 >= 0 && k2 >= 0 && k0 + k1 + k2 > 0))
        throw Error("light.attenuation", "needs non-negative factors, not all zero");
    if (!((l.spotCutoff >= 0 && l.spotCutoff <= 90) || l.spotCutoff == 180))
        throw Error("light.spot", "the cutoff must lie in [0, 90] degrees, or be 180");
    if (!(l.spotExponent >= 0 && l.spotExponent <= 128))
        throw Error("light.spot", "the exponent must lie in [0, 128]");
    if (!isFinite(glm::vec4(l.spotDirection, 0.0f)))
        throw Error("light.spot", "the direction holds a value that is not finite");
    if (l.spotCutoff != 180 && l.spotDirection == glm::vec3(0.0f))
        throw Error("light.spot", "needs a nonzero direction");
}

}  // namespace facet
