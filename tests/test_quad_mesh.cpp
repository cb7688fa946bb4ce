// Tests of QuadMesh: the figures of the bundled boundaries, outward
// orientation, and every class of bad input with its exact message.
#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "mesh/error.hpp"
#include "mesh/io.hpp"
#include "mesh/quad_mesh.hpp"

using hexcp::InputError;
using hexcp::MeshData;
using hexcp::Quad;
using hexcp::QuadMesh;
using hexcp::Vec3;

namespace {

std::string example(const std::string& name) {
  return std::string(HEXCP_SOURCE_DIR) + "/examples/data/" + name + ".mesh";
}

MeshData load(const std::string& name) { return hexcp::read_mesh(example(name)); }

/// MeshData named "t.mesh" whose vertex v sits on line 10 + v and quad q on
/// line 100 + q (1-based v, q as in a file), so messages carry line numbers.
MeshData make(std::vector<Vec3> points, std::vector<Quad> quads) {
  MeshData d;
  d.source = "t.mesh";
  d.points = std::move(points);
  d.quads = std::move(quads);
  for (size_t v = 0; v < d.points.size(); ++v) d.point_line.push_back(11 + static_cast<int>(v));
  for (size_t q = 0; q < d.quads.size(); ++q) d.quad_line.push_back(101 + static_cast<int>(q));
  return d;
}

/// The unit cube [0,1]^3 scaled by s and shifted by o, vertices numbered
/// from `first`: 8 points (x fastest, then y, then z) and its 6 outward quads.
void add_cube(MeshData& d, double s, Vec3 o, int first) {
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) d.points.push_back({o.x + s * i, o.y + s * j, o.z + s * k});
  // VTK hex (0,1,3,2, 4,5,7,6) in this numbering; its outward faces.
  const int h[8] = {0, 1, 3, 2, 4, 5, 7, 6};
  const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                       {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (auto& q : f) d.quads.push_back({first + h[q[0]], first + h[q[1]], first + h[q[2]], first + h[q[3]]});
}

MeshData cube_data() {
  MeshData d;
  add_cube(d, 1, {0, 0, 0}, 0);
  return make(d.points, d.quads);
}

double volume(const QuadMesh& m, int component) {
  return hexcp::signed_volume(m.points(), m.quads(), m.components()[component].quads);
}

double total_volume(const QuadMesh& m) {
  std::vector<int> all(m.num_quads());
  for (int q = 0; q < m.num_quads(); ++q) all[q] = q;
  return hexcp::signed_volume(m.points(), m.quads(), all);
}

/// Each undirected edge is traversed once in each direction.
bool consistently_oriented(const QuadMesh& m) {
  std::vector<std::array<int, 2>> dir;
  for (auto& q : m.quads())
    for (int i = 0; i < 4; ++i) dir.push_back({q[i], q[(i + 1) % 4]});
  std::sort(dir.begin(), dir.end());
  if (std::adjacent_find(dir.begin(), dir.end()) != dir.end()) return false;
  for (auto [a, b] : dir)
    if (!std::binary_search(dir.begin(), dir.end(), std::array<int, 2>{b, a})) return false;
  return true;
}

bool colouring_proper(const QuadMesh& m) {
  for (auto [a, b] : m.edges())
    if (m.colouring()[a] < 0 || m.colouring()[a] == m.colouring()[b]) return false;
  return true;
}

struct Figures {
  const char* name;
  int v, e, f, genus;
  double vol;
};

}  // namespace

TEST_CASE("QuadMesh: figures of the bundled boundaries") {
  const Figures all[] = {
      {"cube", 8, 12, 6, 0, 1.0},          {"block_2x1x1", 12, 20, 10, 0, 2.0},
      {"block_3x1x1", 16, 28, 14, 0, 3.0}, {"block_2x2x1", 18, 32, 16, 0, 4.0},
      {"block_2x2x2", 26, 48, 24, 0, 8.0}, {"pyramid", 18, 32, 16, 0, 4.0 / 3.0},
      {"spindle", 10, 16, 8, 0, -1.0},     {"torus_ring", 32, 64, 32, 1, 8.0},
  };
  for (const auto& fig : all) {
    CAPTURE(fig.name);
    QuadMesh m = QuadMesh::from_data(load(fig.name));
    CHECK(m.source() == example(fig.name));
    CHECK(m.num_vertices() == fig.v);
    CHECK(m.num_edges() == fig.e);
    CHECK(m.num_quads() == fig.f);
    REQUIRE(m.components().size() == 1);
    const auto& c = m.components()[0];
    CHECK(static_cast<int>(c.vertices.size()) == fig.v);
    CHECK(c.num_edges == fig.e);
    CHECK(static_cast<int>(c.quads.size()) == fig.f);
    CHECK(c.euler == 2 - 2 * fig.genus);
    CHECK(c.genus == fig.genus);
    CHECK(c.nesting == 0);
    CHECK(c.bipartite);
    CHECK(m.bipartite());
    CHECK(colouring_proper(m));
    CHECK(m.num_quads() % 2 == 0);
    CHECK(m.bounds_balls() == (fig.genus == 0));
    CHECK(m.outward_known());
    // The files are written outward: nothing to reorient.
    CHECK(m.reoriented_quads() == 0);
    CHECK(consistently_oriented(m));
    CHECK(volume(m, 0) > 0);
    if (fig.vol > 0) CHECK(volume(m, 0) == doctest::Approx(fig.vol));
    // Edges sorted, each (a < b).
    CHECK(std::is_sorted(m.edges().begin(), m.edges().end()));
    for (auto [a, b] : m.edges()) CHECK(a < b);
    // to_data round trip.
    MeshData d = m.to_data();
    CHECK(d.quads == m.quads());
    CHECK(d.hexes.empty());
    QuadMesh again = QuadMesh::from_data(d);
    CHECK(again.quads() == m.quads());
    CHECK(again.reoriented_quads() == 0);
  }
}

