// hexcp — mesh core: topological invariants of a complete hexahedral mesh
// (thesis, 4.1.2, "Using topological properties during the search"), as
// checked on final meshes by `hexcp check --topology` and the tests. The
// search enforces the same two invariants incrementally
// (propagators/bipartite.hpp, propagators/z2_homology.hpp); these checkers
// are independent, plain implementations, so that each side can test the
// other.
//
//  - Bipartiteness: the vertex graph (the hexahedra's edges) of every mesh
//    of a ball is bipartite (Eppstein 1999).
//  - Even 2-cycles: the quad complex of the mesh (the boundary's quads and
//    every face of a hexahedron, each quad once) has no 2-cycle over Z2
//    with an odd number of quads. In a mesh of a domain with
//    H2(domain; Z2) = 0 every 2-cycle bounds a set of hexahedra, and every
//    set of hexahedra is bounded by an even number of quads.
//
// Neither check validates the mesh (mesh/hex_mesh.hpp does that); both
// accept any set of hexahedra over vertices 0..num_vertices-1.
#pragma once

#include <vector>

#include "mesh/types.hpp"

namespace hexcp {

struct TopologyReport {
  bool bipartite = false;     ///< the vertex graph of the hexahedra is bipartite
  bool even_2cycles = false;  ///< every 2-cycle of the quad complex has an even number of quads
  long quads = 0;             ///< distinct quads of the complex
  long edges = 0;             ///< distinct edges of the complex
  long cycle_rank = 0;        ///< dimension of the space of 2-cycles over Z2
  long odd_cycle_quads = 0;   ///< quads in one odd 2-cycle found (0 if none)
};

/// True if the graph of the hexahedra's edges over vertices
/// 0..num_vertices-1 has no odd cycle.
bool mesh_is_bipartite(const std::vector<Hex>& hexes, int num_vertices);

/// The 2-cycles over Z2 of the complex made of `quads` (each vertex set
/// counted once: a quad listed twice, in any rotation or direction, is one
/// quad). Returns the number of quads of one 2-cycle with an odd number of
/// quads, or 0 if every 2-cycle is even. Optional outputs: distinct quads,
/// distinct edges, dimension of the cycle space.
long odd_2cycle(const std::vector<Quad>& quads, long* num_quads = nullptr,
                long* num_edges = nullptr, long* cycle_rank = nullptr);

/// Both checks on a mesh: boundary quads plus the faces of `hexes`.
TopologyReport check_topology(const std::vector<Quad>& boundary_quads,
                              const std::vector<Hex>& hexes, int num_vertices);

/// A sufficient test that a valid combinatorial mesh is a mesh of the
/// 3-ball, by shelling: peel off, one at a time, a hexahedron h
/// whose intersection with the other hexahedra is a disk made of its faces
/// (1 to 5 shared faces forming a disk of the cube's boundary, and every
/// vertex and edge of h that lies in another hexahedron lies in a shared
/// face). If this reaches a single hexahedron, the mesh is a ball: gluing a
/// ball to a ball along a disk of both boundaries gives a ball. Peeling
/// orders are searched depth-first (a peel can leave a non-ball, e.g. the
/// middle of an L of three cubes), sets already stuck are remembered, and
/// at most `budget` sets are visited. False means "not shown" (the mesh may
/// be a non-shellable ball, or the budget ran out), never "not a ball".
bool ball_by_shelling(const std::vector<Hex>& hexes, long budget = 100000);

}  // namespace hexcp
