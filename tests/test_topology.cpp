// Tests of the topological rules (thesis, 4.1.2, "Using topological
// properties during the search"): the final-mesh checkers of
// mesh/topology.hpp, the propagators Bipartite and Z2Homology on crafted
// partial meshes (each alone in a small space of its own, and within the
// whole model), and full searches with each rule on and off: the rules
// remove exactly the meshes that fail the checkers.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gecode/int.hh>

#include "mesh/hex_mesh.hpp"
#include "mesh/hex_pattern.hpp"
#include "mesh/problem.hpp"
#include "mesh/topology.hpp"
#include "model/hex_space.hpp"
#include "propagators/bipartite.hpp"
#include "propagators/z2_homology.hpp"
#include "search_util.hpp"

using namespace hexcp;
using Gecode::IntVarArgs;
using Gecode::IntVarArray;
using Gecode::IRT_EQ;
using Gecode::SS_FAILED;

namespace {

/// The slot variables alone, with whatever rule the test posts.
class SlotSpace : public Gecode::Space {
 public:
  IntVarArray x;
  explicit SlotSpace(const Problem& pb) : x(*this, 8 * pb.slots(), 0, std::max(pb.labels() - 1, 0)) {}
  SlotSpace(SlotSpace& s) : Space(s) { x.update(*this, s.x); }
  Space* copy() override { return new SlotSpace(*this); }
  /// Fixes vertex i of slot k to label v and propagates; true unless failed.
  bool fix(int k, int i, int v) {
    Gecode::rel(*this, x[8 * k + i], IRT_EQ, v);
    return status() != SS_FAILED;
  }
  std::set<int> dom(int k, int i) const {
    std::set<int> s;
    for (Gecode::IntVarValues it(x[8 * k + i]); it(); ++it) s.insert(it.val());
    return s;
  }
};

std::vector<Quad> faces_of(const Hex& h) {
  std::vector<Quad> f;
  for (const auto& c : cube::faces) f.push_back({h[c[0]], h[c[1]], h[c[2]], h[c[3]]});
  return f;
}

/// The boundary quads plus the faces of `hexes`.
std::vector<Quad> complex_of(const QuadMesh& b, const std::vector<Hex>& hexes) {
  std::vector<Quad> q = b.quads();
  for (const Hex& h : hexes)
    for (const Quad& f : faces_of(h)) q.push_back(f);
  return q;
}

/// Two disjoint unit cubes, the second shifted by 3 along x: a boundary
/// with two sphere components (vertices 0..7 and 8..15).
QuadMesh two_cubes() {
  MeshData d;
  d.source = "two_cubes";
  for (int c = 0; c < 2; ++c) {
    for (int k = 0; k < 2; ++k)
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) d.points.push_back({3.0 * c + i, 1.0 * j, 1.0 * k});
    const int h[8] = {0, 1, 3, 2, 4, 5, 7, 6};
    for (const auto& f : cube::faces)
      d.quads.push_back({8 * c + h[f[0]], 8 * c + h[f[1]], 8 * c + h[f[2]], 8 * c + h[f[3]]});
  }
  return QuadMesh::from_data(d);
}

class NullSink : public branch::SolutionSink {
 public:
  void found(const std::vector<Hex>&, int) override {}
};

/// Assigns `hexes` slot by slot in a HexSpace and propagates; true unless
/// the space fails.
bool model_accepts(const Problem& pb, const ModelOptions& mo, const std::vector<Hex>& hexes) {
  NullSink sink;
  HexSpace s(pb, mo, sink);
  if (s.status() == SS_FAILED) return false;
  for (size_t k = 0; k < hexes.size(); ++k) {
    for (int i = 0; i < 8; ++i) Gecode::rel(s, s.vars()[8 * static_cast<int>(k) + i], IRT_EQ, hexes[k][i]);
    if (s.status() == SS_FAILED) return false;
  }
  return true;
}

ModelOptions rules(Switch bip, Switch hom) {
  ModelOptions mo;
  mo.bipartite = bip;
  mo.homology = hom;
  return mo;
}

