// Tests of check_hex_mesh: the bundled grids are valid meshes of their
// boundaries, and one crafted invalid mesh per rule is rejected with a
// failure naming that rule.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "mesh/hex_pattern.hpp"
#include "mesh/io.hpp"
#include "mesh/quad_mesh.hpp"

using hexcp::check_hex_mesh;
using hexcp::Hex;
using hexcp::HexMeshReport;
using hexcp::MeshData;
using hexcp::Quad;
using hexcp::QuadMesh;

namespace {

std::string data_file(const std::string& rel) {
  return std::string(HEXCP_SOURCE_DIR) + "/examples/data/" + rel + ".mesh";
}

QuadMesh boundary(const std::string& name) {
  return QuadMesh::from_data(hexcp::read_mesh(data_file(name)));
}

MeshData grid(const std::string& name) { return hexcp::read_mesh(data_file("grids/" + name)); }

/// True if some failure contains `text`.
bool mentions(const HexMeshReport& r, const std::string& text) {
  return std::any_of(r.failures.begin(), r.failures.end(),
                     [&](const std::string& f) { return f.find(text) != std::string::npos; });
}

std::string all_failures(const HexMeshReport& r) {
  std::string s;
  for (auto& f : r.failures) s += f + "\n";
  return s;
}

/// The unit cube of examples/data/cube.mesh (vertices by z, then y, then x)
/// as one positive hexahedron.
const Hex cube_hex{0, 1, 3, 2, 4, 5, 7, 6};

struct Expect {
  const char* name;
  long v, e, f, h, interior, euler;
};

}  // namespace

TEST_CASE("check_hex_mesh: the bundled grids are valid") {
  const Expect all[] = {
      {"cube", 8, 12, 6, 1, 0, 1},          {"block_2x1x1", 12, 20, 11, 2, 0, 1},
      {"block_3x1x1", 16, 28, 16, 3, 0, 1}, {"block_2x2x1", 18, 33, 20, 4, 0, 1},
      {"block_2x2x2", 27, 54, 36, 8, 1, 1}, {"torus_ring", 32, 64, 40, 8, 0, 0},
  };
  for (const auto& x : all) {
    CAPTURE(x.name);
    QuadMesh b = boundary(x.name);
    MeshData g = grid(x.name);
    // The grid repeats the boundary: its first nb vertices and its quads.
    REQUIRE(g.points.size() >= static_cast<size_t>(b.num_vertices()));
    for (int v = 0; v < b.num_vertices(); ++v) {
      CHECK(g.points[v].x == b.points()[v].x);
      CHECK(g.points[v].y == b.points()[v].y);
      CHECK(g.points[v].z == b.points()[v].z);
    }
    CHECK(g.quads == b.quads());
    HexMeshReport r = check_hex_mesh(b, g.hexes, static_cast<int>(g.points.size()));
    INFO(all_failures(r));
    CHECK(r.valid);
    CHECK(r.failures.empty());
    CHECK_FALSE(r.mirrored);
    CHECK(r.vertices == x.v);
    CHECK(r.edges == x.e);
    CHECK(r.faces == x.f);
    CHECK(r.hexes == x.h);
    CHECK(r.interior_vertices == x.interior);
    CHECK(r.euler == x.euler);
    CHECK(static_cast<long>(hexcp::hex_edges(g.hexes).size()) == x.e);

    // The same hexahedra with every one mirrored (top and bottom swapped)
    // are a valid mesh too, reported as mirrored.
    std::vector<Hex> m = g.hexes;
    for (auto& h : m) std::rotate(h.begin(), h.begin() + 4, h.end());
    HexMeshReport rm = check_hex_mesh(b, m, static_cast<int>(g.points.size()));
    INFO(all_failures(rm));
    CHECK(rm.valid);
    CHECK(rm.mirrored);
    CHECK(rm.euler == x.euler);

    // The grid's own quads (read back) give the same boundary.
    QuadMesh b2 = QuadMesh::from_data([&] {
      MeshData d = g;
      d.points.resize(b.num_vertices());
      d.hexes.clear();
      return d;
    }());
    CHECK(b2.quads() == b.quads());
  }
}

