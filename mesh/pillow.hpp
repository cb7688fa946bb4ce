// hexcp — mesh core: pillowing, one layer of hexahedra on the boundary of a
// mesh (Mitchell and Tautges 1995; the buffer layer of the thesis, 5.2.2 and
// 5.3).
//
// Every boundary vertex v gets a copy v* (new labels, in the order of v);
// the mesh's hexahedra are moved onto the copies; each boundary quad
// (a b c d), outward, gets the hexahedron (a* b* c* d* a b c d), whose face
// v4..v7 is the quad itself. The boundary is unchanged and so is its
// orientation. The result is a valid mesh of the same boundary when the
// input is one and the boundary is a simple quadrangulation in which two
// quads meet in nothing, a vertex or an edge (two quads sharing two
// vertices not joined by an edge would give two layer hexahedra meeting in
// two vertices): the layer is a thickened copy of the surface, glued to the
// old mesh along the whole copied surface, so a ball stays a ball.
// Cost: O(H + Q) time and memory.
#pragma once

#include <vector>

#include "mesh/types.hpp"

namespace hexcp {

struct Pillowed {
  std::vector<Hex> hexes;  ///< the layer's, one per quad in order, then the moved mesh
  int num_vertices = 0;
  /// copy_of[v]: the copy of vertex v, or -1 if v is not on the boundary.
  std::vector<int> copy_of;
};

/// Pillows `hexes` (over labels 0..num_vertices-1) on the outward quads
/// `boundary`.
Pillowed pillow_boundary(const std::vector<Quad>& boundary, const std::vector<Hex>& hexes, int num_vertices);

}  // namespace hexcp
