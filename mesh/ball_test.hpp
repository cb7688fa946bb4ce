// hexcp — mesh core: is a combinatorial hexahedral mesh a mesh of the 3-ball?
//
// With Regina (Debian's regina-normal-dev, found at configure time): each
// hexahedron is cut into 24 tetrahedra around a centre vertex and a centre
// vertex per face, the tetrahedra are glued along their shared triangles,
// and Regina's Triangulation<3>::isBall() decides. Regina cannot see two
// cells pinched at a vertex or an edge (it would count that vertex or edge
// twice), so its vertex and edge counts are compared with the mesh's: a
// mismatch means the complex is not a manifold, hence not a ball. Without
// Regina the answer is Unknown (and regina_available() says so).
#pragma once

#include <string>
#include <vector>

#include "mesh/quad_mesh.hpp"
#include "mesh/types.hpp"

namespace hexcp {

enum class BallAnswer { Ball, NotBall, Unknown };

/// True if this build can decide ball-ness (built with Regina).
bool regina_available();

/// Decides whether a valid combinatorial mesh over vertices
/// 0..num_vertices-1 is a mesh of the 3-ball. `why` (if given) gets a short
/// reason for NotBall or Unknown.
BallAnswer regina_is_ball(const std::vector<Hex>& hexes, int num_vertices,
                          std::string* why = nullptr);

/// Whether `hexes` is a valid mesh of `boundary` (check_hex_mesh) and a
/// mesh of the 3-ball (Regina where this build has it, else a shelling
/// order of its hexahedra); if not, *why says why.
bool valid_ball_mesh(const QuadMesh& boundary, const std::vector<Hex>& hexes, int num_vertices,
                     std::string* why);

}  // namespace hexcp
