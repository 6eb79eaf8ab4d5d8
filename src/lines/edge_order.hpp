// The order visibility walks a mesh's edges in. buildEdges sorts edges by vertex index, and a
// mesh's vertex order can scatter over the screen (a subdivided mesh puts each level's new
// vertices after the old ones): consecutive lines then read the item buffer far apart. Sorted
// by place (the Morton order of a coarse grid over the mesh's bounds), neighbouring lines are
// judged together and their pixels stay in cache (940k-triangle bunny at 1920x1080, hidden-line
// visibility 36 -> 31 ms).
#pragma once

#include <facet/edges.hpp>
#include <facet/mesh.hpp>

namespace facet::lines {

// Reorders `edges` (and their faces) by the grid cell of their first vertex, in Morton order of
// the cells, keeping the order of edges within a cell: the same edges and faces, reordered.
void orderEdgesByPlace(const Mesh& mesh, MeshEdges& edges);

}  // namespace facet::lines
