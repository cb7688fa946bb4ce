// Tests of Erickson's construction (construct/): the buffer cells are
// simple spheres with the thesis's counts, the cell types are classes of
// configurations, the diagonals and the T-join do what they say,
// pillowing, the templates' refusals, and the construction on the bundled
// spheres and on random ones: a valid mesh (a ball where Regina decides)
// with H = 8n + the cells' pillowed templates.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "construct/buffer_cell.hpp"
#include "construct/cell_types.hpp"
#include "construct/diagonals.hpp"
#include "construct/erickson.hpp"
#include "construct/quad_sides.hpp"
#include "construct/t_join.hpp"
#include "construct/templates.hpp"
#include "mesh/ball_test.hpp"
#include "mesh/error.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/io.hpp"
#include "mesh/pillow.hpp"
#include "mesh/quad_mesh.hpp"
#include "mesh/topology.hpp"

using namespace hexcp;
using namespace hexcp::construct;

namespace {

std::string data_file(const std::string& rel) {
  return std::string(HEXCP_SOURCE_DIR) + "/examples/data/" + rel + ".mesh";
}

QuadMesh bundled(const std::string& name) { return QuadMesh::from_data(read_mesh(data_file(name))); }

/// The vertex pairs that are the diagonal of a quad, with their counts.
std::map<std::pair<int, int>, int> diagonal_pairs(const std::vector<Quad>& quads) {
  std::map<std::pair<int, int>, int> n;
  for (const Quad& q : quads)
    for (int d = 0; d < 2; ++d) n[{std::min(q[d], q[d + 2]), std::max(q[d], q[d + 2])}]++;
  return n;
}

MeshData as_data(const std::vector<Quad>& quads, int nv) {
  MeshData m;
  m.source = "test";
  std::mt19937 rng(nv);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int v = 0; v < nv; ++v) m.points.push_back({u(rng), u(rng), u(rng)});
  m.quads = quads;
  return m;
}

/// The quads over labels 0..V-1, in order of first use.
std::vector<Quad> compacted(std::vector<Quad> quads, int* nv) {
  std::map<int, int> to;
  for (Quad& q : quads)
    for (int& v : q) v = to.emplace(v, static_cast<int>(to.size())).first->second;
  *nv = static_cast<int>(to.size());
  return quads;
}

/// P3 (a quad replaced by a smaller copy inside and four quads around it)
/// on a random quad: four quads more, a sphere stays a sphere.
void grow_p3(std::vector<Quad>& quads, int& nv, std::mt19937& rng) {
  const int q = static_cast<int>(rng() % quads.size());
  const Quad o = quads[q];
  const Quad in{nv, nv + 1, nv + 2, nv + 3};
  nv += 4;
  quads[q] = in;
  for (int i = 0; i < 4; ++i) quads.push_back({o[i], o[(i + 1) & 3], in[(i + 1) & 3], in[i]});
}

/// P1 at a vertex c of degree >= 4: quads (c a p x) and (c x r b) around
/// it become (v a p x), (v x r b) and the new quad (c a v b): one quad and
/// one vertex more. False if the random vertex has degree 3.
bool grow_p1(std::vector<Quad>& quads, int& nv, std::mt19937& rng) {
  const int q1 = static_cast<int>(rng() % quads.size()), k = static_cast<int>(rng() % 4);
  const int c = quads[q1][k], a = quads[q1][(k + 1) & 3], x = quads[q1][(k + 3) & 3];
  int degree = 0, q2 = -1;
  for (int q = 0; q < static_cast<int>(quads.size()); ++q)
    for (int i = 0; i < 4; ++i)
      if (quads[q][i] == c) {
        ++degree;
        if (quads[q][(i + 1) & 3] == x) q2 = q;
      }
  if (degree < 4 || q2 < 0) return false;
  int b = -1;
  for (int i = 0; i < 4; ++i)
    if (quads[q2][i] == c) b = quads[q2][(i + 3) & 3];
  const int v = nv++;
  for (int q : {q1, q2})
    for (int& w : quads[q])
      if (w == c) w = v;
  quads.push_back({c, a, v, b});
  return true;
}

