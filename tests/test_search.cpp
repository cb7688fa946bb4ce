// hexcp tests: the Gecode model enumerates every mesh exactly once.
#include <doctest/doctest.h>

#include <cmath>

#include "search_util.hpp"

using namespace hexcp;
using namespace hexcp::test;

namespace {

Problem problem(const std::string& name, int h, int v) { return Problem(boundary(name), Limits{h, v}); }

void require_all_valid(const Problem& pb, const Found& f) {
  for (size_t i = 0; i < f.meshes.size(); ++i) {
    auto r = check_hex_mesh(pb.boundary(), f.meshes[i], pb.nb() + f.interior[i]);
    INFO("solution " << i + 1 << ": " << (r.failures.empty() ? "" : r.failures[0]));
    REQUIRE(r.valid);
    REQUIRE_FALSE(r.mirrored);
    CHECK(r.interior_vertices == f.interior[i]);
  }
}

}  // namespace

TEST_CASE("search: the cube with one hexahedron and no interior vertex is the cube") {
  const Problem pb = problem("cube.mesh", 1, 0);
  Found f = search(pb);
  CHECK(f.stats.complete);
  REQUIRE(f.stats.solutions == 1);
  REQUIRE(f.meshes.size() == 1);
  require_all_valid(pb, f);
  CHECK(canonical(f.meshes[0], pb.nb()) == Canon{{0, 1, 2, 3, 4, 5, 6, 7}});
}

TEST_CASE("search: the 2x1x1 block with 2 hexahedra and no interior vertex has one mesh") {
  const Problem pb = problem("block_2x1x1.mesh", 2, 0);
  Found f = search(pb);
  CHECK(f.stats.complete);
  CHECK(f.stats.solutions == 1);
  require_all_valid(pb, f);
}

TEST_CASE("search: each bundled block's own grid is found") {
  struct Case {
    const char* name;
    int hexes, interior;
  };
  for (Case c : {Case{"cube.mesh", 1, 0}, Case{"block_2x1x1.mesh", 2, 0},
                 Case{"block_3x1x1.mesh", 3, 0}, Case{"block_2x2x1.mesh", 4, 0},
                 Case{"block_2x2x2.mesh", 8, 1}}) {
    CAPTURE(c.name);
    if (sanitized && c.interior > 0) continue;
    const Problem pb = problem(c.name, c.hexes, c.interior);
    MeshData grid = read_mesh(std::string(HEXCP_SOURCE_DIR) + "/examples/data/grids/" + c.name);
    Found f = search(pb);
    CHECK(f.stats.complete);
    require_all_valid(pb, f);
    auto found = canonical_set(f, pb.nb());
    CHECK(found.count(canonical(grid.hexes, pb.nb())) == 1);
  }
}

TEST_CASE("search: the solid torus ring's own grid is found (invariants forced on)") {
  // Both invariants are sound for any domain embedded in R^3 with a
  // bipartite, connected boundary (docs/model.md); off by default here.
  if (sanitized) return;  // 460,000 nodes: Release only
  const Problem pb = problem("torus_ring.mesh", 8, 0);
  ModelOptions mo;
  mo.set("bipartite", Switch::On);
  mo.set("z2-homology", Switch::On);
  MeshData grid = read_mesh(std::string(HEXCP_SOURCE_DIR) + "/examples/data/grids/torus_ring.mesh");
  Found f = search(pb, mo, 2);
  CHECK(f.stats.complete);
  require_all_valid(pb, f);
  CHECK(canonical_set(f, pb.nb()).count(canonical(grid.hexes, pb.nb())) == 1);
}

