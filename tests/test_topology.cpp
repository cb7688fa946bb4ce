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
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <gecode/int.hh>

#include "mesh/hex_mesh.hpp"
#include "mesh/hex_pattern.hpp"
#include "mesh/problem.hpp"
#include "mesh/topology.hpp"
#include "model/hex_space.hpp"
#include "model_util.hpp"
#include "search_util.hpp"

using namespace hexcp;
using Gecode::SS_FAILED;
using hexcp::test::model_accepts;

namespace {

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

/// The manifold rule off: the pinched meshes hold most of the odd ones.
ModelOptions rules(Switch bip, Switch hom) {
  ModelOptions mo;
  mo.set("manifold", false);
  mo.set("bipartite", bip);
  mo.set("z2-homology", hom);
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
// Z2Homology on crafted partial meshes, built in the model as the search
// would (tests/model_util.hpp).

namespace {

ModelOptions only_homology() { return rules(Switch::Off, Switch::On); }

/// The quads fixed so far: the boundary's, the faces of the hexahedra
/// placed, and the faces of the glued one whose 4 vertices are fixed.
std::vector<Quad> fixed_quads(const QuadMesh& b, const std::vector<Hex>& placed, const test::Builder& m) {
  std::vector<Quad> q = complex_of(b, placed);
  const Hex& h = m.glued();
  for (const auto& f : cube::faces) {
    bool fixed = true;
    for (int i : f) fixed = fixed && m.dom(i).size() == 1;
    if (fixed) q.push_back({h[f[0]], h[f[1]], h[f[2]], h[f[3]]});
  }
  return q;
}

}  // namespace

TEST_CASE("z2-homology: an odd 2-cycle fails as soon as its quads are fixed") {
  // block_2x2x1 within 8 hexahedra and 4 interior vertices has one
  // combinatorial mesh with an odd 2-cycle (docs/benchmarks/exhaustive-search.md). Built
  // vertex by vertex with only this rule of the two, it must fail at the
  // very step where the quads fixed so far first hold an odd 2-cycle (by the
  // independent checker of mesh/topology.hpp), and not before.
  const QuadMesh b = test::boundary("block_2x2x1.mesh");
  const Problem pb(b, Limits{8, 4});
  const test::Found f = test::search(pb, rules(Switch::Off, Switch::Off));
  int odd_meshes = 0;
  for (size_t k = 0; k < f.meshes.size(); ++k) {
    std::vector<Hex> left = f.meshes[k];
    if (check_topology(b.quads(), left, pb.nb() + f.interior[k]).even_2cycles) continue;
    ++odd_meshes;
    test::Builder m(pb, only_homology());
    std::vector<Hex> placed;
    bool odd_seen = false, failed = false;
    while (!left.empty() && !failed) {
      auto it = std::find_if(left.begin(), left.end(),
                             [&](const Hex& h) { return test::on_front(m.space().mesh(), h).has_value(); });
      REQUIRE(it != left.end());
      REQUIRE(m.glue(*it));
      for (int i = 4; i < 8 && !failed; ++i) {
        // The faces whose vertices are fixed once v_i is.
        std::vector<Quad> next = complex_of(b, placed);
        for (const auto& fc : cube::faces) {
          bool fixed = true;
          for (int j : fc) fixed = fixed && (j == i || m.dom(j).size() == 1);
          if (fixed) next.push_back({m.glued()[fc[0]], m.glued()[fc[1]], m.glued()[fc[2]], m.glued()[fc[3]]});
        }
        failed = !m.fix(i);
        if (failed) CHECK(odd_2cycle(next) % 2 == 1);  // it fails for the odd 2-cycle
        if (!failed) odd_seen = odd_2cycle(fixed_quads(b, placed, m)) % 2 == 1;
        CHECK_FALSE(odd_seen);  // it would have had to fail already
      }
      if (failed) break;
      placed.push_back(m.glued());
      REQUIRE(m.space().fold(m.glued()));
      left.erase(it);
    }
    CHECK(failed);
  }
  CHECK(odd_meshes == 1);
}

TEST_CASE("z2-homology: an even 2-cycle closes without failing") {
  const QuadMesh b = test::boundary("cube.mesh");
  const Problem pb(b, Limits{30, 8});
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
  test::Builder m(pb, only_homology());
  CHECK(m.place(h1));
  CHECK(m.place(h2));
  // The basis has one row per quad that closes no 2-cycle.
  const long quads = 6 + 5 + 5;
  CHECK(m.space().mesh().cycles().rank() == quads - rank2);
}

TEST_CASE("z2-homology: a boundary with an odd 2-cycle fails at once") {
  // K_{2,3} on the sphere: poles 0, 1 and equator 2, 3, 4; three quads.
  MeshData d;
  d.source = "k23";
  d.points = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-0.5, 0.8, 0}, {-0.5, -0.8, 0}};
  d.quads = {{0, 2, 1, 3}, {0, 3, 1, 4}, {0, 4, 1, 2}};
  const Problem pb(QuadMesh::from_data(d), Limits{1, 1});
  HexSpace s(pb, only_homology());
  CHECK(s.status() == SS_FAILED);
  // An even sphere is fine.
  const Problem pc(test::boundary("cube.mesh"), Limits{1, 1});
  HexSpace t(pc, only_homology());
  CHECK(t.status() != SS_FAILED);
}