/// A random even quadrangulated sphere from the cube by P1 and P3.
QuadMesh random_sphere(unsigned seed, int growths) {
  const QuadMesh cube = bundled("cube");
  std::vector<Quad> quads = cube.quads();
  int nv = cube.num_vertices();
  std::mt19937 rng(seed);
  for (int g = 0; g < growths; ++g) {
    if (rng() % 2) {
      grow_p3(quads, nv, rng);
    } else {
      int done = 0;
      for (int tries = 0; tries < 100 && done < 2; ++tries) done += grow_p1(quads, nv, rng);
    }
  }
  for (int tries = 0; tries < 1000 && quads.size() % 2; ++tries) grow_p1(quads, nv, rng);  // even
  REQUIRE(quads.size() % 2 == 0);
  return QuadMesh::from_data(as_data(quads, nv));
}

long expected_hexes(const QuadMesh& b, const Construction& c, const TemplateSet& t) {
  long h = 8L * b.num_quads();
  for (std::size_t k = 0; k < c.stats.cells_by_type.size(); ++k)
    if (c.stats.cells_by_type[k])
      h += c.stats.cells_by_type[k] *
           static_cast<long>(t.of_type(static_cast<int>(k))->mesh.hexes.size() + cell_types()[k].quads);
  return h;
}

}  // namespace

TEST_CASE("buffer cells: simple spheres with 19 + s (Erickson) or 15 + s (Eppstein) quads, no diagonal twice") {
  for (CellFamily f : {CellFamily::Erickson, CellFamily::Eppstein})
    for (const CellConfig& c : all_configs(f)) {
      const CellSurface s = cell_surface(c);
      const int base = f == CellFamily::Erickson ? 19 : 15;
      CAPTURE(c.key());
      CHECK(static_cast<int>(s.quads.size()) == base + c.odd_count());
      CHECK(static_cast<int>(s.labels.size()) == base + 2 + c.odd_count());
      int nv = 0;
      const std::vector<Quad> quads = compacted(s.quads, &nv);
      const QuadMesh m = QuadMesh::from_data(as_data(quads, nv));
      CHECK(m.components().size() == 1);
      CHECK(m.components()[0].genus == 0);
      for (const auto& [pair, n] : diagonal_pairs(quads)) CHECK(n == 1);
      std::map<int, int> degree;
      for (const auto& e : m.edges()) degree[e[0]]++, degree[e[1]]++;
      for (const auto& [v, d] : degree) CHECK(d >= 3);
    }
}

TEST_CASE("cell types: four per family, the thesis's counts, every configuration in one class") {
  const auto& types = cell_types();
  REQUIRE(types.size() == 8);
  std::set<int> keys;
  for (const CellType& t : types) {
    CHECK(t.config_keys.size() == 8);
    for (int k : t.config_keys) {
      CHECK(keys.insert(k).second);
      CHECK(type_of(k).index == t.index);
      CHECK(surface_code(cell_surface(CellConfig::from_key(k)).quads) == t.code);
    }
    const bool erickson = t.representative.family == CellFamily::Erickson;
    const int s = t.representative.odd_count();
    // Table 5.2: cell 1 has 20 quads and 22 boundary vertices, cell 2 22 and 24.
    CHECK(t.quads == (erickson ? 19 : 15) + s);
    CHECK(t.vertices == (erickson ? 21 : 17) + s);
    const MeshData m = canonical_cell_mesh(t);
    CHECK(static_cast<int>(m.points.size()) == t.vertices);
    CHECK(surface_code(m.quads) == t.code);
  }
  CHECK(keys.size() == 64);
}

