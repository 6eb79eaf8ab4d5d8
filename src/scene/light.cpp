#include <facet/error.hpp>
#include <facet/light.hpp>

namespace facet {

void validateLight(const Light& l) {
    const glm::vec4 p = l.position;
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
    if (l.spotCutoff != 180 && l.spotDirection == glm::vec3(0.0f))
        throw Error("light.spot", "needs a nonzero direction");
}

}  // namespace facet
