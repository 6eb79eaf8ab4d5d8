// The back faces of opaque closed surfaces that the camera sees whole. A sight line from an eye
// outside a closed surface meets one of its faces turned toward the eye before any turned away
// (geometry/closed_surface.hpp), so those faces are hidden wherever a face toward the eye
// covers a pixel, which by a closed surface's coverage is everywhere they do: setup drops them
// (by their winding on screen, as GL_CULL_FACE would), and a solid model has half its triangles
// to set up and rasterize. GL draws them and hides them by depth; the images differ only where
// a face turned away and one turned toward the eye tie in depth at a pixel center on the
// silhouette, which GL gives to the one drawn first.
//
// Only with one-sided lighting, where a face turned away is lit as the one in front of it.
// "Sees whole": no vertex of the instance lies beyond the near plane (which would cut it open
// and show its inside; a closed surface around the eye has vertices behind it), its placement
// keeps a volume a volume, and none of its faces is translucent. Whether a mesh is closed, and
// that all its parts wind the same way (a part wound inside out shows its inside to GL), is
// found once per mesh and kept while the mesh is drawn.
#pragma once

#include <cstdint>

#include <glm/mat4x4.hpp>

#include <facet/scene.hpp>

#include "geometry/closed_surface.hpp"
#include "geometry/per_mesh_cache.hpp"
#include "raster/draw_data.hpp"

namespace facet::pipeline {

class HiddenBackFaces {
  public:
    // Marks in draw.dropFaces (empty before: none marked) the hidden faces of each instance of
    // `scene` that the camera sees whole; `view` takes the world to the eye space of `draw`.
    void mark(const Scene& scene, const glm::mat4& view, raster::DrawData& draw);

  private:
    PerMeshCache<Closure> closures_;
};

}  // namespace facet::pipeline