// ---------------------------------------------------------------------------
// Bipartite on crafted partial meshes: what the rule removes is what the
// model without it keeps and the colours rule out.

namespace {

/// The domain of position j once h is glued (and the positions in `fixed`
/// are set to h's labels).
std::set<int> dom_after(const Problem& pb, const ModelOptions& mo, const Hex& h, int j,
                        std::initializer_list<int> fixed = {}) {
  test::Builder b(pb, mo);
  REQUIRE(b.glue(h));
  for (int i : fixed) REQUIRE(b.fix(i));
  return b.dom(j);
}

}  // namespace

TEST_CASE("bipartite: a glued hexahedron's free vertices lose the labels of the wrong colour") {
  // The cube's colouring is the parity of x + y + z of vertex v (bits of v).
  const QuadMesh c = test::boundary("cube.mesh");
  for (int v = 0; v < 8; ++v) REQUIRE(c.colouring()[v] == (__builtin_popcount(v) & 1));
  for (const char* name : {"cube.mesh", "block_3x1x1.mesh", "pyramid.mesh"}) {
    CAPTURE(name);
    const QuadMesh b = test::boundary(name);
    const Problem pb(b, Limits{30, 2});
    const int nb = b.num_vertices();
    bool removed = false;
    for (const Quad& q : b.quads()) {
      const Hex h{q[0], q[3], q[2], q[1], 0, 0, 0, 0};  // v4..v7 unused: only glued
      for (int j = 4; j < 8; ++j) {
        CAPTURE(j);
        const std::set<int> on = dom_after(pb, rules(Switch::On, Switch::Off), h, j);
        const std::set<int> off = dom_after(pb, rules(Switch::Off, Switch::Off), h, j);
        // Position j needs v0's colour iff cube::colour[j] == cube::colour[0].
        const int want = b.colouring()[h[0]] ^ cube::colour[0] ^ cube::colour[j];
        std::set<int> expect;
        for (int v : off)
          if (v >= nb || b.colouring()[v] == want) expect.insert(v);
        CHECK(on == expect);
        removed = removed || on.size() < off.size();
      }
    }
    if (std::string(name) != "cube.mesh") CHECK(removed);  // the rule bites
  }
}

TEST_CASE("bipartite: colours are folded in on completion and bind the next hexahedron") {
  const QuadMesh b = test::boundary("cube.mesh");
  const Problem pb(b, Limits{30, 8});
  const Hex h1{0, 1, 3, 2, 8, 9, 11, 10};  // 8, 11 colour 1; 9, 10 colour 0
  const Hex h2{8, 9, 11, 10, 12, 13, 15, 14};
  for (Switch bip : {Switch::On, Switch::Off}) {
    test::Builder m(pb, rules(bip, Switch::Off));
    REQUIRE(m.place(h1));
    REQUIRE(m.glue(h2));
    if (bip == Switch::Off) continue;
    // v4 of h2 is joined to v0 = 8 (colour 1): it needs colour 0, so 8's
    // class-mates of colour 1 (the boundary's, and 11) are gone.
    const ColourClasses& cc = m.space().mesh().colours();
    for (int v : m.dom(4))
      if (cc.class_of(v) >= 0) CHECK(cc.colour_of(v) != cc.colour_of(8));
    CHECK(cc.colour_of(8) == 1);
    CHECK(cc.colour_of(11) == 1);
    CHECK(cc.colour_of(9) == 0);
  }
}

