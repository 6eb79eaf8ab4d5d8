// Exact shadows: the triangles that cast them in an Intel Embree scene (robust mode, watertight
// at shared edges), asked one ray per shaded point and light whether anything lies between.
#pragma once

#include <cstddef>
#include <memory>

#include <glm/vec3.hpp>

namespace facet::shadow {

class Occluders {
  public:
    Occluders();
    ~Occluders();
    Occluders(const Occluders&) = delete;
    Occluders& operator=(const Occluders&) = delete;
    Occluders(Occluders&&) noexcept;
    Occluders& operator=(Occluders&&) noexcept;

    // The casting triangles (indices into the positions), replacing any built before. Corners
    // that are not finite are left out with their triangles.
    void build(const glm::vec3* positions, std::size_t positionCount, const glm::uvec3* triangles,
               std::size_t triangleCount);

    // Whether a triangle lies on the ray from `origin` toward a directional light (`toLight`
    // unit, the light at infinity) or on the segment to a positional one (`toLight` its
    // position), the light's own point left out.
    bool occluded(glm::vec3 origin, glm::vec3 toLight, bool positional) const;

  private:
    struct Embree;
    Embree& started();
    std::unique_ptr<Embree> embree_;
    bool built_ = false;
};

}  // namespace facet::shadow