/// A mesh up to relabelling of its interior vertices, each hexahedron as
/// its sorted edges (pairs a * n + b, a < b), the hexahedra sorted. The
/// interior vertices are first told apart by colour refinement from the
/// boundary labels (an isomorphism invariant), then only the labellings
/// consistent with the refined classes are tried: fast where
/// test::canonical tries all V! of them.
using Canon = std::vector<std::vector<long>>;

Canon canon(const std::vector<Hex>& hexes, int nb) {
  int n = nb;
  for (const Hex& h : hexes)
    for (int v : h) n = std::max(n, v + 1);
  std::vector<long> colour(n);
  for (int v = 0; v < n; ++v) colour[v] = v < nb ? v : -1;
  std::vector<std::vector<std::pair<int, int>>> around(n);  // (hex, position)
  for (size_t k = 0; k < hexes.size(); ++k)
    for (int i = 0; i < 8; ++i) around[hexes[k][i]].push_back({static_cast<int>(k), i});
  for (int classes = -1;;) {
    std::map<std::vector<std::vector<long>>, long> ids;
    std::vector<std::vector<std::vector<long>>> sig(n);
    for (int v = nb; v < n; ++v) {
      for (auto [k, i] : around[v]) {
        std::vector<long> s;
        for (int j = 0; j < 8; ++j)
          if (j != i) s.push_back(colour[hexes[k][j]] * 4 + static_cast<int>(cube::kind[i][j]));
        std::sort(s.begin(), s.end());
        sig[v].push_back(s);
      }
      std::sort(sig[v].begin(), sig[v].end());
      sig[v].push_back({colour[v]});
      ids.emplace(sig[v], 0);
    }
    long next = nb;
    for (auto& [k, id] : ids) id = next++;
    for (int v = nb; v < n; ++v) colour[v] = ids[sig[v]];
    if (static_cast<int>(ids.size()) == classes) break;
    classes = static_cast<int>(ids.size());
  }
  // Interior vertices by class; every order within each class.
  std::vector<int> order;
  for (int v = nb; v < n; ++v) order.push_back(v);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return colour[a] != colour[b] ? colour[a] < colour[b] : a < b;
  });
  std::vector<std::pair<int, int>> runs;  // [begin, end) of each class in order
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j < order.size() && colour[order[j]] == colour[order[i]]) ++j;
    runs.push_back({static_cast<int>(i), static_cast<int>(j)});
    i = j;
  }
  Canon best;
  bool first = true;
  for (;;) {
    std::vector<int> to(n);
    for (int v = 0; v < nb; ++v) to[v] = v;
    for (size_t i = 0; i < order.size(); ++i) to[order[i]] = nb + static_cast<int>(i);
    Canon c;
    for (const Hex& h : hexes) {
      std::vector<long> e;
      for (auto [a, b] : cube::edges) {
        const int u = std::min(to[h[a]], to[h[b]]), w = std::max(to[h[a]], to[h[b]]);
        e.push_back(static_cast<long>(u) * n + w);
      }
      std::sort(e.begin(), e.end());
      c.push_back(e);
    }
    std::sort(c.begin(), c.end());
    if (first || c < best) best = c;
    first = false;
    // Next combination of permutations within the classes (odometer).
    size_t r = 0;
    for (; r < runs.size(); ++r)
      if (std::next_permutation(order.begin() + runs[r].first, order.begin() + runs[r].second))
        break;
    if (r == runs.size()) break;
  }
  return best;
}

}  // namespace

// ---------------------------------------------------------------------------
// Final-mesh checkers.

TEST_CASE("topology: the bundled grids are bipartite with even 2-cycles") {
  for (std::string name : {"cube", "block_2x1x1", "block_3x1x1", "block_2x2x1", "block_2x2x2",
                           "torus_ring"}) {
    CAPTURE(name);
    const QuadMesh b = test::boundary(name + ".mesh");
    const MeshData g = read_mesh(test::data("grids/" + name + ".mesh"));
    const TopologyReport r = check_topology(b.quads(), g.hexes, static_cast<int>(g.points.size()));
    CHECK(r.bipartite);
    CHECK(r.even_2cycles);
    CHECK(r.odd_cycle_quads == 0);
    // H2 = 0 for these domains: the 2-cycles are spanned by the hexahedra's
    // boundaries, which are independent.
    CHECK(r.cycle_rank == static_cast<long>(g.hexes.size()));
  }
}

