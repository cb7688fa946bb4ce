// hexcp tests — the brute-force oracle (tests/oracle.hpp) against the
// model: on tiny boundaries the search must find exactly the meshes the
// oracle enumerates from the thesis's definition (4.1), with the optional
// rules off and with the front bound and look-ahead on or off; with the
// bipartite and Z2-homology rules on, exactly the oracle's meshes that
// pass the oracle's own checks of those invariants. Also tests of the
// oracle itself: its cube, its validity check, its pruned search against
// its plain one, its completion API, its polycube boundaries, and how many
// of its meshes are pinched (reported, not asserted).
#include <doctest/doctest.h>

#include <chrono>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "mesh/hex_pattern.hpp"
#include "mesh/topology.hpp"
#include "oracle.hpp"
#include "polycube.hpp"
#include "search_util.hpp"

using namespace hexcp;
using oracle::MeshKey;

namespace {

QuadMesh polycube_boundary(const std::vector<test::Cell>& cells) {
  return QuadMesh::from_data(test::polycube_surface(cells, test::polycube_name(cells)));
}

std::vector<Hex> grid(const std::string& name) {
  return read_mesh(std::string(HEXCP_SOURCE_DIR) + "/examples/data/grids/" + name).hexes;
}

std::string describe(const MeshKey& m) {
  std::ostringstream s;
  for (const Hex& h : m) {
    s << "(";
    for (int i = 0; i < 8; ++i) s << (i ? " " : "") << h[i];
    s << ")";
  }
  return s.str();
}

/// What one side has and the other lacks, for failure messages.
std::string difference(const std::set<MeshKey>& model, const std::set<MeshKey>& oracle) {
  std::ostringstream s;
  int extra = 0, missed = 0;
  std::string first_extra, first_missed;
  for (const auto& m : model)
    if (!oracle.count(m) && extra++ == 0) first_extra = describe(m);
  for (const auto& m : oracle)
    if (!model.count(m) && missed++ == 0) first_missed = describe(m);
  s << "model " << model.size() << " meshes, oracle " << oracle.size() << "; the model has "
    << extra << " the oracle does not" << (extra ? " (e.g. " + first_extra + ")" : "")
    << ", misses " << missed << (missed ? " (e.g. " + first_missed + ")" : "");
  return s.str();
}

ModelOptions rules(Switch bipartite, Switch homology, bool bound = true, bool lookahead = true,
                   bool manifold = false, bool vertex_bound = true) {
  ModelOptions mo;
  mo.set("front-vertex-bound", vertex_bound);
  mo.set("manifold", manifold);
  mo.set("bipartite", bipartite);
  mo.set("z2-homology", homology);
  mo.set("front-bound", bound);
  mo.set("front-lookahead", lookahead);
  return mo;
}

/// The model's meshes, by the oracle's canonical form; each must be new.
std::set<MeshKey> model_meshes(const Problem& pb, const ModelOptions& mo) {
  const test::Found f = test::search(pb, mo);
  REQUIRE(f.stats.complete);
  REQUIRE(f.meshes.size() == f.stats.solutions);
  std::set<MeshKey> s;
  for (const auto& m : f.meshes) s.insert(oracle::canonical(m, pb.nb()));
  CHECK_MESSAGE(s.size() == f.meshes.size(), "the model found a mesh twice");
  return s;
}

/// A bundled boundary and limits.
struct Bundled {
  const char* name;
  int h, v;
};

struct Instance {
  std::string name;
  QuadMesh boundary;
  int h, v;
  bool heavy = false;  ///< Release build only
};

/// The oracle's meshes against the model's, with every rule configuration;
/// returns a line for the report.
std::string compare_with_model(const Instance& x) {
  CAPTURE(x.name);
  CAPTURE(x.h);
  CAPTURE(x.v);
  const auto t0 = std::chrono::steady_clock::now();
  const oracle::Oracle o(x.boundary, {x.h, x.v});
  const std::set<MeshKey> all = o.meshes();
  const double oracle_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::set<MeshKey> bipartite, even, both, unpinched, all_rules;
  size_t pinched = 0, pinched_both = 0;
  for (const MeshKey& m : all) {
    const bool b = oracle::vertex_graph_bipartite(m), e = oracle::every_2cycle_even(m);
    // The project's checkers (mesh/topology), written independently, agree.
    const TopologyReport t = check_topology(x.boundary.quads(), m, o.labels());
    CHECK(b == t.bipartite);
    CHECK(e == t.even_2cycles);
    const bool p = oracle::pinches(m, o.nb()).pinched();
    if (b) bipartite.insert(m);
    if (e) even.insert(m);
    if (b && e) both.insert(m);
    pinched += p;
    pinched_both += p && b && e;
    if (!p) unpinched.insert(m);
    if (!p && b && e) all_rules.insert(m);
  }
  const auto t1 = std::chrono::steady_clock::now();
  const Problem pb(x.boundary, Limits{x.h, x.v});
  std::size_t model_count = 0;
  for (auto [bound, lookahead, vertex] :
       {std::tuple{true, true, true}, std::tuple{false, false, false}, std::tuple{true, false, true},
        std::tuple{false, true, false}, std::tuple{true, true, false}, std::tuple{false, false, true}}) {
    CAPTURE(bound);
    CAPTURE(lookahead);
    CAPTURE(vertex);
    const auto found = model_meshes(pb, rules(Switch::Off, Switch::Off, bound, lookahead, false, vertex));
    CHECK_MESSAGE(found == all, difference(found, all));
    if (bound && lookahead) model_count = found.size();
  }
  const auto with_bipartite = model_meshes(pb, rules(Switch::On, Switch::Off));
  CHECK_MESSAGE(with_bipartite == bipartite,
                "bipartite on: " << difference(with_bipartite, bipartite));
  const auto with_homology = model_meshes(pb, rules(Switch::Off, Switch::On));
  CHECK_MESSAGE(with_homology == even, "homology on: " << difference(with_homology, even));
  const auto with_both = model_meshes(pb, rules(Switch::On, Switch::On));
  CHECK_MESSAGE(with_both == both, "both on: " << difference(with_both, both));
  // The manifold rule keeps exactly the meshes the oracle's link check calls unpinched.
  const auto with_manifold = model_meshes(pb, rules(Switch::Off, Switch::Off, true, true, true));
  CHECK_MESSAGE(with_manifold == unpinched, "manifold on: " << difference(with_manifold, unpinched));
  const auto with_all = model_meshes(pb, rules(Switch::On, Switch::On, true, true, true));
  CHECK_MESSAGE(with_all == all_rules, "all rules on: " << difference(with_all, all_rules));
  const double model_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  std::ostringstream s;
  s << x.name << " H<=" << x.h << " V<=" << x.v << ": " << all.size() << " meshes (model "
    << model_count << "), bipartite " << bipartite.size() << ", even 2-cycles " << even.size()
    << ", both " << both.size() << "; pinched " << pinched << " (unpinched " << unpinched.size() << ")"
    << " (of those with both invariants: " << pinched_both << "); oracle " << oracle_s
    << " s, 9 searches " << model_s << " s";
  return s.str();
}

void compare_all(const std::vector<Instance>& instances) {
  for (const Instance& x : instances) {
    if (test::sanitized && x.heavy) continue;
    MESSAGE(compare_with_model(x));
  }
}

struct Level {
  int h, v;
  bool heavy = false;
};

/// A bundled boundary (examples/data/NAME.mesh) at several limits.
void compare_bundled(const std::string& name, const std::vector<Level>& levels) {
  const QuadMesh b = test::boundary(name + ".mesh");
  std::vector<Instance> instances;
  for (const Level& l : levels) instances.push_back({name, b, l.h, l.v, l.heavy});
  compare_all(instances);
}

}  // namespace

