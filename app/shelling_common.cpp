// hexcp — the command: checking and writing the shelling engine's meshes.
#include "app/shelling_common.hpp"

#include <exception>

#include "mesh/ball_test.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/io.hpp"
#include "mesh/placement.hpp"
#include "mesh/topology.hpp"

namespace hexcp::app {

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

bool write_checked_mesh(const QuadMesh& boundary, const std::vector<Hex>& hexes, int num_vertices,
                        const std::string& path, std::string* why) {
  if (!valid_ball_mesh(boundary, hexes, num_vertices, why)) return false;
  try {
    write_mesh(path, solution_mesh(boundary.points(), boundary.quads(), hexes, num_vertices));
  } catch (const std::exception& e) {
    *why = e.what();
    return false;
  }
  return true;
}

}  // namespace hexcp::app