TEST_CASE("QuadMesh: Schneiders' pyramid and the spindle in detail") {
  QuadMesh p = QuadMesh::from_data(load("pyramid"));
  CHECK(p.num_vertices() == 18);
  CHECK(p.num_edges() == 32);
  CHECK(p.num_quads() == 16);
  CHECK(p.components().size() == 1);
  CHECK(p.components()[0].genus == 0);
  CHECK(p.bipartite());
  // Degree 3: the 4 base corners and the 4 centroids; degree 4: the other
  // 10 (apex, base centre, base and lateral edge midpoints).
  std::vector<int> deg(18, 0);
  for (auto [a, b] : p.edges()) ++deg[a], ++deg[b];
  CHECK(std::count(deg.begin(), deg.end(), 3) == 8);
  CHECK(std::count(deg.begin(), deg.end(), 4) == 10);

  QuadMesh s = QuadMesh::from_data(load("spindle"));
  CHECK(s.num_vertices() == 10);
  CHECK(s.num_edges() == 16);
  CHECK(s.num_quads() == 8);
  CHECK(s.components()[0].genus == 0);
  CHECK(s.bipartite());
  CHECK(volume(s, 0) > 0);
  // Apexes of degree 4, ring vertices of degree 3.
  std::vector<int> sdeg(10, 0);
  for (auto [a, b] : s.edges()) ++sdeg[a], ++sdeg[b];
  CHECK(std::count(sdeg.begin(), sdeg.end(), 4) == 2);
  CHECK(std::count(sdeg.begin(), sdeg.end(), 3) == 8);
}

TEST_CASE("QuadMesh: reversed and partly flipped input is oriented outward") {
  for (const char* name : {"cube", "block_2x2x2", "pyramid", "spindle", "torus_ring"}) {
    CAPTURE(name);
    const MeshData base = load(name);
    const auto& original = base.quads;
    const int nq = static_cast<int>(original.size());
    {  // all reversed
      MeshData d = base;
      for (auto& q : d.quads) std::reverse(q.begin(), q.end());
      QuadMesh m = QuadMesh::from_data(d);
      CHECK(m.reoriented_quads() == nq);
      CHECK(m.quads() == original);
      CHECK(volume(m, 0) > 0);
    }
    {  // all reversed and rotated: reoriented, not restored verbatim
      MeshData d = base;
      for (auto& q : d.quads) {
        std::reverse(q.begin(), q.end());
        std::rotate(q.begin(), q.begin() + 1, q.end());
      }
      QuadMesh m = QuadMesh::from_data(d);
      CHECK(m.reoriented_quads() == nq);
      CHECK(volume(m, 0) > 0);
      CHECK(consistently_oriented(m));
    }
    {  // partly flipped: quads 1, 4, 7, ... (0-based 0, 3, 6, ...)
      MeshData d = base;
      int flipped = 0;
      for (int q = 0; q < nq; q += 3, ++flipped) std::reverse(d.quads[q].begin(), d.quads[q].end());
      QuadMesh m = QuadMesh::from_data(d);
      CHECK(m.reoriented_quads() == flipped);
      CHECK(m.quads() == original);
      CHECK(volume(m, 0) > 0);
      CHECK(consistently_oriented(m));
    }
    {  // all but the first flipped
      MeshData d = base;
      for (int q = 1; q < nq; ++q) std::reverse(d.quads[q].begin(), d.quads[q].end());
      QuadMesh m = QuadMesh::from_data(d);
      CHECK(m.reoriented_quads() == nq - 1);
      CHECK(m.quads() == original);
      CHECK(volume(m, 0) > 0);
    }
  }
}