TEST_CASE("diagonals: the triangulation is a simplicial sphere (each edge and triangle once)") {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const QuadMesh b = seed <= 2 ? bundled(seed == 1 ? "pyramid" : "spindle") : random_sphere(seed, 6);
    if (!repeated_diagonal(b).empty()) continue;  // no mesh exists
    const std::vector<int> d = choose_diagonals(b);
    std::set<std::pair<int, int>> edges;
    for (const auto& e : b.edges()) edges.insert({e[0], e[1]});
    std::set<std::array<int, 3>> tris;
    for (int q = 0; q < b.num_quads(); ++q) {
      const Quad& v = b.quads()[q];
      const int a = v[d[q]], c = v[d[q] + 2];
      CHECK(edges.insert({std::min(a, c), std::max(a, c)}).second);
      for (int k = 0; k < 2; ++k) {
        std::array<int, 3> t;
        const auto corners = triangle_corners(d[q], k);
        for (int i = 0; i < 3; ++i) t[i] = v[corners[i]];
        std::sort(t.begin(), t.end());
        CHECK(tris.insert(t).second);
      }
    }
    CHECK(static_cast<int>(tris.size()) == 2 * b.num_quads());
    CHECK(b.num_vertices() - static_cast<int>(edges.size()) + static_cast<int>(tris.size()) == 2);
  }
}

TEST_CASE("T-join: every quad has an odd number of odd walls, by each of its three steps") {
  for (unsigned seed = 1; seed <= 30; ++seed)
    for (const TJoinOptions o : {TJoinOptions{}, TJoinOptions{false, 4096}, TJoinOptions{false, 0}, TJoinOptions{false, 3}}) {
    const QuadMesh b = seed == 1 ? bundled("block_2x2x2") : random_sphere(seed, 8);
    const QuadSides sides(b);
    const OddWalls w = odd_walls(b, sides, o);
    if (!o.match) CHECK(w.matched_quads == 0);
    long three = 0;
    for (int q = 0; q < b.num_quads(); ++q) {
      int k = 0;
      for (int i = 0; i < 4; ++i) k += w.odd[sides.edge[4 * q + i]];
      CHECK(k % 2 == 1);
      three += k == 3;
    }
    CHECK(three == w.three_odd);
    }
}

TEST_CASE("pillowing: the cube in 7 hexahedra, the 2x1x1 block in 12, both valid") {
  const QuadMesh cube = bundled("cube");
  const MeshData grid = read_mesh(data_file("grids/cube"));
  const Pillowed p = pillow_boundary(cube.quads(), grid.hexes, static_cast<int>(grid.points.size()));
  CHECK(p.hexes.size() == 7);
  CHECK(check_hex_mesh(cube, p.hexes, p.num_vertices).valid);
  const QuadMesh block = bundled("block_2x1x1");
  const MeshData g2 = read_mesh(data_file("grids/block_2x1x1"));
  const Pillowed p2 = pillow_boundary(block.quads(), g2.hexes, static_cast<int>(g2.points.size()));
  CHECK(p2.hexes.size() == 12);
  const HexMeshReport r = check_hex_mesh(block, p2.hexes, p2.num_vertices);
  CHECK(r.valid);
  CHECK(r.euler == 1);
}

TEST_CASE("templates: the built-in ones cover both families; bad ones are refused by name") {
  const TemplateSet t = TemplateSet::builtin();
  CHECK(t.missing(CellFamily::Erickson).empty());
  CHECK(t.missing(CellFamily::Eppstein).empty());
  // Every configuration's plan (its template mapped and pillowed) is a
  // valid mesh of the configuration's own surface, with and without pillows.
  for (CellFamily f : {CellFamily::Erickson, CellFamily::Eppstein})
    for (const CellConfig& cfg : all_configs(f))
      for (bool pillow : {true, false}) {
        CAPTURE(cfg.key());
        const CellPlan& plan = t.plan(cfg, pillow);
        const CellSurface surf = cell_surface(cfg);
        std::map<int, int> to;  // role labels, then interior ones, compacted
        for (int l : surf.labels) to.emplace(l, static_cast<int>(to.size()));
        const int nb = static_cast<int>(to.size());
        std::vector<Quad> quads = surf.quads;
        for (Quad& q : quads)
          for (int& v : q) v = to.at(v);
        std::vector<Hex> hexes = plan.hexes;
        for (Hex& h : hexes)
          for (int& v : h) v = v < role::count ? to.at(v) : nb + v - role::count;
        MeshData data = as_data(quads, nb);  // on the cube: the top (z = 1) outward
        for (const auto& [l, v] : to) data.points[v] = surf.cube[l];
        const QuadMesh b = QuadMesh::from_data(data);
        REQUIRE(b.quads()[0] == quads[0]);
        const HexMeshReport r = check_hex_mesh(b, hexes, nb + plan.interior, 1);
        CHECK_MESSAGE(r.valid, (r.failures.empty() ? "" : r.failures[0]));
        CHECK_FALSE(r.mirrored);
        CHECK(hexes.size() == plan.from->mesh.hexes.size() + (pillow ? quads.size() : 0));
      }
  MeshData cube = read_mesh(data_file("grids/cube"));
  cube.source = "not-a-cell.mesh";
  TemplateSet s;
  CHECK_THROWS_WITH_AS(s.add(cube), doctest::Contains("not-a-cell.mesh: its boundary"), InputError);
  MeshData broken = t.of_type(0)->mesh;
  broken.source = "broken.mesh";
  broken.hexes.pop_back();
  CHECK_THROWS_WITH_AS(s.add(broken), doctest::Contains("broken.mesh: not a valid mesh"), InputError);
  CHECK_THROWS_AS(s.plan(CellConfig{}), std::runtime_error);
}