TEST_CASE("search: every solution written is a valid mesh (instances with many solutions)") {
  for (auto [name, h, v] : {std::tuple{"block_3x1x1.mesh", 12, 6}, std::tuple{"block_2x2x1.mesh", 8, 6},
                            std::tuple{"block_2x1x1.mesh", 8, 12}, std::tuple{"cube.mesh", 8, 8}}) {
    const std::string instance = name;
    INFO(instance);
    const Problem pb = problem(name, h, v);
    Found f = search(pb);
    CHECK(f.stats.complete);
    CHECK(f.stats.solutions == f.meshes.size());
    require_all_valid(pb, f);
    // Exactly once: no two solutions are the same mesh up to relabelling.
    CHECK(canonical_set(f, pb.nb()).size() == f.meshes.size());
  }
}

TEST_CASE("search: counts agree for 1 and 2 threads, vertex and value orders, precedence forms") {
  for (auto [name, h, v] : {std::tuple{"block_3x1x1.mesh", 12, 6}, std::tuple{"block_2x2x1.mesh", 8, 8},
                            std::tuple{"pyramid.mesh", 200, 5}}) {
    const std::string instance = name;
    INFO(instance);
    if (sanitized && std::string(name) == "block_2x2x1.mesh") continue;
    const Problem pb = problem(name, h, v);
    Found ref = search(pb);
    REQUIRE(ref.stats.complete);
    auto ref_set = canonical_set(ref, pb.nb());
    {
      Found f = search(pb, {}, 2);
      CHECK(f.stats.complete);
      CHECK(f.stats.solutions == ref.stats.solutions);
      CHECK(canonical_set(f, pb.nb()) == ref_set);
    }
    ModelOptions mo;
    mo.vertex_order = "in-order";
    CHECK(search(pb, mo, 1, false).stats.solutions == ref.stats.solutions);
    mo = {};
    mo.value_order = "decreasing";
    CHECK(search(pb, mo, 2, false).stats.solutions == ref.stats.solutions);
    for (Precedence p : {Precedence::Propagator, Precedence::Gecode}) {
      mo = {};
      mo.precedence = p;
      CHECK(search(pb, mo, 1, false).stats.solutions == ref.stats.solutions);
      mo.vertex_order = "in-order";
      CHECK(search(pb, mo, 1, false).stats.solutions == ref.stats.solutions);
    }
    mo = {};
    mo.set("front-lookahead", false);
    CHECK(search(pb, mo, 1, false).stats.solutions == ref.stats.solutions);
    mo = {};
    mo.set("front-vertex-bound", false);
    CHECK(search(pb, mo, 1, false).stats.solutions == ref.stats.solutions);
  }
}

TEST_CASE("search: the split parallel search finds the same meshes for any split, in processes or threads") {
  // Deep splits (thousands of subproblems) and shallow ones partition the
  // tree differently; each must find every mesh exactly once.
  for (auto [name, h, v] : {std::tuple{"block_3x1x1.mesh", 12, 6}, std::tuple{"block_2x1x1.mesh", 8, 12},
                            std::tuple{"pyramid.mesh", 200, 4}}) {
    const std::string instance = name;
    INFO(instance);
    const Problem pb = problem(name, h, v);
    Found ref = search(pb);
    REQUIRE(ref.stats.complete);
    const auto ref_set = canonical_set(ref, pb.nb());
    for (unsigned split : {1u, 8u, 500u}) {
      for (unsigned threads : {2u, 3u}) {
        for (ParallelMode mode : {ParallelMode::Processes, ParallelMode::Split}) {
          CAPTURE(split);
          CAPTURE(threads);
          const bool processes = mode == ParallelMode::Processes;
          CAPTURE(processes);
          SearchOptions so;
          so.threads = threads;
          so.split = split;
          so.parallel = mode;
          Found f = search_with(pb, {}, so);
          CHECK(f.stats.complete);
          CHECK(f.stats.engine == (processes ? "processes" : "threads"));
          CHECK(f.stats.solutions == ref.stats.solutions);
          CHECK(f.meshes.size() == ref.meshes.size());
          CHECK(canonical_set(f, pb.nb()) == ref_set);
          CHECK(f.stats.nodes == ref.stats.nodes);
        }
      }
    }
  }
}