TEST_CASE("QuadMesh: a cube inside a cube is a hollow ball, the inner sphere oriented inward") {
  MeshData d;
  add_cube(d, 3, {-1, -1, -1}, 0);  // outer: [-1,2]^3
  add_cube(d, 1, {0, 0, 0}, 8);     // inner: [0,1]^3
  SUBCASE("both given outward") {
    QuadMesh m = QuadMesh::from_data(make(d.points, d.quads));
    REQUIRE(m.components().size() == 2);
    CHECK(m.outward_known());
    CHECK(m.components()[0].nesting == 0);
    CHECK(m.components()[1].nesting == 1);
    CHECK(volume(m, 0) == doctest::Approx(27.0));
    CHECK(volume(m, 1) == doctest::Approx(-1.0));
    CHECK(total_volume(m) == doctest::Approx(26.0));
    CHECK(m.reoriented_quads() == 6);
    CHECK_FALSE(m.bounds_balls());
    for (const auto& c : m.components()) {
      CHECK(c.genus == 0);
      CHECK(c.vertices.size() == 8);
      CHECK(c.quads.size() == 6);
      CHECK(c.num_edges == 12);
    }
    CHECK(m.vertex_component()[0] == 0);
    CHECK(m.vertex_component()[15] == 1);
  }
  SUBCASE("the inner one listed first and both reversed") {
    MeshData e;
    add_cube(e, 1, {0, 0, 0}, 0);
    add_cube(e, 3, {-1, -1, -1}, 8);
    for (auto& q : e.quads) std::reverse(q.begin(), q.end());
    QuadMesh m = QuadMesh::from_data(make(e.points, e.quads));
    REQUIRE(m.components().size() == 2);
    CHECK(m.components()[0].nesting == 1);
    CHECK(m.components()[1].nesting == 0);
    CHECK(volume(m, 0) == doctest::Approx(-1.0));
    CHECK(volume(m, 1) == doctest::Approx(27.0));
    CHECK(m.reoriented_quads() == 6);
  }
  SUBCASE("two disjoint cubes bound two balls") {
    MeshData e;
    add_cube(e, 1, {0, 0, 0}, 0);
    add_cube(e, 1, {3, 0, 0}, 8);
    QuadMesh m = QuadMesh::from_data(make(e.points, e.quads));
    REQUIRE(m.components().size() == 2);
    CHECK(m.components()[0].nesting == 0);
    CHECK(m.components()[1].nesting == 0);
    CHECK(volume(m, 0) == doctest::Approx(1.0));
    CHECK(volume(m, 1) == doctest::Approx(1.0));
    CHECK(m.bounds_balls());
    CHECK(m.reoriented_quads() == 0);
  }
}

TEST_CASE("QuadMesh: degenerate coordinates leave the orientation unknown") {
  MeshData d = cube_data();
  for (auto& p : d.points) p = {0, 0, 0};
  QuadMesh m = QuadMesh::from_data(d);
  CHECK_FALSE(m.outward_known());
  CHECK(m.components()[0].nesting == -1);
  CHECK(consistently_oriented(m));
}

