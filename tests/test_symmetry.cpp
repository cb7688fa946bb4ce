// hexcp tests: the boundary's symmetry broken in the exhaustive search, by
// the lex-leader rule (propagators/boundary_lex_leader.hpp) and by dominance
// against explored siblings (symmetry/sibling_dominance.hpp), with the
// class filter (search/classes.hpp): every class of meshes is found once,
// the orbit sizes add up to the plain count, whatever the heuristic or the
// engine.
#include <doctest/doctest.h>

#include <set>

#include "branchers/front_heuristic.hpp"
#include "branchers/vertex_order.hpp"
#include "mesh/hex_mesh.hpp"
#include "oracle.hpp"
#include "search_util.hpp"
#include "symmetry/automorphisms.hpp"

using namespace hexcp;
using namespace hexcp::test;

namespace {

struct Instance {
  const char* name;
  int h, v;
  bool manifold;
};

const Instance instances[] = {{"cube.mesh", 7, 8, false},        {"block_2x1x1.mesh", 8, 6, false},
                              {"block_3x1x1.mesh", 12, 6, false}, {"block_3x1x1.mesh", 12, 6, true},
                              {"block_2x2x1.mesh", 8, 4, false},  {"block_2x2x1.mesh", 9, 4, true},
                              {"pyramid.mesh", 200, 5, true},     {"spindle.mesh", 200, 12, true}};

/// The class of a mesh by the oracle's canonical form (independent of
/// symmetry/mesh_class): the smallest over the boundary's automorphisms.
oracle::MeshKey class_key(const std::vector<Hex>& hexes, const std::vector<sym::SurfaceMap>& group, int nb) {
  oracle::MeshKey best;
  bool first = true;
  for (const auto& g : group) {
    std::vector<Hex> image = hexes;
    for (Hex& h : image) {
      for (int& x : h)
        if (x < nb) x = g.image[x];
      // A mirror image is written reversed (the oracle's form keeps orientation).
      if (!g.preserves_orientation) h = {h[0], h[3], h[2], h[1], h[4], h[7], h[6], h[5]};
    }
    const oracle::MeshKey k = oracle::canonical(image, nb);
    if (first || k < best) best = k;
    first = false;
  }
  return best;
}

ModelOptions options(bool manifold, Symmetry s) {
  ModelOptions mo;
  mo.set("manifold", manifold);
  mo.symmetry = s;
  return mo;
}

std::set<oracle::MeshKey> classes_of(const Found& f, const std::vector<sym::SurfaceMap>& group, int nb) {
  std::set<oracle::MeshKey> s;
  for (const auto& m : f.meshes) s.insert(class_key(m, group, nb));
  return s;
}

}  // namespace

const Symmetry methods[] = {Symmetry::Boundary, Symmetry::LexLeader};

TEST_CASE("symmetry: every class once, and the orbit sizes add up to the plain count") {
  for (const Symmetry method : methods) {
    CAPTURE(static_cast<int>(method));
    int with_classes = 0;
    for (const Instance& x : instances) {
      CAPTURE(x.name);
      CAPTURE(x.h);
      CAPTURE(x.v);
      const Problem pb(boundary(x.name), Limits{x.h, x.v});
      const auto group = sym::automorphisms(pb.boundary());
      const Found plain = search(pb, options(x.manifold, Symmetry::None));
      const Found broken = search(pb, options(x.manifold, method));
      REQUIRE(broken.stats.complete);
      CHECK(broken.stats.rules.has("boundary-lex-leader") == (method == Symmetry::LexLeader));
      CHECK(broken.stats.rules.has("sibling-dominance") == (method == Symmetry::Boundary));
      CHECK(broken.stats.group_order == static_cast<int>(group.size()));
      CHECK(broken.stats.solutions == plain.stats.solutions);
      CHECK(broken.stats.classes == broken.meshes.size());
      CHECK(broken.stats.class_orbits.size() == broken.meshes.size());
      CHECK(broken.stats.nodes <= plain.stats.nodes);
      const auto found = classes_of(broken, group, pb.nb());
      CHECK(found.size() == broken.meshes.size());  // no two representatives of one class
      CHECK(found == classes_of(plain, group, pb.nb()));  // and none lost
      // Each class's orbit: the plain meshes of that class.
      std::map<oracle::MeshKey, std::uint64_t> per_class;
      for (const auto& m : plain.meshes) ++per_class[class_key(m, group, pb.nb())];
      for (std::size_t i = 0; i < broken.meshes.size(); ++i)
        CHECK(per_class[class_key(broken.meshes[i], group, pb.nb())] == broken.stats.class_orbits[i]);
      for (std::size_t i = 0; i < broken.meshes.size(); ++i)
        CHECK(check_hex_mesh(pb.boundary(), broken.meshes[i], pb.nb() + broken.interior[i]).valid);
      with_classes += broken.stats.classes > 1;
    }
    CHECK(with_classes >= 4);
  }
}

