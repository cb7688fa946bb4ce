// hexcp — symmetry: a canonical form of a hexahedral mesh of a given
// boundary, up to the boundary's automorphisms and the renaming of
// interior vertices (a mesh and its mirror image under an orientation-
// reversing automorphism are one class).
//
// For each automorphism s: the boundary vertices take their images under
// s, then the hexahedra are visited from the boundary quads inwards, each
// time through the known face with the smallest (sorted) labels, and each
// hexahedron's new vertices are numbered in the order of the face corners
// they sit above; the form is the sorted list of the hexahedra, each
// written as the smallest of its 48 readings. The class form is the
// smallest over the group. Two meshes have the same form iff one is the
// other under an automorphism and a renaming. Cost: |G| * H log H.
//
// For meshes whose hexahedra are all reached from the boundary through
// faces (every valid mesh of a connected domain). Plain C++, no Gecode.
#pragma once

#include <vector>

#include "mesh/types.hpp"
#include "symmetry/automorphisms.hpp"

namespace hexcp::sym {

/// Boundary vertices are 0..nb-1 (the labels `group` maps); the others are
/// interior.
std::vector<int> mesh_class_form(const std::vector<Hex>& hexes, int nb,
                                 const std::vector<SurfaceMap>& group);

/// The 48 symmetries of the cube as permutations of the VTK positions
/// (rotations and reflections).
const std::vector<Hex>& cube_symmetries();

}  // namespace hexcp::sym