// ---------------------------------------------------------------------------
// The oracle itself.

TEST_CASE("oracle: its cube (derived from coordinates) is the model's cube pattern") {
  const auto& c = oracle::cube();
  // The same outward 4-cycles (up to the start), the same edges.
  std::set<std::vector<int>> ours, model;
  auto smallest_start = [](std::array<int, 4> f) {
    std::vector<int> best(f.begin(), f.end());
    for (int r = 1; r < 4; ++r) {
      std::rotate(f.begin(), f.begin() + 1, f.end());
      best = std::min(best, std::vector<int>(f.begin(), f.end()));
    }
    return best;
  };
  for (const auto& f : c.faces) ours.insert(smallest_start(f));
  for (const auto& f : cube::faces) model.insert(smallest_start(f));
  CHECK(ours == model);
  CHECK(c.faces[0] == std::array<int, 4>{0, 3, 2, 1});  // the face the search closes
  std::set<std::array<int, 2>> e1(c.edges.begin(), c.edges.end()), e2;
  for (auto [a, b] : cube::edges) e2.insert({std::min(a, b), std::max(a, b)});
  CHECK(e1 == e2);
  // 24 distinct rotations, each mapping outward faces to outward faces.
  std::set<std::array<int, 8>> distinct(c.rotations.begin(), c.rotations.end());
  CHECK(distinct.size() == 24);
  for (const auto& r : c.rotations) {
    std::set<std::vector<int>> image;
    for (const auto& f : c.faces)
      image.insert(smallest_start({r[f[0]], r[f[1]], r[f[2]], r[f[3]]}));
    CHECK(image == ours);
  }
}