TEST_CASE("hex_faces and hex_edges follow the cube pattern") {
  const Hex h{10, 11, 12, 13, 14, 15, 16, 17};
  auto f = hexcp::hex_faces(h);
  REQUIRE(f.size() == 6);
  CHECK(f[0] == Quad{10, 13, 12, 11});
  CHECK(f[1] == Quad{14, 15, 16, 17});
  auto e = hexcp::hex_edges({h});
  CHECK(e.size() == 12);
  for (auto [a, b] : e) CHECK(a < b);
  // Two hexahedra sharing a face: 12 + 12 - 4 edges.
  CHECK(hexcp::hex_edges({h, Hex{14, 15, 16, 17, 18, 19, 20, 21}}).size() == 20);
}

TEST_CASE("check_hex_mesh: one invalid mesh per rule") {
  const QuadMesh cube = boundary("cube");

  SUBCASE("two hexahedra sharing only two diagonal vertices of a face") {
    // Vertices 1 and 4 (file numbering) are a diagonal of the bottom face of
    // both.
    const Hex b{0, 8, 3, 9, 10, 11, 12, 13};
    HexMeshReport r = check_hex_mesh(cube, {cube_hex, b}, 14);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "hexahedron 1 and hexahedron 2 share vertices 1 and 4 that are not an edge "
                      "of both"));
  }
  SUBCASE("two hexahedra sharing an edge of one that is a diagonal of the other") {
    // 1-2 is an edge of the cube, 0-2 (local) a face diagonal of b.
    const Hex b{0, 8, 1, 9, 10, 11, 12, 13};
    HexMeshReport r = check_hex_mesh(cube, {cube_hex, b}, 14);
    CHECK(mentions(r, "share vertices 1 and 2 that are not an edge of both"));
  }
  SUBCASE("two hexahedra sharing 3 vertices") {
    const Hex b{0, 1, 3, 8, 9, 10, 11, 12};
    HexMeshReport r = check_hex_mesh(cube, {cube_hex, b}, 13);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "hexahedron 1 and hexahedron 2 share 3 vertices, which is not a vertex, an "
                      "edge or a face of both"));
  }
  SUBCASE("two hexahedra sharing 4 vertices that are not a face") {
    // The cube's bottom 1 2 4 3 sits on b's local 0, 5, 2, 7: a tetrahedron
    // of alternate corners of b, not a face.
    const Hex b{0, 8, 3, 9, 10, 1, 11, 2};
    HexMeshReport r = check_hex_mesh(cube, {cube_hex, b}, 12);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "hexahedron 1 and hexahedron 2 share 4 vertices that are not a face of both"));
  }
  SUBCASE("two hexahedra sharing the vertices of a face as different 4-cycles") {
    // b's bottom face has the cube's top vertices 5 6 8 7 in the order 5 6 7 8.
    const Hex b{4, 5, 6, 7, 8, 9, 10, 11};
    HexMeshReport r = check_hex_mesh(cube, {cube_hex, b}, 12);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "hexahedron 1 and hexahedron 2 share the vertices of a face but not the same "
                      "4-cycle"));
    // The shared vertices are the cube's top quad, now in two hexahedra.
    CHECK(mentions(r, "boundary quad 2 (5 6 8 7) lies in two hexahedra (1, 2)"));
  }
  SUBCASE("a face in three hexahedra") {
    const Hex b{4, 5, 7, 6, 8, 9, 11, 10}, c{4, 5, 7, 6, 12, 13, 15, 14};
    HexMeshReport r = check_hex_mesh(cube, {cube_hex, b, c}, 16);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "face (5 6 8 7) lies in 3 hexahedra (1, 2, 3)"));
  }
  SUBCASE("a missing boundary quad") {
    const QuadMesh b = boundary("block_2x1x1");
    MeshData g = grid("block_2x1x1");
    HexMeshReport r = check_hex_mesh(b, {g.hexes[0]}, 12);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    // The second cube's 5 boundary quads are in no hexahedron.
    int missing = 0;
    for (auto& f : r.failures)
      if (f.find("is in no hexahedron") != std::string::npos) ++missing;
    CHECK(missing == 5);
    CHECK(mentions(r, "boundary quad "));
  }
  SUBCASE("no hexahedra at all") {
    HexMeshReport r = check_hex_mesh(cube, {}, 8);
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "the mesh has no hexahedra"));
    CHECK(mentions(r, "boundary quad 1 (1 3 4 2) is in no hexahedron"));
  }
  SUBCASE("a boundary quad in two hexahedra") {
    // A second hexahedron on top of the cube, across its top quad.
    const Hex b{4, 5, 7, 6, 8, 9, 11, 10};
    HexMeshReport r = check_hex_mesh(cube, {cube_hex, b}, 12);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "boundary quad 2 (5 6 8 7) lies in two hexahedra (1, 2)"));
  }
  SUBCASE("an interior face traversed twice in the same direction") {
    // The 2x1x1 grid with its second hexahedron mirrored: the shared face
    // runs the same way in both; the second one's boundary faces then run
    // against the boundary, which is the only other failure.
    const QuadMesh b = boundary("block_2x1x1");
    MeshData g = grid("block_2x1x1");
    std::rotate(g.hexes[1].begin(), g.hexes[1].begin() + 4, g.hexes[1].end());
    HexMeshReport r = check_hex_mesh(b, g.hexes, 12);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(r.failures.size() == 2);
    CHECK(mentions(r, "is traversed in the same direction by both (the mesh is not oriented)"));
    CHECK(mentions(r, "the hexahedra are not oriented alike: 5 boundary faces run with the "
                      "boundary and 5 against it"));
  }
  SUBCASE("a hexahedron with a repeated vertex") {
    HexMeshReport r = check_hex_mesh(cube, {Hex{0, 1, 3, 2, 4, 5, 7, 7}}, 8);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "hexahedron 1: vertex 8 appears twice"));
  }
  SUBCASE("a vertex index out of range") {
    HexMeshReport r = check_hex_mesh(cube, {Hex{0, 1, 3, 2, 4, 5, 7, 8}}, 8);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "hexahedron 1: vertex index 9 out of range 1..8"));
    HexMeshReport r2 = check_hex_mesh(cube, {Hex{-1, 1, 3, 2, 4, 5, 7, 6}}, 8);
    CHECK(mentions(r2, "hexahedron 1: vertex index 0 out of range 1..8"));
  }
  SUBCASE("an unused interior vertex") {
    HexMeshReport r = check_hex_mesh(cube, {cube_hex}, 9);
    CHECK_FALSE(r.valid);
    REQUIRE(r.failures.size() == 1);
    CHECK(r.failures[0] == "interior vertex 9 is in no hexahedron");
  }
  SUBCASE("fewer vertices than the boundary") {
    HexMeshReport r = check_hex_mesh(cube, {cube_hex}, 7);
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "the mesh has 7 vertices, fewer than the boundary's 8"));
  }
  SUBCASE("a face in one hexahedron that is not a boundary quad") {
    // The cube cut into two stacked hexahedra: their side faces are not
    // the cube's quads (which are in no hexahedron).
    const Hex lower{0, 1, 3, 2, 8, 9, 11, 10}, upper{8, 9, 11, 10, 4, 5, 7, 6};
    HexMeshReport r = check_hex_mesh(cube, {lower, upper}, 12);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "face (1 2 10 9) of hexahedron 1 lies in one hexahedron but is not a "
                      "boundary quad"));
    CHECK(mentions(r, "boundary quad 3 (1 2 6 5) is in no hexahedron"));
  }
  SUBCASE("a face with a boundary quad's vertices as another 4-cycle") {
    // The cube with its bottom corners 3 and 4 swapped.
    HexMeshReport r = check_hex_mesh(cube, {Hex{0, 1, 2, 3, 4, 5, 7, 6}}, 8);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "has the vertices of boundary quad 1 but is another 4-cycle"));
  }
  SUBCASE("the failure list is capped") {
    const Hex lower{0, 1, 3, 2, 8, 9, 11, 10}, upper{8, 9, 11, 10, 4, 5, 7, 6};
    HexMeshReport r = check_hex_mesh(cube, {lower, upper}, 12, 2);
    CHECK_FALSE(r.valid);
    REQUIRE(r.failures.size() == 3);
    CHECK(r.failures[2] == "... (more failures)");
  }
}
