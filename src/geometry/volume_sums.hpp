// A surface's signed volume seen from a point, summed face by face: what tells a closed surface's
// outside from its inside (geometry/orientation.cpp explains the rule), for loadMesh's mending
// and for line drawings' closed pieces alike.
#pragma once

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <facet/mesh.hpp>

namespace facet {

// Six times a surface's signed volume from a center (corners given relative to it), S, and about
// twice its area.
struct VolumeSums {
    double volume = 0, area = 0;
    glm::dvec3 s{0.0};

    void add(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
        const glm::dvec3 doubledArea = glm::cross(b - a, c - a);
        volume += glm::dot(a, glm::cross(b, c));
        s += doubledArea;
        // (a norm without a square root: within √3 of the length, enough for a measure of size)
        area += std::abs(doubledArea.x) + std::abs(doubledArea.y) + std::abs(doubledArea.z);
    }
    void add(const VolumeSums& o) { volume += o.volume, area += o.area, s += o.s; }
    // The volume's sign, if it keeps it from every point of the box (center ± half): V(center)
    // beyond the most o·S can move it there, and not too flat to have a sign (under 10^-5 of a
    // sphere's of that area). 0: no sign.
    int sign(const glm::dvec3& half) const {
        const double reach =
            std::abs(s.x) * half.x + std::abs(s.y) * half.y + std::abs(s.z) * half.z;
        if (!(std::abs(volume) > 1e-6 * std::pow(area, 1.5))) return 0;
        return volume > reach ? 1 : volume < -reach ? -1 : 0;
    }
};

// The box VolumeSums are taken about: a mesh's bounds' center and half extent, in double.
struct VolumeFrame {
    glm::dvec3 center, half;
    bool finite() const { return std::isfinite(half.x + half.y + half.z); }
};

inline VolumeFrame volumeFrameOf(const Mesh& mesh) {
    const Bounds bounds = computeBounds(mesh);
    return {0.5 * (glm::dvec3(bounds.min) + glm::dvec3(bounds.max)),
            0.5 * (glm::dvec3(bounds.max) - glm::dvec3(bounds.min))};
}

}  // namespace facet