TEST_CASE("oracle: the validity check accepts the bundled grids and rejects each broken rule") {
  for (const char* name :
       {"cube.mesh", "block_2x1x1.mesh", "block_2x2x1.mesh", "block_3x1x1.mesh"}) {
    CAPTURE(name);
    const QuadMesh b = test::boundary(name);
    const std::vector<Hex> g = grid(name);
    const oracle::Oracle o(b, {static_cast<int>(g.size()), 0});
    CHECK(o.is_valid_mesh(g));
    // Each hexahedron in any of its rotations: the same mesh.
    std::vector<Hex> turned = g;
    for (size_t i = 0; i < turned.size(); ++i) {
      const auto& r = oracle::cube().rotations[(7 * i + 3) % 24];
      for (int k = 0; k < 8; ++k) turned[i][k] = g[i][r[k]];
    }
    CHECK(o.is_valid_mesh(turned));
    CHECK(oracle::canonical(turned, o.nb()) == oracle::canonical(g, o.nb()));
    // Mirrored (faces inward), a vertex twice, a missing hexahedron, one too many.
    std::vector<Hex> mirrored = g;
    for (Hex& h : mirrored) h = {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]};
    CHECK_FALSE(o.is_valid_mesh(mirrored));
    std::vector<Hex> twice = g;
    twice[0][7] = twice[0][0];
    CHECK_FALSE(o.is_valid_mesh(twice));
    if (g.size() > 1) CHECK_FALSE(o.is_valid_mesh({g.begin() + 1, g.end()}));
    std::vector<Hex> more = g;
    more.push_back(g[0]);
    CHECK_FALSE(oracle::Oracle(b, {static_cast<int>(more.size()), 0}).is_valid_mesh(more));
  }
  // Two hexahedra that share a face as different 4-cycles: the 2x1x1 grid
  // with two labels of the shared face swapped in one hexahedron.
  const QuadMesh b = test::boundary("block_2x1x1.mesh");
  const std::vector<Hex> g = grid("block_2x1x1.mesh");
  const oracle::Oracle o(b, {2, 0});
  CHECK(o.is_valid_mesh(g));
  std::vector<Hex> crossed = g;
  for (int& v : crossed[1]) v = v == 1 ? 7 : v == 7 ? 1 : v;
  CHECK_FALSE(o.is_valid_mesh(crossed));
}

