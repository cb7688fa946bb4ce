// hexcp tests: the worked examples of docs/extending.md.
#include <doctest/doctest.h>

#include "search_util.hpp"

using namespace hexcp;
using namespace hexcp::test;

namespace {

bool has_edge(const std::vector<Hex>& hexes, int a, int b) {
  for (auto& e : hex_edges(hexes))
    if ((e[0] == a && e[1] == b) || (e[0] == b && e[1] == a)) return true;
  return false;
}

}  // namespace

TEST_CASE("extending: ForbiddenEdges removes exactly the meshes with a forbidden edge") {
  for (auto [name, h, v, a, b] : {std::tuple{"block_3x1x1.mesh", 12, 6, 0, 6},
                                  std::tuple{"block_3x1x1.mesh", 12, 6, 0, 10},
                                  std::tuple{"block_3x1x1.mesh", 12, 6, 1, 11},
                                  std::tuple{"block_3x1x1.mesh", 12, 6, 7, 13}}) {
    const std::string instance = std::string(name) + " forbid " + std::to_string(a + 1) + "," +
                                 std::to_string(b + 1);
    INFO(instance);
    const Problem pb(boundary(name), Limits{h, v});
    ModelOptions mo;
    mo.set("manifold", false);  // the pinched meshes too: enough of them for each forbidden edge to bite
    const Found all = search(pb, mo);
    REQUIRE(all.stats.complete);
    std::set<Canon> expected;
    for (const auto& m : all.meshes)
      if (!has_edge(m, a, b)) expected.insert(canonical(m, pb.nb()));
    mo.forbidden_edges = {{a, b}};
    const Found some = search(pb, mo, 2);
    CHECK(some.stats.complete);
    CHECK(some.stats.rules.has("forbidden-edges"));
    CHECK(canonical_set(some, pb.nb()) == expected);
    CHECK(some.meshes.size() == expected.size());
    CHECK(expected.size() < all.meshes.size());  // the constraint bites on these instances
  }
}

TEST_CASE("extending: a forbidden boundary edge makes the problem infeasible at once") {
  const Problem pb(boundary("cube.mesh"), Limits{1, 0});
  const auto& e = pb.boundary().edges().front();
  ModelOptions mo;
  mo.forbidden_edges = {{e[0], e[1]}};
  const Found f = search(pb, mo);
  CHECK(f.stats.complete);
  CHECK(f.stats.solutions == 0);
}

TEST_CASE("extending: the fewest-newest heuristic is registered and finds the same meshes") {
  REQUIRE(branch::find_front_heuristic("fewest-newest") != nullptr);
  const Problem pb(boundary("block_3x1x1.mesh"), Limits{12, 6});
  const Found ref = search(pb);
  ModelOptions mo;
  mo.front = "fewest-newest";
  const Found f = search(pb, mo);
  CHECK(f.stats.rules.front == "fewest-newest");
  CHECK(canonical_set(f, pb.nb()) == canonical_set(ref, pb.nb()));
}
