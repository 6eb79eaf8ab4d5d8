// The shadow casters that are closed surfaces. A ray from a light outside a closed caster meets
// one of its faces turned toward the light before any turned away (geometry/closed_surface.hpp),
// so a shadow map drops the faces turned away: the same depths wherever a face toward the light
// covers a texel, and half the triangles of a scene of solid models to set up and rasterize.
// Whether a mesh is closed is found once and kept while the mesh is drawn.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include <facet/scene.hpp>

#include "geometry/closed_surface.hpp"
#include "geometry/per_mesh_cache.hpp"
#include "raster/draw_data.hpp"

namespace facet::shadow {

class ClosedCasters {
  public:
    // The closed instances of `scene` as the frame placed them: `view` takes the world to the
    // eye space of `draw`, whose triangles are the instances' one after another.
    void update(const Scene& scene, const glm::mat4& view, const raster::DrawData& draw);

    // Per triangle of the frame, which of its faces a map of the light at eye-space `light`
    // (w = 0: a direction toward it) drops (raster::FaceDrop): the faces of closed casters
    // turned away from it, unless the light may be inside one. Left empty when it drops none.
    // A directional light's are told here, from each face's normal (the whole triangle
    // dropped, so that setup does not fetch its corners); a positional light's by setup, from
    // the winding in the map.
    void facesToDrop(glm::vec4 light, std::vector<std::uint8_t>& drops) const;

  private:
    struct Shape {
        Closure closure = Closure::open;
        Bounds bounds;                       // model space
        std::vector<glm::vec3> faceNormals;  // closed: per triangle, (b − a) × (c − a)
    };
    struct Caster {
        std::uint32_t firstTriangle = 0, triangleCount = 0;
        Closure closure = Closure::open;  // as the eye sees it: a mirroring transform turns it
        glm::mat4 eyeToModel{1.0f};
        const Shape* shape = nullptr;  // the mesh's (kept by shapes_ until the next update)
    };
    PerMeshCache<Shape> shapes_;
    std::vector<Caster> closed_;
    std::size_t triangles_ = 0;
};

}  // namespace facet::shadow