TEST_CASE("oracle: the pruned search finds what the plain one does (any labelling)") {
  for (Bundled c : {Bundled{"cube.mesh", 7, 2}, Bundled{"block_2x1x1.mesh", 3, 1},
                    Bundled{"block_2x1x1.mesh", 4, 0}}) {
    CAPTURE(c.name);
    const QuadMesh b = test::boundary(c.name);
    const oracle::Oracle pruned(b, {c.h, c.v}), plain(b, {c.h, c.v}, oracle::Options{false});
    std::set<MeshKey> fresh, every, slow;
    long labelled = 0;
    pruned.for_each_mesh([&](const oracle::Mesh& m) {
      return fresh.insert(oracle::canonical(m, b.num_vertices())), true;
    });
    pruned.for_each_mesh(
        [&](const oracle::Mesh& m) {
          ++labelled;
          return every.insert(oracle::canonical(m, b.num_vertices())), true;
        },
        oracle::Labels::All);
    plain.for_each_mesh(
        [&](const oracle::Mesh& m) {
          return slow.insert(oracle::canonical(m, b.num_vertices())), true;
        },
        oracle::Labels::All);
    CHECK(fresh.size() == 1);
    CHECK(fresh == every);
    CHECK(fresh == slow);
    CHECK(labelled >= static_cast<long>(every.size()));
  }
  // Completions of partial meshes: the labels each position of a slot
  // takes, pruned and plain, where the slot is glued to a boundary quad
  // (v0..v3 fixed so that face (v0, v3, v2, v1) is the quad, as the
  // model's front does) and where one more vertex is fixed.
  const QuadMesh b = test::boundary("block_2x1x1.mesh");
  const std::vector<Hex> g = grid("block_2x1x1.mesh");
  const oracle::Oracle pruned(b, {3, 1}), plain(b, {3, 1}, oracle::Options{false});
  const Quad q = b.quads()[0];
  oracle::PartialHex glued = oracle::free_hex;
  glued[0] = q[0], glued[3] = q[1], glued[2] = q[2], glued[1] = q[3];
  for (const oracle::Mesh& placed : {oracle::Mesh{}, oracle::Mesh{g[1]}}) {
    const auto support = pruned.slot_support(placed, glued);
    CHECK(support == plain.slot_support(placed, glued));
    for (int k = 0; k < 4; ++k) CHECK(support[k] == std::set<int>{glued[k]});
    for (int k = 4; k < 8; ++k) CHECK(support[k].size() == 1);  // the grid only, at these limits
  }
  // Three positions fixed, five free: every tuple is tried.
  if (test::sanitized) return;  // slow there (measured: docs/benchmarks/build.md)
  oracle::PartialHex three = oracle::free_hex;
  three[0] = q[0], three[3] = q[1], three[2] = q[2];
  const auto wide = pruned.slot_support({}, three);
  CHECK(wide == plain.slot_support({}, three));
  CHECK(wide[1] == std::set<int>{q[3]});
}

TEST_CASE("oracle: the pruned search finds what the plain one does (near complete meshes)") {
  // Each mesh of three instances with one or two hexahedra removed, the
  // slot's first four positions fixed as in a removed one: the labels
  // each position of the slot takes are the same in both searches, and
  // include the removed hexahedron's.
  for (Bundled c : {Bundled{"cube.mesh", 7, 8}, Bundled{"block_2x2x1.mesh", 8, 0},
                    Bundled{"block_2x1x1.mesh", 6, 4}}) {
    CAPTURE(c.name);
    const QuadMesh b = test::boundary(c.name);
    const std::set<MeshKey> meshes = oracle::Oracle(b, {c.h, c.v}).meshes();
    CHECK(meshes.size() == 2);
    for (const MeshKey& m : meshes) {
      // H = |m|: at most one hexahedron after the slot's.
      const oracle::Bounds tight{static_cast<int>(m.size()), c.v};
      const oracle::Oracle pruned(b, tight), plain(b, tight, oracle::Options{false});
      for (size_t drop = 1; drop <= std::min<size_t>(2, m.size()); ++drop) {
        const oracle::Mesh placed(m.begin(), m.end() - static_cast<long>(drop));
        const Hex& removed = m[m.size() - drop];
        oracle::PartialHex slot = oracle::free_hex;
        for (int k = 0; k < 4; ++k) slot[k] = removed[k];
        const auto support = pruned.slot_support(placed, slot);
        CHECK(support == plain.slot_support(placed, slot));
        for (int k = 0; k < 8; ++k) CHECK(support[k].count(removed[k]) == 1);
      }
    }
  }
}