TEST_CASE("QuadMesh: bad input, one exact message per class") {
  SUBCASE("empty surface") {
    CHECK_THROWS_WITH_AS(QuadMesh::from_data(make({}, {})),
                         "t.mesh: the surface has no quadrilaterals", InputError);
    MeshData d = cube_data();
    d.quads.clear();
    d.quad_line.clear();
    CHECK_THROWS_WITH_AS(QuadMesh::from_data(d), "t.mesh: the surface has no quadrilaterals",
                         InputError);
  }
  SUBCASE("quad with a repeated vertex") {
    MeshData d = cube_data();
    d.quads[2] = {0, 1, 5, 1};
    CHECK_THROWS_WITH_AS(QuadMesh::from_data(d), "t.mesh:103: quad 3 (1 2 6 2) has vertex 2 twice",
                         InputError);
  }
  SUBCASE("vertex index out of range") {
    MeshData d = cube_data();
    d.quads[4][2] = 8;
    CHECK_THROWS_WITH_AS(QuadMesh::from_data(d),
                         "t.mesh:105: quad 5: vertex index 9 out of range 1..8", InputError);
    d.quads[4][2] = -1;  // 0 in a file
    CHECK_THROWS_WITH_AS(QuadMesh::from_data(d),
                         "t.mesh:105: quad 5: vertex index 0 out of range 1..8", InputError);
  }
  SUBCASE("unused vertex") {
    MeshData d = cube_data();
    d.points.push_back({5, 5, 5});
    d.point_line.push_back(19);
    CHECK_THROWS_WITH_AS(QuadMesh::from_data(d), "t.mesh:19: vertex 9 is in no quadrilateral",
                         InputError);
  }
  SUBCASE("edge in one quad: a hole") {
    // The cube without its top (quad 2: 5 6 8 7 in file numbering).
    MeshData d = cube_data();
    d.quads.erase(d.quads.begin() + 1);
    d = make(d.points, d.quads);
    // Edges of the top, in sorted order: (5, 6) first; it is in quad 2 now
    // (the former quad 3, 1 2 6 5).
    CHECK_THROWS_WITH_AS(QuadMesh::from_data(d),
                         "t.mesh:102: edge (5, 6) lies in 1 quadrilateral (quad 2); a closed "
                         "surface needs exactly 2: the surface has a hole there",
                         InputError);
  }
  SUBCASE("edge in three quads") {
    // The boundary of two stacked cubes plus the square between them: each
    // of its 4 edges lies in 3 quads.
    MeshData d;
    add_cube(d, 1, {0, 0, 0}, 0);                  // vertices 1..8 (file), z = 0, 1
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) d.points.push_back({double(i), double(j), 2.0});  // 9..12
    // Keep the lower cube without its top, add the upper cube's 5 faces
    // and the middle square (the lower cube's top) last.
    std::vector<Quad> q = {d.quads[0], d.quads[2], d.quads[3], d.quads[4], d.quads[5]};
    const int h[8] = {4, 5, 7, 6, 8, 9, 11, 10};   // upper cube, VTK order, 0-based
    const int f[5][4] = {{4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
    for (auto& c : f) q.push_back({h[c[0]], h[c[1]], h[c[2]], h[c[3]]});
    q.push_back(d.quads[1]);                       // 5 6 8 7, the middle square
    MeshData m = make(d.points, q);
    CHECK_THROWS_WITH_AS(QuadMesh::from_data(m),
                         "t.mesh:102: edge (5, 6) lies in 3 quadrilaterals (quad 2, quad 7, "
                         "quad 11); a closed surface needs exactly 2",
                         InputError);
    // Without the middle square it is a valid block.
    q.pop_back();
    QuadMesh ok = QuadMesh::from_data(make(d.points, q));
    CHECK(ok.num_edges() == 20);
    CHECK(volume(ok, 0) == doctest::Approx(2.0));
  }
  SUBCASE("pinched vertex: two cubes sharing one vertex") {
    MeshData d;
    add_cube(d, 1, {0, 0, 0}, 0);    // (1,1,1) is vertex 8 (file numbering)
    MeshData e;
    add_cube(e, 1, {1, 1, 1}, 0);    // its vertex 1 is (1,1,1)
    std::vector<int> map(8);
    map[0] = 7;
    for (int v = 1; v < 8; ++v) {
      map[v] = static_cast<int>(d.points.size());
      d.points.push_back(e.points[v]);
    }
    for (auto q : e.quads) d.quads.push_back({map[q[0]], map[q[1]], map[q[2]], map[q[3]]});
    CHECK_THROWS_WITH_AS(QuadMesh::from_data(make(d.points, d.quads)),
                         "t.mesh:18: vertex 8 is not a manifold vertex: its quadrilaterals form "
                         "more than one fan (the surface is pinched there)",
                         InputError);
  }
  SUBCASE("non-orientable: a quadrangulated Klein bottle") {
    // A 4x4 grid on the square, (i, j) with i, j mod 4, glued as a Klein
    // bottle: (i, 4) ~ (i, 0) and (4, j) ~ (0, -j mod 4). Every edge in two
    // quads, every vertex link a 4-cycle, V = 16, E = 32, F = 16.
    auto id = [](int i, int j) {
      if (i == 4) {
        i = 0;
        j = (4 - j) % 4;
      }
      return 4 * i + (j % 4);
    };
    std::vector<Vec3> pts;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) pts.push_back({double(i), double(j), 0});
    std::vector<Quad> q;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) q.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    MeshData d = make(pts, q);
    CHECK_THROWS_WITH_AS(QuadMesh::from_data(d),
                         "t.mesh:112: the surface is not orientable: quad 12 (12 16 13 9) "
                         "cannot be oriented consistently with quad 8 (8 12 9 5) across edge "
                         "(12, 9)",
                         InputError);
    // The same grid glued without the twist is a torus, accepted.
    auto tid = [](int i, int j) { return 4 * (i % 4) + (j % 4); };
    std::vector<Quad> t;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) t.push_back({tid(i, j), tid(i + 1, j), tid(i + 1, j + 1), tid(i, j + 1)});
    QuadMesh torus = QuadMesh::from_data(make(pts, t));
    CHECK(torus.num_edges() == 32);
    CHECK(torus.components()[0].genus == 1);
    CHECK_FALSE(torus.outward_known());  // flat coordinates
  }
}
