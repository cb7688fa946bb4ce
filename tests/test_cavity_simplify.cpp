// hexcp tests: simplifying a mesh by remeshing cavities (simplify/cavity_simplify.hpp,
// thesis 4.2) and the outside relations the cavity's search starts from.
#include <doctest/doctest.h>

#include <algorithm>

#include "mesh/ball_test.hpp"
#include "mesh/hex_mesh.hpp"
#include "simplify/cavity_simplify.hpp"
#include "search_util.hpp"

using namespace hexcp;
using namespace hexcp::test;

namespace {

/// Hexahedron k of a valid mesh pillowed: its 8 corners copied (new labels
/// from nv), one hexahedron between each of its faces and the copy, and the
/// copy in its place (6 hexahedra more, 8 interior vertices more).
std::vector<Hex> pillowed(const QuadMesh& b, std::vector<Hex> hexes, int k, int nv) {
  const Hex h = hexes[k];
  auto copy = [&](int v) { return nv + static_cast<int>(std::find(h.begin(), h.end(), v) - h.begin()); };
  for (const Quad& q : hex_faces(h)) hexes.push_back({copy(q[0]), copy(q[1]), copy(q[2]), copy(q[3]), q[0], q[1], q[2], q[3]});
  for (int i = 0; i < 8; ++i) hexes[k][i] = nv + i;
  std::string why;
  if (!valid_ball_mesh(b, hexes, nv + 8, &why))  // the buffer the other way round
    for (std::size_t j = hexes.size() - 6; j < hexes.size(); ++j) {
      const Hex x = hexes[j];
      hexes[j] = {x[4], x[5], x[6], x[7], x[0], x[1], x[2], x[3]};
    }
  REQUIRE(valid_ball_mesh(b, hexes, nv + 8, &why));
  return hexes;
}

/// The one mesh of `name` with at most h hexahedra and no interior vertex.
std::vector<Hex> small_mesh(const QuadMesh& b, int h) {
  const Found f = search(Problem(b, Limits{h, 0}));
  REQUIRE(f.meshes.size() == 1);
  return f.meshes[0];
}

}  // namespace

TEST_CASE("simplify: the pillowed cube loses its buffer layer, and every step is a valid ball") {
  const QuadMesh cube = boundary("cube.mesh");
  const std::vector<Hex> start = pillowed(cube, small_mesh(cube, 1), 0, 8);
  std::string why;
  SimplifyOptions o;
  o.max_cavity = 7;
  o.time_limit_s = 20;
  int steps = 0;
  int nv = 16;
  SimplifyStats st;
  const std::vector<Hex> out = simplify_mesh(cube, start, &nv, o, &st, [&](const std::vector<Hex>& h, int n) {
    ++steps;
    std::string w;
    CHECK(valid_ball_mesh(cube, h, n, &w));
  });
  CHECK(st.hexes_before == 7);
  CHECK(st.hexes_after == static_cast<int>(out.size()));
  CHECK(out.size() < 7);
  CHECK(st.replaced == static_cast<std::uint64_t>(steps));
  CHECK(st.replaced >= 1);
  CHECK(valid_ball_mesh(cube, out, nv, &why));
  CHECK(nv == st.vertices_after);
  // Labels compact: every label below nv is used.
  std::vector<char> used(nv, 0);
  for (const Hex& h : out)
    for (int v : h) used.at(v) = 1;
  CHECK(std::count(used.begin(), used.end(), 1) == nv);
}

TEST_CASE("simplify: a pillowed hexahedron inside a block comes back, compatible with its neighbour") {
  // The cavity that helps is the pillow (7 hexahedra) and not the other
  // hexahedron: its remeshing by one hexahedron must fit the neighbour
  // (the outside relations).
  const QuadMesh block = boundary("block_2x1x1.mesh");
  const std::vector<Hex> start = pillowed(block, small_mesh(block, 2), 0, block.num_vertices());
  REQUIRE(start.size() == 8);
  int nv = block.num_vertices() + 8;
  SimplifyOptions o;
  o.max_cavity = 7;
  o.time_limit_s = 60;
  o.stop_at = 2;  // the block's smallest mesh
  SimplifyStats st;
  const std::vector<Hex> out = simplify_mesh(block, start, &nv, o, &st);
  std::string why;
  CHECK(valid_ball_mesh(block, out, nv, &why));
  CHECK(out.size() == 2);
  CHECK(nv == block.num_vertices());
}

TEST_CASE("simplify: a one-hexahedron mesh stays as it is") {
  const QuadMesh cube = boundary("cube.mesh");
  const Found one = search(Problem(cube, Limits{1, 0}));
  REQUIRE(one.meshes.size() == 1);
  int nv = 8;
  SimplifyOptions o;
  o.time_limit_s = 1;
  const std::vector<Hex> out = simplify_mesh(cube, one.meshes[0], &nv, o);
  CHECK(out == one.meshes[0]);
  CHECK(nv == 8);
}

TEST_CASE("simplify: the outside relations make the model refuse what the outside forbids") {
  // An edge the boundary has anyway changes nothing; the one hexahedron's
  // interior diagonal (v0, v6) declared a quad diagonal of an outside
  // hexahedron leaves no mesh (a pair is in one relation at most).
  const QuadMesh cube = boundary("cube.mesh");
  const Quad q = cube.quads()[0];
  const Problem pb(cube, Limits{1, 0}, {{q[0], q[1], 0}});  // an edge again: allowed
  CHECK(search(pb).meshes.size() == 1);
  const Hex h = search(Problem(cube, Limits{1, 0})).meshes[0][0];
  // the hexahedron's interior diagonal, a quad diagonal outside
  const Problem clash(cube, Limits{1, 0}, {{h[0], h[6], 1}});
  CHECK(search(clash).meshes.empty());
  CHECK_THROWS_AS(Problem(cube, Limits{1, 0}, {{0, 99, 0}}), std::invalid_argument);
  CHECK_THROWS_AS(Problem(cube, Limits{1, 0}, {{0, 1, 3}}), std::invalid_argument);
}
