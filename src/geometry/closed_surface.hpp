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

// Outward or inward only when the mesh is closed by its corners snapped to a grid of 2^-19 of its
// extent (its faces share vertices, or repeat them within rounding: most solids; a hole smaller
// than that, such as a UV sphere's pole left as a ring 1e-16 wide, shows nothing in any image)
// and every part of it by vertex index (geometry/mesh_parts.hpp) winds that way: a closed mesh
// may hold a part wound inside out beside a larger one wound outward, or a closed sheet of no
// volume, and a camera outside sees their back faces. (A part closed only with another's
// corners has a volume from the center all the same; the parts of one closed surface sum to
// its volume, so that all of one sign means every closed surface of it winds that way.)
Closure solidClosureOf(const Mesh& mesh);

}  // namespace facet