TEST_CASE("topology: odd cycles and odd 2-cycles are found") {
  const Hex a{0, 1, 2, 3, 4, 5, 6, 7};
  CHECK(mesh_is_bipartite({a}, 8));
  // In a, vertices 0 and 2 have the same colour (0-1-2 is a path); b makes
  // them adjacent: the triangle 0-1-2 is an odd cycle.
  const Hex b{0, 2, 8, 9, 10, 11, 12, 13};
  CHECK_FALSE(mesh_is_bipartite({a, b}, 14));
  CHECK(mesh_is_bipartite({b}, 14));

  // K_{2,3} on poles 0, 1 and 2, 3, 4: three quads, every edge twice.
  const std::vector<Quad> k23{{0, 2, 1, 3}, {0, 3, 1, 4}, {0, 4, 1, 2}};
  long quads = 0, edges = 0, rank = 0;
  CHECK(odd_2cycle(k23, &quads, &edges, &rank) == 3);
  CHECK(quads == 3);
  CHECK(edges == 6);
  CHECK(rank == 1);
  // The same quad listed twice (rotated, reversed) is one quad.
  CHECK(odd_2cycle({{0, 2, 1, 3}, {2, 1, 3, 0}, {3, 1, 2, 0}}, &quads) == 0);
  CHECK(quads == 1);
  // The 6 faces of one hexahedron: an even 2-cycle.
  CHECK(odd_2cycle(faces_of(a), nullptr, nullptr, &rank) == 0);
  CHECK(rank == 1);
}

// ---------------------------------------------------------------------------
// Z2Homology on crafted partial meshes.

// The boundary of the unit cube (examples/data/cube.mesh, vertices by z,
// then y, then x). Hexahedron (6 2 1 4 0 3 7 5) uses its 8 vertices with
// none of its faces on a boundary quad; its faces 0, 3 and 4, which need
// every vertex but v4, close with boundary quads a 2-cycle of odd size.
// (Found by a brute-force search; it is no geometric hexahedron, and only
// Z2Homology is posted.)
TEST_CASE("z2-homology: an odd 2-cycle fails as soon as its faces are fixed") {
  const QuadMesh b = test::boundary("cube.mesh");
  const Problem pb(b, Limits{1, 2});
  const Hex twisted{6, 2, 1, 4, 0, 3, 7, 5};
  {
    // The final-mesh checker agrees on the odd cycle.
    REQUIRE(odd_2cycle(complex_of(b, {twisted})) % 2 == 1);
    std::vector<Quad> q = b.quads();
    for (int f : {0, 3, 4}) q.push_back(faces_of(twisted)[f]);
    CHECK(odd_2cycle(q) % 2 == 1);
    q.pop_back();
    CHECK(odd_2cycle(q) == 0);
  }
  SUBCASE("early: 7 vertices fixed, faces 0, 3, 4 complete") {
    SlotSpace s(pb);
    prop::z2_homology(s, IntVarArgs(s.x), pb);
    REQUIRE(s.status() != SS_FAILED);
    for (int i : {0, 1, 2, 3, 5, 6}) REQUIRE(s.fix(0, i, twisted[i]));
    CHECK_FALSE(s.fix(0, 7, twisted[7]));
  }
  SUBCASE("in any order of the same 7 vertices") {
    SlotSpace s(pb);
    prop::z2_homology(s, IntVarArgs(s.x), pb);
    for (int i : {7, 6, 5, 3, 2, 1}) REQUIRE(s.fix(0, i, twisted[i]));
    CHECK_FALSE(s.fix(0, 0, twisted[0]));
  }
  SUBCASE("on completion, when v4 is fixed last after faces 1, 2, 5") {
    // Faces 1, 2 and 5 (every vertex but v2) also close an odd 2-cycle.
    SlotSpace s(pb);
    prop::z2_homology(s, IntVarArgs(s.x), pb);
    for (int i : {0, 1, 3, 4, 5, 6}) REQUIRE(s.fix(0, i, twisted[i]));
    CHECK_FALSE(s.fix(0, 7, twisted[7]));
  }
}

