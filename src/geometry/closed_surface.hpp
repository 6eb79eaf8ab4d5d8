// Whether a mesh is a closed surface — each edge, between exactly equal positions, run as often
// one way as the other by the faces around it, so that the surface bounds a volume — and which
// way it winds seen from outside. A ray from a point outside a closed surface enters it through a
// face turned toward that point before it can meet one turned away: a shadow map may drop a
// closed caster's faces turned away from a light outside it.
#pragma once

#include <cstdint>

#include <facet/mesh.hpp>

namespace facet {

enum class Closure : std::uint8_t {
    open,     // a border, an edge run more often one way, or too flat for its volume to have a sign
    outward,  // closed, counter-clockwise seen from outside (a positive volume)
    inward,   // closed, wound inside out
};

// One pass over the triangles, in parallel, holding no edges: every directed edge adds a 128-bit
// hash of its two positions and takes away the hash of the reverse, so the sums vanish for a
// closed surface; for an open one they vanish by a coincidence of about 2^-128.
Closure closureOf(const Mesh& mesh);

// Outward or inward only when the mesh is closed by its vertex indices (its faces share vertices
// rather than repeat them: most solids; what closureOf would say too, in a third of the time)
// and every part of it (geometry/mesh_parts.hpp) winds that way: a closed mesh may hold a part
// wound inside out beside a larger one wound outward, or a closed sheet of no volume, and a
// camera outside sees their back faces.
Closure solidClosureOf(const Mesh& mesh);

}  // namespace facet
