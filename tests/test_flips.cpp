// hexcp tests: the six quad flips of Figure 32 (shelling/flips.hpp), each
// on a crafted surface, with the hexahedron inserted and the surface after.
#include <doctest/doctest.h>

#include <algorithm>

#include "mesh/hex_pattern.hpp"
#include "lattice_polycube.hpp"
#include "search_util.hpp"
#include "shelling/flips.hpp"
#include "shelling/state.hpp"
#include "symmetry/automorphisms.hpp"

using namespace hexcp;
using namespace hexcp::test;
using shell::Flip;
using shell::Pattern;

namespace {

std::multiset<std::uint64_t> keys(const std::vector<Quad>& quads) {
  std::multiset<std::uint64_t> k;
  for (const Quad& q : quads) k.insert(shell::quad_key(q));
  return k;
}

/// The flips of one pattern on the polycube's surface.
std::vector<Flip> flips_of(const Polycube& p, Pattern pat, sym::QuadGraph& g) {
  REQUIRE(g.build(p.data.quads));
  std::vector<Flip> all, out;
  shell::find_flips(g, static_cast<int>(p.data.points.size()), all);
  for (const Flip& f : all)
    if (f.pattern == pat) out.push_back(f);
  return out;
}

/// The surface after f, checked: a valid sphere with |Q| - k + (6 - k)
/// quads, and before + after = the hexahedron's 6 faces.
std::vector<Quad> check_flip(const Polycube& p, const sym::QuadGraph& g, const Flip& f) {
  std::vector<Quad> after;
  shell::apply_flip(g, f, after);
  const int k = std::popcount(static_cast<unsigned>(f.glued));
  CHECK(static_cast<int>(after.size()) == g.num_quads() - k + (6 - k));
  std::vector<Quad> faces;
  for (int face = 0; face < 6; ++face) {
    const auto& c = cube::faces[face];
    const Quad q{f.hex[c[0]], f.hex[c[1]], f.hex[c[2]], f.hex[c[3]]};
    faces.push_back(q);
    if (f.is_glued(face)) CHECK(keys(p.data.quads).count(shell::quad_key(q)) == 1);
    else CHECK(keys(after).count(shell::quad_key(q)) == 1);
  }
  CHECK(std::set<int>(f.hex.begin(), f.hex.end()).size() == 8);
  if (!after.empty()) {
    MeshData d;
    d.points.resize(*std::max_element(f.hex.begin(), f.hex.end()) + 1 + p.data.points.size());
    d.quads = after;
    // Relabel densely for validation.
    std::map<int, int> dense;
    for (Quad& q : d.quads)
      for (int& v : q) v = dense.emplace(v, static_cast<int>(dense.size())).first->second;
    d.points.resize(dense.size());
    const QuadMesh m = QuadMesh::from_data(d);
    CHECK(m.components().size() == 1);
    CHECK(m.components()[0].genus == 0);
  }
  return after;
}

/// The flip whose hexahedron has the vertices of cell c that are on the
/// surface, and new ones for the others.
const Flip* flip_removing(const std::vector<Flip>& flips, const Polycube& p, const Cell& c) {
  const Hex cell = p.cell_hex(c);
  std::set<int> on_surface;
  for (int v : cell)
    if (v >= 0) on_surface.insert(v);
  for (const Flip& f : flips) {
    std::set<int> old;
    for (int i = 0; i < 8; ++i)
      if (f.old_vertex(i)) old.insert(f.hex[i]);
    if (old == on_surface) return &f;
  }
  return nullptr;
}

}  // namespace

TEST_CASE("flips: the occurrences of each pattern on the cube") {
  const Polycube p = polycube(block(1, 1, 1));
  sym::QuadGraph g;
  // 6 faces, 12 edges, 8 corners, 6 x 2 rows, 12 inner edges, 6 caps, 1 closing.
  const int expected[shell::num_patterns] = {6, 12, 8, 12, 12, 6, 1};
  for (int t = 0; t < shell::num_patterns; ++t) {
    INFO(std::string(shell::pattern_name(static_cast<Pattern>(t))));
    CHECK(static_cast<int>(flips_of(p, static_cast<Pattern>(t), g).size()) == expected[t]);
  }
  // Against the cube's own relations, the closing hexahedron fits and no
  // 5-face flip does (its new face would be the sixth quad again).
  shell::ShellState s(p.data.quads, 8, 16);
  for (const Flip& f : flips_of(p, Pattern::FiveFaces, g)) CHECK_FALSE(shell::compatible(f, s.relations()));
  Flip close;
  REQUIRE(shell::find_closing(s.graph(), &close));
  CHECK(shell::compatible(close, s.relations()));
  CHECK(std::is_permutation(close.hex.begin(), close.hex.end(), p.cell_hex({0, 0, 0}).begin()));
}