TEST_CASE("symmetry: the same classes for every method, front heuristic, thread count and engine") {
  const Problem pb(boundary("block_3x1x1.mesh"), Limits{12, 6});
  const auto group = sym::automorphisms(pb.boundary());
  const auto want = classes_of(search(pb, options(false, Symmetry::None)), group, pb.nb());
  REQUIRE(want.size() == 11);
  // Every class once, and the 100 meshes counted through the orbits.
  auto same_classes = [&](const Found& f) {
    CHECK(f.stats.classes == want.size());
    CHECK(f.stats.solutions == 100);
    CHECK(classes_of(f, group, pb.nb()) == want);
  };
  for (const Symmetry method : methods) {
    CAPTURE(static_cast<int>(method));
    const ModelOptions mo = options(false, method);
    for (auto p : {Precedence::Builtin, Precedence::Propagator, Precedence::None}) {
      CAPTURE(static_cast<int>(p));
      ModelOptions q = mo;
      q.precedence = p;
      // The lex-leader needs a precedence; dominance is unsound with a
      // precedence propagator (see resolve_rules), so it is switched off.
      const bool on = method == Symmetry::LexLeader ? p != Precedence::None : p != Precedence::Propagator;
      if (!on && p == Precedence::None) {
        // Neither symmetry nor precedence: every labelling of every mesh
        // (2 million nodes here), so a smaller level: 4 meshes, 50 labellings.
        const Problem small(boundary("block_3x1x1.mesh"), Limits{12, 4});
        const Found f = search(small, q);
        CHECK(!f.stats.rules.breaks_symmetry());
        CHECK(f.stats.solutions == 50);
        CHECK(classes_of(f, group, small.nb()) ==
              classes_of(search(small, options(false, Symmetry::None)), group, small.nb()));
        continue;
      }
      const Found f = search(pb, q);
      CHECK(f.stats.rules.breaks_symmetry() == on);
      CHECK(f.stats.solutions == 100);
      CHECK(classes_of(f, group, pb.nb()) == want);
    }
    // Fresh labels come last in increasing order and first in decreasing:
    // dominance's renaming is then tried on siblings with fresh labels (one
    // to one onto interior labels: breaking that loses classes here).
    for (auto* order : branch::value_orders()) {
      CAPTURE(order->name());
      ModelOptions o = mo;
      o.value_order = order->name();
      same_classes(search(pb, o));
    }
    for (auto* order : branch::vertex_orders()) {
      CAPTURE(order->name());
      ModelOptions o = mo;
      o.vertex_order = order->name();
      same_classes(search(pb, o));
    }
    for (auto* heur : branch::front_heuristics()) {
      CAPTURE(heur->name());
      ModelOptions o = mo;
      o.front = heur->name();
      same_classes(search(pb, o));
    }
    for (auto mode : {ParallelMode::Processes, ParallelMode::Split, ParallelMode::GecodeStealing}) {
      CAPTURE(static_cast<int>(mode));
      SearchOptions so;
      so.threads = 2;
      so.parallel = mode;
      same_classes(search_with(pb, mo, so));
    }
  }
}

TEST_CASE("symmetry: dominance tested through the newest hexahedron prunes exactly what the full test prunes") {
  // Sequentially every parent was tested, so the restriction is exact
  // (symmetry/sibling_dominance.hpp): the same nodes, not only the same
  // classes. Spindle H <= 13: a tree without meshes, explored in full.
  std::vector<Instance> all(std::begin(instances), std::end(instances));
  all.push_back({"spindle.mesh", 13, 60, true});
  for (const Instance& x : all) {
    for (auto* order : branch::value_orders()) {
      CAPTURE(x.name);
      CAPTURE(x.h);
      CAPTURE(order->name());
      const Problem pb(boundary(x.name), Limits{x.h, x.v});
      ModelOptions mo = options(x.manifold, Symmetry::Boundary);
      mo.value_order = order->name();
      const Found newest = search(pb, mo);
      mo.dominance_through_newest = false;
      const Found full = search(pb, mo);
      REQUIRE(full.stats.rules.has("sibling-dominance-full-test"));
      CHECK_FALSE(full.stats.rules.has("sibling-dominance"));
      CHECK(newest.stats.rules.has("sibling-dominance"));
      CHECK(newest.stats.nodes == full.stats.nodes);
      CHECK(newest.stats.failures == full.stats.failures);
      CHECK(newest.stats.classes == full.stats.classes);
      CHECK(newest.stats.solutions == full.stats.solutions);
      CHECK(newest.meshes == full.meshes);
    }
  }
}

TEST_CASE("symmetry: dominance prunes more than the lex-leader on the spindle") {
  // H <= 13 has no mesh: both trees are explored in full (measured:
  // docs/benchmarks/exhaustive-search.md).
  const Problem pb(boundary("spindle.mesh"), Limits{13, 60});
  const Found lex = search(pb, options(true, Symmetry::LexLeader));
  const Found dom = search(pb, options(true, Symmetry::Boundary));
  REQUIRE(dom.stats.complete);
  CHECK(dom.stats.solutions == 0);
  CHECK(lex.stats.solutions == 0);
  CHECK(2 * dom.stats.nodes < lex.stats.nodes);
}

TEST_CASE("symmetry: off with forbidden edges, and with the precedences a method cannot use") {
  const Problem pb(boundary("block_3x1x1.mesh"), Limits{12, 6});
  ModelOptions mo = options(true, Symmetry::LexLeader);
  mo.forbidden_edges = {{0, 6}};
  CHECK_FALSE(resolve_rules(pb, mo).has("boundary-lex-leader"));
  mo.forbidden_edges.clear();
  mo.precedence = Precedence::None;
  CHECK_FALSE(resolve_rules(pb, mo).has("boundary-lex-leader"));
  mo.precedence = Precedence::Builtin;
  CHECK(resolve_rules(pb, mo).has("boundary-lex-leader"));
  mo.symmetry = Symmetry::Boundary;
  CHECK(resolve_rules(pb, mo).breaks_symmetry());
  mo.precedence = Precedence::Propagator;
  CHECK_FALSE(resolve_rules(pb, mo).breaks_symmetry());
  mo.precedence = Precedence::Gecode;
  CHECK_FALSE(resolve_rules(pb, mo).breaks_symmetry());
  mo.precedence = Precedence::None;
  CHECK(resolve_rules(pb, mo).breaks_symmetry());
  mo.precedence = Precedence::Builtin;
  mo.forbidden_edges = {{0, 6}};
  CHECK_FALSE(resolve_rules(pb, mo).breaks_symmetry());
}
