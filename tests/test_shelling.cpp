// hexcp tests: the shelling test that shows a mesh is a ball.
#include <doctest/doctest.h>

#include "mesh/io.hpp"
#include "mesh/topology.hpp"

using namespace hexcp;

namespace {

std::vector<Hex> grid(const std::string& name) {
  return read_mesh(std::string(HEXCP_SOURCE_DIR) + "/examples/data/grids/" + name).hexes;
}

/// Unit cube at integer position (x, y, z) in a lattice with n x n x n points.
Hex cube_at(int x, int y, int z, int n = 4) {
  auto id = [n](int a, int b, int c) { return a + n * (b + n * c); };
  return {id(x, y, z),         id(x + 1, y, z),         id(x + 1, y + 1, z),
          id(x, y + 1, z),     id(x, y, z + 1),         id(x + 1, y, z + 1),
          id(x + 1, y + 1, z + 1), id(x, y + 1, z + 1)};
}

}  // namespace

TEST_CASE("shelling: the bundled block grids are balls, the solid torus is not shown one") {
  for (const char* name : {"cube.mesh", "block_2x1x1.mesh", "block_3x1x1.mesh",
                           "block_2x2x1.mesh", "block_2x2x2.mesh"}) {
    INFO(name);
    CHECK(ball_by_shelling(grid(name)));
  }
  CHECK_FALSE(ball_by_shelling(grid("torus_ring.mesh")));
}

TEST_CASE("shelling: peeling orders are searched (an L of three cubes, middle listed first)") {
  // Peeling the middle cube first leaves two cubes meeting in an edge.
  std::vector<Hex> l{cube_at(1, 0, 0), cube_at(0, 0, 0), cube_at(1, 1, 0)};
  CHECK(ball_by_shelling(l));
}

TEST_CASE("shelling: two cubes meeting in an edge or a vertex are not shown a ball") {
  CHECK_FALSE(ball_by_shelling({cube_at(0, 0, 0), cube_at(1, 1, 0)}));
  CHECK_FALSE(ball_by_shelling({cube_at(0, 0, 0), cube_at(1, 1, 1)}));
  CHECK_FALSE(ball_by_shelling({}));
}

TEST_CASE("shelling: a 3x3x1 slab with the centre and a ring around it") {
  std::vector<Hex> slab;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y) slab.push_back(cube_at(x, y, 0));
  CHECK(ball_by_shelling(slab));
  slab.erase(slab.begin() + 4);  // the centre: a ring, a solid torus
  CHECK_FALSE(ball_by_shelling(slab));
}
