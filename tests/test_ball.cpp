// hexcp tests: ball recognition with Regina (skipped in builds without it).
#include <doctest/doctest.h>

#include "mesh/ball_test.hpp"
#include "mesh/io.hpp"

using namespace hexcp;

namespace {

MeshData grid(const std::string& name) {
  return read_mesh(std::string(HEXCP_SOURCE_DIR) + "/examples/data/grids/" + name);
}

}  // namespace

TEST_CASE("ball: Regina recognises the block grids as balls and the solid torus as not one") {
  if (!regina_available()) {
    MESSAGE("built without Regina: regina_is_ball answers Unknown");
    CHECK(regina_is_ball(grid("cube.mesh").hexes, 8) == BallAnswer::Unknown);
    return;
  }
  for (const char* name : {"cube.mesh", "block_2x1x1.mesh", "block_3x1x1.mesh",
                           "block_2x2x1.mesh", "block_2x2x2.mesh"}) {
    const std::string n = name;
    INFO(n);
    const MeshData g = grid(name);
    CHECK(regina_is_ball(g.hexes, static_cast<int>(g.points.size())) == BallAnswer::Ball);
  }
  const MeshData t = grid("torus_ring.mesh");
  std::string why;
  CHECK(regina_is_ball(t.hexes, static_cast<int>(t.points.size()), &why) == BallAnswer::NotBall);
  CHECK(!why.empty());
}

TEST_CASE("ball: two cubes pinched at a vertex are not a ball (the counts catch the pinch)") {
  if (!regina_available()) return;
  // Cubes on lattice points of a 3x3x3 grid meeting only at the point (1,1,1).
  auto id = [](int x, int y, int z) { return x + 3 * (y + 3 * z); };
  auto cube_at = [&](int x, int y, int z) {
    return Hex{id(x, y, z),     id(x + 1, y, z),     id(x + 1, y + 1, z),     id(x, y + 1, z),
               id(x, y, z + 1), id(x + 1, y, z + 1), id(x + 1, y + 1, z + 1), id(x, y + 1, z + 1)};
  };
  std::string why;
  CHECK(regina_is_ball({cube_at(0, 0, 0), cube_at(1, 1, 1)}, 27, &why) == BallAnswer::NotBall);
  CHECK(regina_is_ball({cube_at(0, 0, 0), cube_at(1, 1, 0)}, 27, &why) == BallAnswer::NotBall);
  CHECK(regina_is_ball({cube_at(0, 0, 0), cube_at(1, 0, 0)}, 27) == BallAnswer::Ball);
}
