// hexcp — mesh core: combinatorial hexahedral meshes and their validation
// against a boundary (thesis, Chapter 4.1).
//
// A set of hexahedra is a valid combinatorial mesh of a boundary when
//  - every hexahedron has 8 distinct vertices;
//  - every two hexahedra meet in nothing, one vertex, one edge of both, or
//    one face of both with the same 4-cycle;
//  - every face lies in one hexahedron (then it is a boundary quad) or two
//    (an interior quad, traversed in opposite directions, so the mesh is
//    oriented);
//  - the faces in one hexahedron are exactly the boundary's quads, each
//    traversed in the boundary's direction (or every one of them in the
//    opposite direction: a mirrored mesh), and each in one hexahedron.
// Boundary vertex i of the solution is vertex i of the boundary (0-based
// here, 1..nb in files); interior vertices follow.
#pragma once

#include <string>
#include <vector>

#include "mesh/quad_mesh.hpp"
#include "mesh/types.hpp"

namespace hexcp {

struct HexMeshReport {
  bool valid = false;
  std::vector<std::string> failures;  ///< one line per violated rule instance
  long vertices = 0, edges = 0, faces = 0, hexes = 0;
  long interior_vertices = 0;
  long euler = 0;  ///< V - E + F - H (1 for a ball)
  bool mirrored = false;  ///< every boundary face runs against the boundary
};

/// Checks `hexes` over vertices 0..num_vertices-1 against `boundary`
/// (whose vertices are 0..nb-1). At most `max_failures` failures are listed
/// (the mesh is invalid as soon as there is one).
HexMeshReport check_hex_mesh(const QuadMesh& boundary, const std::vector<Hex>& hexes,
                             int num_vertices, std::size_t max_failures = 50);

/// The 6 outward faces of a hexahedron.
std::vector<Quad> hex_faces(const Hex& h);

/// Distinct undirected edges of a set of hexahedra, each as (a < b).
std::vector<std::array<int, 2>> hex_edges(const std::vector<Hex>& hexes);

}  // namespace hexcp
