// hexcp — the command: checking and writing the shelling engine's meshes.
#include "app/shelling_common.hpp"

#include <exception>

#include "mesh/ball_test.hpp"
#include "mesh/io.hpp"
#include "geometry/placement.hpp"

namespace hexcp::app {

bool write_checked_mesh(const QuadMesh& boundary, const std::vector<Hex>& hexes, int num_vertices,
                        const std::string& path, std::string* why) {
  return valid_ball_mesh(boundary, hexes, num_vertices, why) &&
         write_mesh_checked_before(boundary, hexes, num_vertices, path, why);
}

bool write_mesh_checked_before(const QuadMesh& boundary, const std::vector<Hex>& hexes, int num_vertices,
                               const std::string& path, std::string* why) {
  try {
    write_mesh(path, solution_mesh(boundary.points(), boundary.quads(), hexes, num_vertices));
  } catch (const std::exception& e) {
    *why = e.what();
    return false;
  }
  return true;
}

}  // namespace hexcp::app
