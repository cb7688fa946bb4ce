// hexcp tests: --parallel gecode, Gecode's work-stealing DFS built with its
// termination race fixed (search/gecode_par/), finds every mesh, run after
// run, at 8 threads. (Gecode's stock engine loses meshes in some runs; the
// plain-Gecode reproducer bench/gecode_par_race.cpp shows it, and ctest runs
// it on the fixed engine as gecode_par.fixed_exact.)
#include <doctest/doctest.h>

#include "search_util.hpp"

using namespace hexcp;
using namespace hexcp::test;

TEST_CASE("gecode_par: the fixed work-stealing engine finds every mesh at 8 threads, run after run") {
  const Problem pb(boundary("block_3x1x1.mesh"), Limits{12, 6});  // 100 meshes, 96 of them pinched
  ModelOptions mo;
  mo.set("manifold", false);
  const Found ref = search(pb, mo);
  REQUIRE(ref.stats.complete);
  REQUIRE(ref.stats.solutions == 100);
  const int runs = sanitized ? 4 : 25;
  for (int run = 0; run < runs; ++run) {
    CAPTURE(run);
    SearchOptions so;
    so.threads = 8;
    so.parallel = ParallelMode::GecodeStealing;
    const Found f = search_with(pb, mo, so);
    CHECK(f.stats.engine == "gecode");
    CHECK(f.stats.complete);
    CHECK(f.stats.solutions == ref.stats.solutions);
    CHECK(raw_meshes(f) == raw_meshes(ref));
  }
}