TEST_CASE("search: without symmetry breaking each mesh appears once per labelling") {
  // A mesh with k interior vertices has V!/(V-k)! labellings among V labels.
  for (auto [name, h, v] : {std::tuple{"block_3x1x1.mesh", 8, 4}, std::tuple{"block_2x1x1.mesh", 8, 6},
                            std::tuple{"block_2x1x1.mesh", 6, 4}}) {
    const std::string instance = name;
    INFO(instance);
    const Problem pb = problem(name, h, v);
    Found ref = search(pb);
    REQUIRE(ref.stats.complete);
    std::uint64_t expected = 0;
    REQUIRE(pb.interior_bound() == v);
    for (int k : ref.interior) {
      std::uint64_t l = 1;
      for (int i = 0; i < k; ++i) l *= static_cast<std::uint64_t>(v - i);
      expected += l;
    }
    ModelOptions mo;
    mo.precedence = Precedence::None;
    Found all = search(pb, mo, 2);
    CHECK(all.stats.complete);
    CHECK(all.stats.solutions == expected);
    CHECK(canonical_set(all, pb.nb()) == canonical_set(ref, pb.nb()));
  }
}

TEST_CASE("search: every front heuristic finds the same meshes") {
  for (auto [name, h, v] : {std::tuple{"block_3x1x1.mesh", 6, 5}, std::tuple{"block_2x1x1.mesh", 8, 8},
                            std::tuple{"cube.mesh", 7, 8}, std::tuple{"block_3x1x1.mesh", 12, 4}}) {
    const std::string instance = name;
    INFO(instance);
    if (sanitized && h == 12) continue;
    const Problem pb = problem(name, h, v);
    std::set<Canon> ref;
    bool first = true;
    for (auto* heur : branch::front_heuristics()) {
      CAPTURE(heur->name());
      ModelOptions mo;
      mo.front = heur->name();
      Found f = search(pb, mo, 2);
      CHECK(f.stats.complete);
      auto s = canonical_set(f, pb.nb());
      CHECK(s.size() == f.meshes.size());
      if (first) ref = s;
      else CHECK(s == ref);
      first = false;
    }
    CHECK(!ref.empty());
  }
}

TEST_CASE("search: a boundary with an odd number of quads has no mesh, at once") {
  // The cube with one face (a b c d) split into (a b c x) and (a x c d)
  // around a new vertex x of degree 2: a closed 2-manifold with 7 quads.
  MeshData s = read_mesh(data("cube.mesh"));
  const Quad q = s.quads[0];
  Vec3 centre{};
  for (int v : q) {
    centre.x += s.points[v].x / 4;
    centre.y += s.points[v].y / 4;
    centre.z += s.points[v].z / 4;
  }
  s.points.push_back(centre);
  const int x = static_cast<int>(s.points.size()) - 1;
  s.quads[0] = {q[0], q[1], q[2], x};
  s.quads.push_back({q[0], x, q[2], q[3]});
  QuadMesh m = QuadMesh::from_data(s);
  REQUIRE(m.num_quads() == 7);
  const Problem pb(m, Limits{50, 10});
  REQUIRE_FALSE(pb.obstructions().empty());
  Found f = search(pb);
  CHECK(f.stats.complete);
  CHECK(f.stats.solutions == 0);
  CHECK(f.stats.nodes <= 1);
}

TEST_CASE("search: a solution limit with several threads stops at the limit") {
  // With a limit the split search keeps subproblem spaces in memory and
  // counts solutions as they come (whole-subproblem reports would overshoot).
  const Problem pb = problem("block_3x1x1.mesh", 12, 6);  // 100 meshes, 96 pinched
  ModelOptions mo;
  mo.set("manifold", false);
  for (auto mode : {ParallelMode::Processes, ParallelMode::Split}) {
    SearchOptions so;
    so.threads = 2;
    so.parallel = mode;
    so.limit = 7;
    const Found f = search_with(pb, mo, so);
    CHECK(f.stats.solutions == 7);
    CHECK(f.meshes.size() == 7);
    CHECK_FALSE(f.stats.complete);
    CHECK(f.stats.engine == "threads");
  }
}