TEST_CASE("z2-homology: an even 2-cycle closes without failing") {
  const QuadMesh b = test::boundary("cube.mesh");
  const Problem pb(b, Limits{2, 8});
  // A hexahedron glued below the boundary quad (1 3 4 2) (0-based 0 2 3 1):
  // its face (v0 v3 v2 v1) is that quad, the 5 others are new; together
  // they close the even 2-cycle of its 6 faces. A second one glued on its
  // opposite face closes another even 2-cycle.
  const Hex h1{0, 1, 3, 2, 8, 9, 11, 10};
  const Hex h2{8, 9, 11, 10, 12, 13, 15, 14};
  long rank0 = 0, rank1 = 0, rank2 = 0;
  CHECK(odd_2cycle(b.quads(), nullptr, nullptr, &rank0) == 0);
  CHECK(odd_2cycle(complex_of(b, {h1}), nullptr, nullptr, &rank1) == 0);
  CHECK(odd_2cycle(complex_of(b, {h1, h2}), nullptr, nullptr, &rank2) == 0);
  CHECK(rank1 == rank0 + 1);
  CHECK(rank2 == rank1 + 1);
  SlotSpace s(pb);
  prop::z2_homology(s, IntVarArgs(s.x), pb);
  REQUIRE(s.status() != SS_FAILED);
  for (int i = 0; i < 8; ++i) CHECK(s.fix(0, i, h1[i]));
  for (int i = 7; i >= 0; --i) CHECK(s.fix(1, i, h2[i]));
}

TEST_CASE("z2-homology: a boundary with an odd 2-cycle fails at post") {
  // K_{2,3} on the sphere: poles 0, 1 and equator 2, 3, 4; three quads.
  MeshData d;
  d.source = "k23";
  d.points = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-0.5, 0.8, 0}, {-0.5, -0.8, 0}};
  d.quads = {{0, 2, 1, 3}, {0, 3, 1, 4}, {0, 4, 1, 2}};
  const QuadMesh b = QuadMesh::from_data(d);
  const Problem pb(b, Limits{1, 1});
  SlotSpace s(pb);
  prop::z2_homology(s, IntVarArgs(s.x), pb);
  CHECK(s.status() == SS_FAILED);
  // An even sphere is fine.
  const QuadMesh cube = test::boundary("cube.mesh");
  const Problem pc(cube, Limits{1, 1});
  SlotSpace t(pc);
  prop::z2_homology(t, IntVarArgs(t.x), pc);
  CHECK(t.status() != SS_FAILED);
}

// ---------------------------------------------------------------------------
// Bipartite on crafted partial meshes.

TEST_CASE("bipartite: one fixed vertex removes the labels of the wrong colour") {
  const QuadMesh b = test::boundary("cube.mesh");
  const Problem pb(b, Limits{2, 2});  // labels 0..7 boundary, 8, 9 interior
  // The cube's colouring: the parity of x + y + z of vertex v (bits of v).
  auto colour = [](int v) { return __builtin_popcount(v) & 1; };
  for (int v = 0; v < 8; ++v) REQUIRE(b.colouring()[v] == colour(v));
  SlotSpace s(pb);
  prop::bipartite(s, IntVarArgs(s.x), pb);
  REQUIRE(s.status() != SS_FAILED);
  REQUIRE(s.fix(0, 0, 0));  // v0 = vertex 0, colour 0
  for (int j = 1; j < 8; ++j) {
    CAPTURE(j);
    std::set<int> want{8, 9};  // unused interior labels: any colour
    for (int v = 0; v < 8; ++v)
      if (colour(v) == cube::colour[j]) want.insert(v);
    CHECK(s.dom(0, j) == want);
  }
  // An interior label takes its colour on first use: v1 = 8 makes 8 the
  // colour of v1; then 8 cannot appear at the positions of v0's colour.
  REQUIRE(s.fix(0, 1, 8));
  for (int j = 2; j < 8; ++j) CHECK(s.dom(0, j).count(8) == (cube::colour[j] == 1 ? 1u : 0u));
  for (int j = 2; j < 8; ++j) CHECK(s.dom(0, j).count(9) == 1);
  // A conflict: v2 must have v0's colour; vertex 1 has the other one.
  SlotSpace t(pb);
  prop::bipartite(t, IntVarArgs(t.x), pb);
  REQUIRE(t.fix(0, 0, 0));
  CHECK_FALSE(t.fix(0, 2, 1));
}

