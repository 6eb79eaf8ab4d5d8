// Shadow maps: the frame's triangles rasterized as each shadow-casting light sees them, depth
// only, by the same rasterizer as the image (the pipeline runs one surface pass per map), then
// asked per pixel whether anything nearer to the light covers the point.
//
// Each map is fitted to what it must answer for: a directional light's orthographic map to the
// points the camera sees (the frame's depth buffer), reaching toward the light past every
// vertex; a spot light's perspective map to its cone; a point light's cube to the distances of
// the scene from it, skipping faces no seen point lies in. The bias needs no tuning: a normal
// offset and a slope-scaled depth offset, both in texels of the map at the point.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <facet/huge_pages.hpp>
#include <facet/render.hpp>

#include "raster/draw_data.hpp"
#include "raster/raster_state.hpp"
#include "shadow/closed_casters.hpp"

namespace facet::shadow {

// One depth map: a directional light's, a spot light's, or one face of a point light's cube.
struct ShadowMap {
    glm::mat4 eyeToClip{1.0f};  // from the camera's eye space to the map's clip space
    bool perspective = false;
    glm::vec3 origin{0.0f};  // perspective: the light's position (eye space)
    glm::vec3 axis{0.0f};    // perspective: the direction it looks along (unit)
    // A texel's side in eye-space units: orthographic, everywhere; perspective, at unit
    // distance along the axis.
    float texel = 0.0f;
    int light = 0;           // the light's index in the frame's lighting
    int size = 0;            // 0: a cube face no seen point lies in, not drawn
    float* depth = nullptr;  // size × size window depths, 1 where nothing is
};

// The shadow map size for a width × height image: the power of two at least its longer side,
// within [1024, 8192] (a texel no larger than a pixel where a surface faces both the camera and
// the light, the map fitted to what the camera sees).
int defaultShadowMapSize(int width, int height);

// What a lookup asks of a map besides the point: which map, and the bias that moves the point
// (a normal offset and a slope-scaled offset toward the light, in the map's texels there).
struct MapQuery {
    const ShadowMap* map = nullptr;  // none: the light has no map there, and reaches the point
    glm::vec3 normalOffset{0.0f}, lightOffset{0.0f};
};

class ShadowMaps {
  public:
    // Chooses the maps of every light of draw.lighting that casts shadows (of the first
    // kMaxShadowLights), fitted to the points the camera sees: those of `depth` (the frame's
    // width × height window depths, 1 where nothing is), and to the casters (every vertex).
    void plan(const raster::DrawData& draw, const float* depth, int width, int height,
              const ShadowOptions& options);

    std::size_t count() const { return maps_.size(); }
    // Puts the frame's vertices as map k sees them (clip, outcode and window arrays) into
    // `draw`, and the faces of `closed` casters turned away from its light to drop, for a
    // surface pass to rasterize the frame's triangles into the map; `unproject` gives `draw`
    // its own back (the arrays are swapped, not copied).
    void project(std::size_t k, raster::DrawData& draw, const ClosedCasters& closed);
    void unproject(raster::DrawData& draw);
    raster::RenderTarget target(std::size_t k);
    const ShadowMap& map(std::size_t k) const { return maps_[k]; }

    // How much of light `light` reaches the eye-space point p of a surface whose facet has unit
    // normal `facet` (on the side the surface is lit from): 1 lit, 0 in shadow, and between
    // at the edge of a soft shadow. `toLight`: the unit vector from p toward the light.
    float reach(int light, glm::vec3 p, glm::vec3 facet, glm::vec3 toLight) const {
        return reach(query(light, p, facet, toLight), p);
    }
    // The same in two steps, for a caller that keeps the query: it depends on p only through
    // which map and texel size p has, so a `steady` light's (one orthographic map) is the same
    // for every point of a facet.
    MapQuery query(int light, glm::vec3 p, glm::vec3 facet, glm::vec3 toLight) const;
    float reach(const MapQuery& query, glm::vec3 p) const;
    bool steady(int light) const;

  private:
    std::vector<ShadowMap> maps_;
    std::vector<HugePageVector<float>> depth_;  // per map, kept from frame to frame
    std::vector<int> first_;                    // per light: its first map, or −1
    std::vector<std::uint8_t> cube_;  // per light: its maps are a cube's six faces (−1 unused)
    float softness_ = 0.0f;
    raster::DrawData seen_;  // the vertices as the map being drawn sees them, and its drops
    int dropsFor_ = -1;      // the light whose faces to drop seen_ holds
    bool swapped_ = false;   // seen_ holds the frame's own arrays
};

}  // namespace facet::shadow