TEST_CASE("bipartite: several boundary components are coloured up to a swap each") {
  const QuadMesh b = two_cubes();
  REQUIRE(b.components().size() == 2);
  const Problem pb(b, Limits{30, 2});  // 0..7 first cube, 8..15 second, 16, 17 interior
  // A hexahedron glued on a quad of the first cube, reaching the second.
  const HexSpace root(pb, rules(Switch::On, Switch::Off));
  const Quad q = b.quads().front();
  const auto glued = test::on_front(root.mesh(), Hex{q[0], q[3], q[2], q[1], 8, 9, 10, 11});
  REQUIRE(glued.has_value());
  // Before anything of the second cube is used, its labels fit either colour.
  const std::set<int> off = dom_after(pb, rules(Switch::Off, Switch::Off), *glued, 4);
  const std::set<int> on = dom_after(pb, rules(Switch::On, Switch::Off), *glued, 4);
  for (int v = 8; v < 16; ++v) CHECK(on.count(v) == off.count(v));
  // Once v4 is a vertex of the second cube, its colouring is fixed relative
  // to the first: v5 (joined to v4) then has only the other colour there.
  test::Builder m(pb, rules(Switch::On, Switch::Off));
  REQUIRE(m.glue(*glued));
  const int c4 = *std::find_if(on.begin(), on.end(), [](int v) { return v >= 8 && v < 16; });
  REQUIRE(m.fix(4, c4));
  for (int v : m.dom(5))
    if (v >= 8 && v < 16) CHECK(b.colouring()[v] != b.colouring()[c4]);
}

TEST_CASE("bipartite: a boundary that is not bipartite fails at once") {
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
  // Off by default there, and the whole model then does not fail at once.
  CHECK_FALSE(resolve_rules(pb, ModelOptions{}).has("bipartite"));
  HexSpace m(pb, ModelOptions{});
  CHECK(m.status() != SS_FAILED);
  HexSpace forced(pb, rules(Switch::On, Switch::Auto));
  CHECK(forced.status() == SS_FAILED);
  // The spindle is bipartite: forcing the rule does not fail.
  const Problem ps(test::boundary("spindle.mesh"), Limits{1, 1});
  HexSpace t(ps, rules(Switch::On, Switch::Off));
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
    REQUIRE(resolve_rules(pb, ModelOptions{}).has("bipartite"));
    REQUIRE(resolve_rules(pb, ModelOptions{}).has("z2-homology"));
    const Outcome on = run(pb, Switch::On, Switch::On);
    const Outcome no_bip = run(pb, Switch::Off, Switch::On);
    const Outcome no_hom = run(pb, Switch::On, Switch::Off);
    const Outcome off = run(pb, Switch::Off, Switch::Off);
    // Auto is On on balls: the default search finds the same meshes.
    ModelOptions plain;
    plain.set("manifold", false);
    CHECK(test::search(pb, plain).stats.solutions == on.count);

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
  CHECK(resolve_rules(ball, ModelOptions{}).has("bipartite"));
  CHECK(resolve_rules(ball, ModelOptions{}).has("z2-homology"));
  CHECK_FALSE(resolve_rules(torus, ModelOptions{}).has("bipartite"));
  CHECK_FALSE(resolve_rules(torus, ModelOptions{}).has("z2-homology"));
  CHECK(resolve_rules(torus, rules(Switch::On, Switch::On)).has("bipartite"));
  CHECK(resolve_rules(torus, rules(Switch::On, Switch::On)).has("z2-homology"));
  CHECK_FALSE(resolve_rules(ball, rules(Switch::Off, Switch::On)).has("bipartite"));
  CHECK_FALSE(resolve_rules(ball, rules(Switch::On, Switch::Off)).has("z2-homology"));
  auto names = resolve_rules(ball, ModelOptions{}).names();
  CHECK(std::count(names.begin(), names.end(), "bipartite") == 1);
  CHECK(std::count(names.begin(), names.end(), "z2-homology") == 1);
  names = resolve_rules(torus, ModelOptions{}).names();
  CHECK(std::count(names.begin(), names.end(), "bipartite") == 0);
  // Two disjoint balls: bounds_balls, both on.
  const Problem two(two_cubes(), Limits{2, 0});
  CHECK(resolve_rules(two, ModelOptions{}).has("bipartite"));
  CHECK(resolve_rules(two, ModelOptions{}).has("z2-homology"));
}