TEST_CASE("bipartite: colours are folded in on completion and bind the next hexahedron") {
  const QuadMesh b = test::boundary("cube.mesh");
  const Problem pb(b, Limits{2, 8});
  const Hex h1{0, 1, 3, 2, 8, 9, 11, 10};  // 8, 11 colour 1; 9, 10 colour 0
  SlotSpace s(pb);
  prop::bipartite(s, IntVarArgs(s.x), pb);
  for (int i = 0; i < 8; ++i) REQUIRE(s.fix(0, i, h1[i]));
  REQUIRE(s.fix(1, 0, 8));
  // Position 1 of slot 1 needs the colour opposite to 8's: 9, 10 and the
  // boundary vertices of colour 0 (and unused 12..15).
  CHECK(s.dom(1, 1) == std::set<int>{0, 3, 5, 6, 9, 10, 12, 13, 14, 15});
}

TEST_CASE("bipartite: several boundary components are coloured up to a swap each") {
  const QuadMesh b = two_cubes();
  REQUIRE(b.components().size() == 2);
  const Problem pb(b, Limits{1, 1});  // 0..7 first cube, 8..15 second, 16 interior
  SlotSpace s(pb);
  prop::bipartite(s, IntVarArgs(s.x), pb);
  REQUIRE(s.fix(0, 0, 0));
  // Position 1 needs the other colour within the first cube, anything in
  // the second (its colouring may still be swapped).
  std::set<int> d1 = s.dom(0, 1);
  for (int v = 0; v < 8; ++v) CHECK(d1.count(v) == (b.colouring()[v] != b.colouring()[0] ? 1u : 0u));
  for (int v = 8; v < 17; ++v) CHECK(d1.count(v) == 1);
  // Fixing v1 in the second cube at a vertex of the same colour label as 0
  // is allowed, and fixes the relative colouring of the two cubes.
  int same = -1;
  for (int v = 8; v < 16 && same < 0; ++v)
    if (b.colouring()[v] == b.colouring()[0]) same = v;
  REQUIRE(same >= 0);
  REQUIRE(s.fix(0, 1, same));
  // Position 2 has v0's colour, the opposite of v1's: in the first cube
  // the colour of vertex 0, in the second the other one.
  const std::set<int> d2 = s.dom(0, 2);
  for (int v = 0; v < 16; ++v) {
    CAPTURE(v);
    const bool as_zero = b.colouring()[v] == b.colouring()[0];
    CHECK(d2.count(v) == (v < 8 ? as_zero : !as_zero));
  }
  CHECK(d2.count(16) == 1);
}

TEST_CASE("bipartite: a boundary that is not bipartite fails at post") {
  // A ring of 3 square cross-sections: a quad torus whose rings around the
  // hole are triangles.
  MeshData d;
  d.source = "ring3";
  const double pi = 3.14159265358979;
  for (int s = 0; s < 3; ++s) {
    const double c = std::cos(2 * pi * s / 3), si = std::sin(2 * pi * s / 3);
    const double rz[4][2] = {{1, 0}, {2, 0}, {2, 1}, {1, 1}};
    for (auto [r, z] : rz) d.points.push_back({r * c, r * si, z});
  }
  for (int s = 0; s < 3; ++s)
    for (int k = 0; k < 4; ++k) {
      const int t = (s + 1) % 3, l = (k + 1) % 4;
      d.quads.push_back({4 * s + k, 4 * t + k, 4 * t + l, 4 * s + l});
    }
  const QuadMesh b = QuadMesh::from_data(d);
  REQUIRE_FALSE(b.bipartite());
  const Problem pb(b, Limits{3, 0});
  SlotSpace s(pb);
  prop::bipartite(s, IntVarArgs(s.x), pb);
  CHECK(s.status() == SS_FAILED);
  // Off by default there, and the whole model then does not fail at once.
  CHECK_FALSE(resolve_rules(pb, ModelOptions{}).bipartite);
  NullSink sink;
  HexSpace m(pb, ModelOptions{}, sink);
  CHECK(m.status() != SS_FAILED);
  HexSpace forced(pb, rules(Switch::On, Switch::Auto), sink);
  CHECK(forced.status() == SS_FAILED);
  // The spindle is bipartite: the post does not fail.
  const QuadMesh sp = test::boundary("spindle.mesh");
  REQUIRE(sp.bipartite());
  const Problem ps(sp, Limits{1, 1});
  SlotSpace t(ps);
  prop::bipartite(t, IntVarArgs(t.x), ps);
  CHECK(t.status() != SS_FAILED);
}