TEST_CASE("oracle: completions of a partial mesh") {
  const QuadMesh b = test::boundary("block_2x1x1.mesh");
  const std::vector<Hex> g = grid("block_2x1x1.mesh");
  const oracle::Oracle o(b, {2, 0});
  // The grid's first hexahedron placed: one completion, the grid.
  std::vector<oracle::Mesh> got;
  o.for_each_completion({g[0]}, [&](const oracle::Mesh& m) { return got.push_back(m), true; });
  REQUIRE(got.size() == 1);
  CHECK(got[0].front() == g[0]);
  CHECK(oracle::canonical(got[0], o.nb()) == oracle::canonical(g, o.nb()));
  // A slot with one vertex fixed: the completions that use it there. With
  // the grid's second hexahedron placed, the first one, in each rotation
  // that puts g[0][0] at position 6.
  oracle::PartialHex slot = oracle::free_hex;
  slot[6] = g[0][0];
  std::set<Hex> tuples;
  o.for_each_slot_completion({g[1]}, slot, [&](const oracle::Mesh& m, const Hex& t) {
    CHECK(m.size() == 2);
    return tuples.insert(t), true;
  });
  CHECK(tuples.size() == 3);  // the rotations fixing one corner
  for (const Hex& t : tuples)
    CHECK(oracle::canonical({t}, o.nb()) == oracle::canonical({g[0]}, o.nb()));
  // A position no completion uses: the label of g[1] that g[0] lacks.
  for (int v : g[1])
    if (std::find(g[0].begin(), g[0].end(), v) == g[0].end()) slot[6] = v;
  CHECK(o.slot_support({g[1]}, slot)[0].empty());
  // A placed set that breaks the definition has no completion; the same
  // hexahedron twice, a mirrored one, a label out of range.
  Hex mirrored = {g[0][4], g[0][5], g[0][6], g[0][7], g[0][0], g[0][1], g[0][2], g[0][3]};
  Hex out_of_range = g[0];
  out_of_range[0] = o.labels();
  for (const oracle::Mesh& bad :
       {oracle::Mesh{g[0], g[0]}, oracle::Mesh{mirrored}, oracle::Mesh{out_of_range}}) {
    bool any = false;
    o.for_each_completion(bad, [&](const oracle::Mesh&) { return any = true, true; });
    CHECK_FALSE(any);
  }
  // A visitor that returns false stops the enumeration.
  int visits = 0;
  CHECK_FALSE(oracle::Oracle(b, {6, 4}).for_each_mesh(
      [&](const oracle::Mesh&) { return ++visits, false; }));
  CHECK(visits == 1);
  // Limits with room for a detached closed component are refused.
  CHECK_THROWS_AS(oracle::Oracle(test::boundary("cube.mesh"), {8, 4}).meshes(), std::domain_error);
  CHECK_NOTHROW(oracle::Oracle(test::boundary("cube.mesh"), {8, 3}).meshes());  // 11 labels
  CHECK_NOTHROW(oracle::Oracle(test::boundary("cube.mesh"), {7, 4}).meshes());
}