TEST_CASE("construct: valid meshes of the bundled spheres and of random ones, H = 8n + the cells'") {
  const TemplateSet t = TemplateSet::builtin();
  std::vector<QuadMesh> inputs;
  for (const char* n : {"cube", "spindle", "pyramid", "block_2x1x1", "block_3x1x1", "block_2x2x1", "block_2x2x2"})
    inputs.push_back(bundled(n));
  for (unsigned seed = 1; seed <= 20; ++seed) inputs.push_back(random_sphere(100 + seed, 4 + seed % 5));
  int refused = 0;
  for (const QuadMesh& b : inputs)
    for (CellFamily family : {CellFamily::Erickson, CellFamily::Eppstein}) {
    CAPTURE(b.num_quads());
    CAPTURE(family_name(family));
    ConstructOptions o;
    o.family = family;
    if (const std::string why = construct_refusal(b); !why.empty()) {
      // P1 can make two quads share a diagonal: no mesh exists, as the search's Problem says too.
      CHECK(why.find("is the diagonal of another quad") != std::string::npos);
      CHECK_THROWS_AS(erickson_construct(b, t, o), InputError);
      refused += family == CellFamily::Erickson;
      continue;
    }
    const Construction c = erickson_construct(b, t, o);
    const HexMeshReport r = check_hex_mesh(b, c.hexes, c.num_vertices, 3);
    CHECK_MESSAGE(r.valid, (r.failures.empty() ? "" : r.failures[0]));
    CHECK(r.euler == 1);
    const TopologyReport topo = check_topology(b.quads(), c.hexes, c.num_vertices);
    CHECK(topo.bipartite);
    CHECK(topo.even_2cycles);
    CHECK(c.stats.hexes == expected_hexes(b, c, t));
    CHECK(c.stats.tet_hexes == 8L * b.num_quads());
    for (int v = 0; v < b.num_vertices(); ++v) CHECK(c.points[v].x == b.points()[v].x);
    }
  CHECK(refused <= 5);
  if (regina_available()) {
    const QuadMesh cube = bundled("cube");
    const Construction c = erickson_construct(cube, t);
    CHECK(regina_is_ball(c.hexes, c.num_vertices) == BallAnswer::Ball);
  }
}

TEST_CASE("construct: an odd surface and a torus are refused") {
  const TemplateSet t = TemplateSet::builtin();
  CHECK(construct_refusal(bundled("torus_ring")).find("genus 1") != std::string::npos);
  CHECK_THROWS_AS(erickson_construct(bundled("torus_ring"), t), InputError);
  // A sphere of 11 quads: the cube with one P3 growth, then one P1.
  std::vector<Quad> quads = bundled("cube").quads();
  int nv = 8;
  std::mt19937 rng(3);
  grow_p3(quads, nv, rng);
  for (int tries = 0; tries < 1000 && quads.size() % 2 == 0; ++tries) grow_p1(quads, nv, rng);
  REQUIRE(quads.size() == 11);
  const QuadMesh odd = QuadMesh::from_data(as_data(quads, nv));
  CHECK(construct_refusal(odd) == "no mesh exists: an odd number of quads");
  CHECK_THROWS_WITH_AS(erickson_construct(odd, t), doctest::Contains("an odd number of quads"), InputError);
}