TEST_CASE("flips: 1 face on the cube (4 new vertices) leaves the 2x1x1 block's surface") {
  const Polycube p = polycube(block(1, 1, 1));
  sym::QuadGraph g;
  const auto flips = flips_of(p, Pattern::OneFace, g);
  REQUIRE(flips.size() == 6);
  const Flip& f = flips[0];
  CHECK(f.fresh == 4);
  shell::ShellState s(p.data.quads, 8, 16);
  CHECK(shell::compatible(f, s.relations()));
  const auto after = check_flip(p, g, f);
  MeshData d;
  d.points.resize(12);
  d.quads = after;
  CHECK(sym::isomorphism(QuadMesh::from_data(d), boundary("block_2x1x1.mesh")).has_value());
}

TEST_CASE("flips: 2 adjacent faces (2 new vertices), refused on the cube, fitting on the 2x2x2 block") {
  // On the cube, the new hexahedron's side faces would share three
  // vertices, and so a diagonal, with the cube's side quads (rule 2).
  const Polycube cube = polycube(block(1, 1, 1));
  sym::QuadGraph g;
  shell::ShellState sc(cube.data.quads, 8, 16);
  for (const Flip& f : flips_of(cube, Pattern::TwoFaces, g)) CHECK_FALSE(shell::compatible(f, sc.relations()));
  // On the 2x2x2 block two quads of one cell meeting at a convex edge fit.
  const Polycube p = polycube(block(2, 2, 2));
  const auto flips = flips_of(p, Pattern::TwoFaces, g);
  shell::ShellState s(p.data.quads, 26, 40);
  int fitting = 0;
  for (const Flip& f : flips) {
    CHECK(f.fresh == 2);
    if (!shell::compatible(f, s.relations())) continue;
    ++fitting;
    CHECK(check_flip(p, g, f).size() == 24 - 2 + 4);
  }
  CHECK(fitting >= 12);  // the 12 convex edges of the block at least
}

TEST_CASE("flips: 3 around a vertex, 3 in a row, 4 and 5 faces remove a cell of a block") {
  // Cell c of the block meets the surface in the pattern's glued faces and
  // the other cells in the rest: the flip leaves the block without c.
  // Around a vertex, the cell's corner inside the 2x2x2 block is new (it
  // takes the next label, as the lattice point does in the block left).
  struct Case {
    Pattern pattern;
    std::set<Cell> cells;
    Cell c;
    int fresh;
  };
  const Case cases[] = {{Pattern::Corner, block(2, 2, 2), {0, 0, 0}, 1},
                        {Pattern::Strip, block(2, 3, 1), {0, 1, 0}, 0},
                        {Pattern::FourFaces, block(2, 2, 1), {0, 0, 0}, 0},
                        {Pattern::FiveFaces, block(2, 1, 1), {1, 0, 0}, 0}};
  for (const Case& k : cases) {
    INFO(std::string(shell::pattern_name(k.pattern)));
    const Polycube p = polycube(k.cells);
    sym::QuadGraph g;
    const auto flips = flips_of(p, k.pattern, g);
    const Flip* f = flip_removing(flips, p, k.c);
    REQUIRE(f != nullptr);
    CHECK(f->fresh == k.fresh);
    shell::ShellState s(p.data.quads, static_cast<int>(p.data.points.size()),
                        static_cast<int>(p.data.points.size()) + 1);
    CHECK(shell::compatible(*f, s.relations()));
    const auto after = check_flip(p, g, *f);
    std::set<Cell> rest = k.cells;
    rest.erase(k.c);
    CHECK(keys(after) == keys(polycube(rest, p.point_id).data.quads));
  }
}