TEST_CASE("oracle: polycube surfaces read like the bundled blocks") {
  auto same_surface = [](const MeshData& a, const MeshData& b) {
    auto corners = [](const MeshData& d) {
      std::set<std::vector<std::array<double, 3>>> s;
      for (const Quad& q : d.quads) {
        std::vector<std::array<double, 3>> c;
        for (int v : q) c.push_back({d.points[v].x, d.points[v].y, d.points[v].z});
        std::sort(c.begin(), c.end());
        s.insert(c);
      }
      return s;
    };
    return corners(a) == corners(b);
  };
  const MeshData domino = test::polycube_surface({{0, 0, 0}, {1, 0, 0}}, "domino");
  const MeshData bundled = read_mesh(test::data("block_2x1x1.mesh"));
  CHECK(same_surface(domino, bundled));
  REQUIRE(domino.points.size() == bundled.points.size());
  for (size_t i = 0; i < domino.points.size(); ++i) {
    CHECK(domino.points[i].x == bundled.points[i].x);
    CHECK(domino.points[i].y == bundled.points[i].y);
    CHECK(domino.points[i].z == bundled.points[i].z);
  }
  CHECK(same_surface(test::polycube_surface({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, "line"),
                     read_mesh(test::data("block_3x1x1.mesh"))));
  CHECK(same_surface(test::polycube_surface(test::random_polycube(4, 23), "square"),
                     read_mesh(test::data("block_2x2x1.mesh"))));
  // A seed is the same polycube everywhere (std::mt19937 is specified).
  CHECK(test::polycube_name(test::random_polycube(4, 19)) ==
        "polycube (0,0,0) (0,0,1) (0,0,2) (1,0,2)");
  for (unsigned seed = 1; seed <= 30; ++seed) {
    const QuadMesh b = polycube_boundary(test::random_polycube(4, seed));
    CHECK(b.bounds_balls());
    CHECK(b.reoriented_quads() == 0);  // written outward, as the bundled files are
  }
}

TEST_CASE("oracle: its invariant checks find an odd 2-cycle and pinched meshes") {
  // The 2x2x1 block's one mesh with an odd 2-cycle (13 quads).
  const QuadMesh b = test::boundary("block_2x2x1.mesh");
  const oracle::Oracle o(b, {8, 0});
  std::size_t odd = 0, non_bipartite = 0;
  for (const MeshKey& m : o.meshes()) {
    odd += !oracle::every_2cycle_even(m);
    non_bipartite += !oracle::vertex_graph_bipartite(m);
  }
  CHECK(odd == 1);
  CHECK(non_bipartite == 0);
  // One of block_3x1x1's meshes with H <= 9, V <= 6: valid, bipartite,
  // every 2-cycle even, and pinched along boundary edge 3-7, which lies in
  // the third grid cube (alone: both boundary quads at the edge are its
  // faces) and in a separate ring of three hexahedra.
  const QuadMesh line = test::boundary("block_3x1x1.mesh");
  const std::vector<Hex> ring = {{0, 1, 5, 4, 3, 7, 16, 17},     {0, 1, 7, 3, 8, 9, 18, 19},
                                 {0, 3, 17, 4, 8, 19, 20, 12},   {1, 2, 6, 5, 9, 10, 14, 13},
                                 {1, 5, 16, 7, 9, 13, 21, 18},   {2, 3, 7, 6, 10, 11, 15, 14},
                                 {3, 7, 16, 17, 19, 18, 21, 20}, {4, 5, 13, 12, 17, 16, 21, 20},
                                 {8, 9, 18, 19, 12, 13, 21, 20}};
  CHECK(oracle::Oracle(line, {9, 6}).is_valid_mesh(ring));
  // Its canonical form does not depend on the interior labels.
  std::vector<Hex> renamed = ring;
  for (Hex& h : renamed)
    for (int& v : h)
      if (v >= 16) v = 16 + (v - 16 + 4) % 6;
  CHECK(renamed != ring);
  CHECK(oracle::canonical(renamed, 16) == oracle::canonical(ring, 16));
  CHECK(oracle::vertex_graph_bipartite(ring));
  CHECK(oracle::every_2cycle_even(ring));
  const oracle::PinchReport p = oracle::pinches(ring, 16);
  CHECK(p.edges == std::vector<std::array<int, 2>>{{3, 7}});
  CHECK(p.vertices == std::vector<int>{3, 7});
  // A grid is not pinched; two cubes that share only an edge are, at the
  // edge and at its two ends.
  CHECK_FALSE(oracle::pinches(grid("block_2x2x1.mesh"), 18).pinched());
  const std::vector<Hex> edge_pair = {{0, 1, 2, 3, 4, 5, 6, 7}, {2, 8, 9, 10, 6, 11, 12, 13}};
  const oracle::PinchReport r = oracle::pinches(edge_pair, 14);
  CHECK(r.edges == std::vector<std::array<int, 2>>{{2, 6}});
  CHECK(r.vertices == std::vector<int>{2, 6});
  // A vertex-only contact: the vertex alone.
  const oracle::PinchReport s =
      oracle::pinches({{0, 1, 2, 3, 4, 5, 6, 7}, {6, 8, 9, 10, 11, 12, 13, 14}}, 15);
  CHECK(s.edges.empty());
  CHECK(s.vertices == std::vector<int>{6});
}

// ---------------------------------------------------------------------------
// The model against the oracle.

TEST_CASE("oracle: the cube: the search finds exactly the oracle's meshes") {
  compare_bundled("cube", {{1, 0}, {2, 1}, {6, 3}, {7, 3}, {7, 8}});
}

TEST_CASE("oracle: the 2x1x1 block: the search finds exactly the oracle's meshes") {
  compare_bundled("block_2x1x1", {{1, 2}, {2, 0}, {5, 3}, {6, 4}, {8, 8, true}});
}

TEST_CASE("oracle: the 2x2x1 block: the search finds exactly the oracle's meshes") {
  compare_bundled("block_2x2x1", {{3, 1}, {4, 0}, {8, 0}, {8, 4, true}});
}

TEST_CASE("oracle: polycubes of 3 cubes: the search finds exactly the oracle's meshes") {
  const auto bent = test::random_polycube(3, 1), line = test::random_polycube(3, 9);
  CHECK(test::polycube_name(bent) == "polycube (0,0,0) (0,1,0) (0,1,1)");
  CHECK(test::polycube_name(line) == "polycube (0,0,0) (0,0,1) (0,0,2)");
  const QuadMesh l = polycube_boundary(bent), i = polycube_boundary(line);
  compare_all({{"L of 3", l, 2, 2},
               {"L of 3", l, 3, 0},
               {"L of 3", l, 7, 4},
               {"line of 3", i, 5, 0},
               {"line of 3", i, 7, 4},
               {"line of 3", i, 9, 6, true}});
}

TEST_CASE("oracle: polycubes of 4 cubes: the search finds exactly the oracle's meshes") {
  struct Shape {
    const char* name;
    unsigned seed;
    const char* cells;
    int h, v;
    bool heavy;
  };
  const Shape shapes[] = {
      {"S of 4", 2, "polycube (1,0,0) (0,1,0) (1,1,0) (0,2,0)", 8, 2, true},
      {"tripod of 4", 3, "polycube (1,0,0) (0,1,0) (1,1,0) (1,1,1)", 8, 2, false},
      {"screw of 4", 4, "polycube (1,0,0) (0,1,0) (1,1,0) (0,1,1)", 8, 3, false},
      {"T of 4", 7, "polycube (0,0,0) (0,1,0) (0,2,0) (0,1,1)", 6, 2, false},
      {"L of 4", 19, "polycube (0,0,0) (0,0,1) (0,0,2) (1,0,2)", 8, 2, true},
      {"square of 4", 23, "polycube (0,0,0) (1,0,0) (0,1,0) (1,1,0)", 8, 2, false},
  };
  std::vector<Instance> instances;
  for (const Shape& s : shapes) {
    const auto cells = test::random_polycube(4, s.seed);
    CHECK(test::polycube_name(cells) == s.cells);
    instances.push_back({s.name, polycube_boundary(cells), s.h, s.v, s.heavy});
  }
  compare_all(instances);
}
