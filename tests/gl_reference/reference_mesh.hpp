// Meshes for the OpenGL reference, read and prepared without facet's loader or normals, so that
// a bug there shows as a difference from OpenGL instead of being drawn by both: Assimp called
// directly (node transforms applied, polygons triangulated), materials converted as the README
// documents (Ka, Kd, Ks, Ke; Ns clamped to 0–128; d as the diffuse alpha; no material: GL's
// default), and vertex normals from the file or else computed here — the normalized sum of the
// faces' cross products (area-weighted) over every corner at the same position. STL's facet
// normals are not vertex normals and are not used. facet::Mesh is only the container.
#pragma once

#include <memory>
#include <string>

#include <facet/mesh.hpp>

namespace facet::testing {

std::shared_ptr<const Mesh> loadReferenceMesh(const std::string& path);

// The same mesh with normals of its own: the normalized position, for a sphere about the origin.
std::shared_ptr<const Mesh> withSphereNormals(const Mesh& sphere);

}  // namespace facet::testing