TEST_CASE("flips: a row whose new edge is already an edge is refused (rule 3)") {
  // On the 3x1x1 block, the row around the middle cell's top, front and
  // bottom faces would join the two bottom corners... every row whose new
  // edges exist on the surface must be refused; those left give spheres.
  const Polycube p = polycube(block(3, 1, 1));
  sym::QuadGraph g;
  const auto flips = flips_of(p, Pattern::Strip, g);
  shell::ShellState s(p.data.quads, static_cast<int>(p.data.points.size()),
                      static_cast<int>(p.data.points.size()) + 8);
  int refused_for_edge = 0;
  for (const Flip& f : flips) {
    // The two edges of the row's new faces between old vertices.
    bool new_edge_exists = false;
    for (auto [a, b] : {std::pair{1, 2}, std::pair{3, 0}})
      new_edge_exists = new_edge_exists || s.relations().has(PairRelations::E, f.hex[a], f.hex[b]);
    if (new_edge_exists) {
      CHECK_FALSE(shell::compatible(f, s.relations()));
      ++refused_for_edge;
    }
    if (shell::compatible(f, s.relations())) check_flip(p, g, f);
  }
  CHECK(refused_for_edge > 0);
}

TEST_CASE("flips: a pair of the hexahedron already in a forbidden relation is refused (rule 1)") {
  // The corner cell of the 2x2x2 block, as a flip of 3 faces around a
  // vertex, fits the block's own relations. Each pair of its old vertices
  // that is no edge of the glued faces is then put, by hand, into a
  // relation the pair's kind forbids: an interior diagonal into E, D_Q or
  // D_H, a diagonal of a new face into E or D_H. Each must be refused.
  const Polycube p = polycube(block(2, 2, 2));
  sym::QuadGraph g;
  const auto flips = flips_of(p, Pattern::Corner, g);
  const Flip* f = flip_removing(flips, p, {0, 0, 0});
  REQUIRE(f != nullptr);
  const int n = static_cast<int>(p.data.points.size()) + 1, w = bits::words_for(n);
  std::vector<bits::Word> mem(PairRelations::size_words(n, w));
  PairRelations rel(mem.data(), n, w);
  rel.init(p.data.quads);
  REQUIRE(shell::compatible(*f, rel));
  const std::vector<bits::Word> fitting = mem;
  int refused = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j) {
      const cube::PairKind k = cube::kind[i][j];
      if (!f->old_vertex(i) || !f->old_vertex(j) || k == cube::PairKind::Edge) continue;
      const int a = f->hex[i], b = f->hex[j];
      if (rel.has(PairRelations::DQ, a, b)) continue;  // a glued face's diagonal
      for (PairRelations::Rel r : {PairRelations::E, PairRelations::DQ, PairRelations::DH}) {
        if (k == cube::PairKind::FaceDiagonal && r == PairRelations::DQ) continue;  // rule 2's
        mem = fitting;
        rel.add_pair(r, a, b);
        INFO("positions " << i << ", " << j << ", relation " << r);
        CHECK_FALSE(shell::compatible(*f, rel));
        ++refused;
      }
    }
  // 3 interior diagonals x 3 relations, 3 new faces' old diagonals x 2.
  CHECK(refused == 15);
}

TEST_CASE("flips: every compatible flip on the bundled boundaries leaves a sphere, and flip_for_hex finds it again") {
  for (const char* name : {"pyramid.mesh", "spindle.mesh", "block_2x2x1.mesh", "block_3x1x1.mesh"}) {
    INFO(name);
    const QuadMesh m = boundary(name);
    Polycube p;
    p.data = m.to_data();
    shell::ShellState s(m.quads(), m.num_vertices(), m.num_vertices() + 8);
    std::vector<Flip> flips;
    shell::find_flips(s.graph(), m.num_vertices(), flips);
    int compatible = 0;
    for (const Flip& f : flips) {
      if (!shell::compatible(f, s.relations())) continue;
      ++compatible;
      check_flip(p, s.graph(), f);
      Flip again;
      REQUIRE(shell::flip_for_hex(s.graph(), f.hex, [&](int v) { return v >= m.num_vertices(); }, &again));
      CHECK(again.hex == f.hex);
      CHECK(again.glued == f.glued);
    }
    CHECK(compatible >= m.num_quads());  // at least every 1-face flip
  }
}