// ---------------------------------------------------------------------------
// Searches with each rule on and off.

namespace {

struct Instance {
  const char* name;
  int h, v;
};

struct Outcome {
  std::set<Canon> all, bipartite, even, both;
  std::uint64_t count = 0;
};

/// Searches with the two rules as given; checks every mesh found (valid,
/// and passing each check whose rule was on) and sorts them by the checks.
Outcome run(const Problem& pb, Switch bip, Switch hom) {
  const test::Found f = test::search(pb, rules(bip, hom));
  REQUIRE(f.stats.complete);
  Outcome o;
  o.count = f.stats.solutions;
  REQUIRE(f.meshes.size() == o.count);
  for (size_t i = 0; i < f.meshes.size(); ++i) {
    const auto& hexes = f.meshes[i];
    const int n = pb.nb() + f.interior[i];
    const HexMeshReport r = check_hex_mesh(pb.boundary(), hexes, n);
    CHECK(r.valid);
    const TopologyReport t = check_topology(pb.boundary().quads(), hexes, n);
    if (bip == Switch::On) CHECK(t.bipartite);
    if (hom == Switch::On) CHECK(t.even_2cycles);
    const Canon c = canon(hexes, pb.nb());
    o.all.insert(c);
    if (t.bipartite) o.bipartite.insert(c);
    if (t.even_2cycles) o.even.insert(c);
    if (t.bipartite && t.even_2cycles) o.both.insert(c);
  }
  CHECK(o.all.size() == o.count);  // no mesh twice
  return o;
}

bool subset(const std::set<Canon>& a, const std::set<Canon>& b) {
  return std::includes(b.begin(), b.end(), a.begin(), a.end());
}

}  // namespace

// Instances where a rule switched off lets extra meshes through (found by
// trying the bundled boundaries at small sizes): block_3x1x1 H<=9 V<=6 has
// 100 meshes of the ball and 96 non-bipartite ones (meshes of other
// 3-manifolds with a sphere boundary whose 2-cycles are all even);
// block_2x2x1 H<=8 V<=4 has 5 meshes of the ball and one more, bipartite,
// whose quad complex has an odd 2-cycle (13 quads). The others have no
// extra mesh at these sizes and check the "rules on => checks pass" side.
TEST_CASE("topology rules: every mesh they remove fails a check, and only those") {
  const Instance all[] = {{"cube", 7, 8},        {"block_2x1x1", 8, 6}, {"block_2x2x1", 8, 4},
                          {"block_3x1x1", 9, 6}, {"pyramid", 20, 5},    {"spindle", 12, 6}};
  std::uint64_t extra_bipartite = 0, extra_homology = 0;
  for (const auto& x : all) {
    const std::string name = x.name;
    CAPTURE(name);
    CAPTURE(x.h);
    CAPTURE(x.v);
    const QuadMesh b = test::boundary(std::string(x.name) + ".mesh");
    const Problem pb(b, Limits{x.h, x.v});
    REQUIRE(resolve_rules(pb, ModelOptions{}).bipartite);
    REQUIRE(resolve_rules(pb, ModelOptions{}).homology);
    const Outcome on = run(pb, Switch::On, Switch::On);
    const Outcome no_bip = run(pb, Switch::Off, Switch::On);
    const Outcome no_hom = run(pb, Switch::On, Switch::Off);
    const Outcome off = run(pb, Switch::Off, Switch::Off);
    // Auto is On on balls: the default search finds the same meshes.
    CHECK(test::search(pb).stats.solutions == on.count);

    // With every rule on: exactly the meshes of the unrestricted search
    // that pass both checks.
    CHECK(on.all == off.both);
    // Each rule alone removes exactly the meshes failing its check.
    CHECK(no_bip.all == off.even);
    CHECK(no_hom.all == off.bipartite);
    CHECK(subset(on.all, no_bip.all));
    CHECK(subset(on.all, no_hom.all));
    // The extra meshes of a search with a rule off fail that rule's check.
    for (const auto& c : no_bip.all)
      if (!on.all.count(c)) CHECK(!no_bip.bipartite.count(c));
    for (const auto& c : no_hom.all)
      if (!on.all.count(c)) CHECK(!no_hom.even.count(c));
    extra_bipartite += no_bip.all.size() - on.all.size();
    extra_homology += no_hom.all.size() - on.all.size();
  }
  // The instances do exercise both rules.
  CHECK(extra_bipartite > 0);
  CHECK(extra_homology > 0);
}