TEST_CASE("search: the label universe nb + min(V, 4 (H - 1)) loses no mesh") {
  // Problem::label_bound_proof: a mesh of h hexahedra has at most 4 (h - 1)
  // interior vertices. The plain universe nb + V must find the same meshes.
  for (auto [name, h, v] : {std::tuple{"cube.mesh", 3, 12}, std::tuple{"block_2x1x1.mesh", 4, 20},
                            std::tuple{"block_3x1x1.mesh", 5, 30}, std::tuple{"block_2x2x1.mesh", 6, 25},
                            std::tuple{"pyramid.mesh", 6, 40}}) {
    const std::string instance = name;
    INFO(instance);
    const Problem tight(boundary(name), Limits{h, v});
    const Problem plain(boundary(name), Limits{h, v}, false);
    CHECK(tight.interior_bound() == std::min(v, 4 * (tight.slots() - 1)));
    CHECK(plain.interior_bound() == v);
    CHECK(tight.labels() < plain.labels());
    const Found a = search(tight), b = search(plain);
    CHECK(a.stats.complete);
    CHECK(b.stats.complete);
    CHECK(canonical_set(a, tight.nb()) == canonical_set(b, plain.nb()));
    CHECK(a.stats.nodes <= b.stats.nodes);
  }
}

TEST_CASE("search: a mesh is a solved space that Gecode's own engine returns, one node and no failure") {
  // Gecode's DFS on the model alone (no driver, no sink): every mesh comes
  // out of next() as a solved space, and the statistics count it as a
  // node, not a failure, so the driver's figures are the engine's.
  const Problem pb(boundary("block_2x2x1.mesh"), Limits{12, 4});
  Gecode::Search::Options o;
  o.clone = false;  // the engine takes the root
  Gecode::DFS<HexSpace> engine(new HexSpace(pb, ModelOptions{}), o);
  std::set<Canon> found;
  std::uint64_t solutions = 0;
  while (HexSpace* s = engine.next()) {
    CHECK(s->status() == Gecode::SS_SOLVED);
    CHECK(s->mesh().front().size() == 0);
    found.insert(canonical(s->mesh().hexes(), pb.nb()));
    ++solutions;
    delete s;
  }
  const Found f = search(pb);
  CHECK(solutions == f.stats.solutions);
  CHECK(found == canonical_set(f, pb.nb()));
  CHECK(engine.statistics().node == f.stats.nodes);
  CHECK(engine.statistics().fail == f.stats.failures);
  CHECK(solutions == 5);
}

TEST_CASE("search: the brancher's choice() changes nothing, its commit() does") {
  // Down the first branch of the tree: at every node, describing the choice
  // leaves the partial mesh as it was; the state changes only by commit and
  // propagation (the fold).
  const Problem pb(boundary("block_3x1x1.mesh"), Limits{8, 4});
  std::unique_ptr<HexSpace> s(new HexSpace(pb, ModelOptions{}));
  int steps = 0;
  while (s->status() == Gecode::SS_BRANCH && steps < 200) {
    const PartialMesh& m = s->mesh();
    const int hexes = m.num_hexes(), front = m.front().size(), used = m.labels_used();
    const std::vector<Hex> before = m.hexes();
    std::unique_ptr<const Gecode::Choice> ch(s->choice());
    CHECK(m.num_hexes() == hexes);
    CHECK(m.front().size() == front);
    CHECK(m.labels_used() == used);
    CHECK(m.hexes() == before);
    s->commit(*ch, 0);
    ++steps;
  }
  CHECK(steps > 8);  // several hexahedra were glued and folded on the way
}
