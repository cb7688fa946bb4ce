// hexcp — mesh core: a valid mesh of the 3-ball (check_hex_mesh and the ball test).
#include "mesh/ball_test.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/topology.hpp"

namespace hexcp {

bool valid_ball_mesh(const QuadMesh& boundary, const std::vector<Hex>& hexes, int num_vertices,
                     std::string* why) {
  const HexMeshReport r = check_hex_mesh(boundary, hexes, num_vertices, 3);
  if (!r.valid) {
    *why = "not a valid mesh of the boundary: " + (r.failures.empty() ? "" : r.failures[0]);
    return false;
  }
  if (regina_available()) {
    std::string reason;
    if (regina_is_ball(hexes, num_vertices, &reason) == BallAnswer::Ball) return true;
    *why = "Regina does not call it a ball: " + reason;
    return false;
  }
  if (ball_by_shelling(hexes)) return true;
  *why = "no shelling order found (and this build has no Regina)";
  return false;
}

}  // namespace hexcp