TEST_CASE("topology rules: counts agree for 1 and 2 threads") {
  const Instance all[] = {{"block_3x1x1", 9, 6}, {"block_2x2x1", 8, 4}, {"pyramid", 20, 5}};
  for (const auto& x : all) {
    const std::string name = x.name;
    CAPTURE(name);
    const QuadMesh b = test::boundary(std::string(x.name) + ".mesh");
    const Problem pb(b, Limits{x.h, x.v});
    for (auto [bip, hom] : {std::pair{Switch::On, Switch::On}, std::pair{Switch::Off, Switch::On},
                            std::pair{Switch::On, Switch::Off}}) {
      const test::Found one = test::search(pb, rules(bip, hom), 1);
      const test::Found two = test::search(pb, rules(bip, hom), 2);
      REQUIRE(one.stats.complete);
      REQUIRE(two.stats.complete);
      CHECK(one.stats.solutions == two.stats.solutions);
      std::set<Canon> a, b2;
      for (const auto& h : one.meshes) a.insert(canon(h, pb.nb()));
      for (const auto& h : two.meshes) b2.insert(canon(h, pb.nb()));
      CHECK(a == b2);
    }
  }
}

TEST_CASE("topology rules: the whole model rejects the odd-2-cycle mesh of block_2x2x1") {
  const QuadMesh b = test::boundary("block_2x2x1.mesh");
  const Problem pb(b, Limits{8, 4});
  const test::Found f = test::search(pb, rules(Switch::On, Switch::Off));
  int odd = 0;
  for (size_t i = 0; i < f.meshes.size(); ++i) {
    const auto& hexes = f.meshes[i];
    const TopologyReport t = check_topology(b.quads(), hexes, pb.nb() + f.interior[i]);
    CHECK(model_accepts(pb, rules(Switch::On, Switch::Off), hexes));
    CHECK(model_accepts(pb, rules(Switch::On, Switch::On), hexes) == t.even_2cycles);
    if (!t.even_2cycles) ++odd;
  }
  CHECK(odd == 1);
}

TEST_CASE("topology rules: resolved from the boundary, forced by the switches") {
  const Problem ball(test::boundary("cube.mesh"), Limits{1, 0});
  const Problem torus(test::boundary("torus_ring.mesh"), Limits{1, 0});
  CHECK(resolve_rules(ball, ModelOptions{}).bipartite);
  CHECK(resolve_rules(ball, ModelOptions{}).homology);
  CHECK_FALSE(resolve_rules(torus, ModelOptions{}).bipartite);
  CHECK_FALSE(resolve_rules(torus, ModelOptions{}).homology);
  CHECK(resolve_rules(torus, rules(Switch::On, Switch::On)).bipartite);
  CHECK(resolve_rules(torus, rules(Switch::On, Switch::On)).homology);
  CHECK_FALSE(resolve_rules(ball, rules(Switch::Off, Switch::On)).bipartite);
  CHECK_FALSE(resolve_rules(ball, rules(Switch::On, Switch::Off)).homology);
  auto names = resolve_rules(ball, ModelOptions{}).names();
  CHECK(std::count(names.begin(), names.end(), "bipartite") == 1);
  CHECK(std::count(names.begin(), names.end(), "z2-homology") == 1);
  names = resolve_rules(torus, ModelOptions{}).names();
  CHECK(std::count(names.begin(), names.end(), "bipartite") == 0);
  // Two disjoint balls: bounds_balls, both on.
  const Problem two(two_cubes(), Limits{2, 0});
  CHECK(resolve_rules(two, ModelOptions{}).bipartite);
  CHECK(resolve_rules(two, ModelOptions{}).homology);
}
