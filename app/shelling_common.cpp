// hexcp — the command: checking and writing the shelling engine's meshes.
#include "app/shelling_common.hpp"

#include <exception>

#include "mesh/ball_test.hpp"
#include "mesh/io.hpp"
#include "mesh/placement.hpp"

namespace hexcp::app {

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
