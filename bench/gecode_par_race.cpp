// The reproducer of Gecode 6.2's parallel DFS race (docs/gecode-par-dfs-race.md).
//
// A plain Gecode model with no hexcp code in it: 16 Booleans x_i with
// sum (i + 1) x_i = 40, branched on in order, has 498 solutions. It is
// solved many times with T threads by Gecode's stock parallel DFS
// (Gecode::DFS) and by hexcp's fixed copy (hexcp::gecode_par::FixedDFS);
// every run that returns another count while reporting a complete search
// (stopped() false) is printed, and a CSV line per engine sums up.
//
//   gecode_par_race [--engine stock|fixed|both] [--runs N] [--threads T]
//
// Exit status: 1 if the engine judged lost a solution in some run, 0 if not,
// 2 on a usage error. The engine judged is the one asked for; with both, the
// fixed one (the stock engine's losses are then reported only: they are the
// bug). ctest runs `--engine fixed` as the test of the fixed engine
// (gecode_par.fixed_exact); `--engine stock` fails the same check.
//
// Without hexcp (stock engine only), the same file builds as
//   g++ -std=c++17 -O2 -DSTOCK_ONLY gecode_par_race.cpp -lgecodesearch -lgecodeminimodel
//       -lgecodeint -lgecodekernel -lgecodesupport -lpthread
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <gecode/int.hh>
#include <gecode/minimodel.hh>
#include <gecode/search.hh>

#ifndef STOCK_ONLY
#include "search/gecode_par/fixed_dfs.hpp"
#endif

namespace {

constexpr int kVars = 16, kTotal = 40;
constexpr unsigned long long kSolutions = 498;

class WeightedSubset : public Gecode::Space {
 public:
  WeightedSubset() : x_(*this, kVars, 0, 1) {
    Gecode::IntArgs w(kVars);
    for (int i = 0; i < kVars; ++i) w[i] = i + 1;
    Gecode::linear(*this, w, x_, Gecode::IRT_EQ, kTotal);
    Gecode::branch(*this, x_, Gecode::BOOL_VAR_NONE(), Gecode::BOOL_VAL_MIN());
  }
  WeightedSubset(WeightedSubset& s) : Gecode::Space(s) { x_.update(*this, s.x_); }
  Gecode::Space* copy() override { return new WeightedSubset(*this); }

 private:
  Gecode::BoolVarArray x_;
};

struct Run {
  unsigned long long solutions = 0;
  bool stopped = false;
};

template <template <class> class Engine>
Run solve_once(unsigned threads) {
  Gecode::Search::Options o;
  o.threads = threads;
  o.clone = false;  // the engine takes the root
  Engine<WeightedSubset> e(new WeightedSubset, o);
  Run r;
  while (WeightedSubset* s = e.next()) {
    ++r.solutions;
    delete s;
  }
  r.stopped = e.stopped();
  return r;
}

/// Runs `runs` searches; prints every run with a wrong count; returns the
/// number of such runs.
template <template <class> class Engine>
unsigned count_losses(const char* name, unsigned runs, unsigned threads) {
  unsigned lost = 0;
  for (unsigned i = 0; i < runs; ++i) {
    const Run r = solve_once<Engine>(threads);
    if (r.solutions != kSolutions) {
      ++lost;
      std::printf("%s engine, run %u: %llu solutions of %llu, stopped() %s\n", name, i + 1,
                  r.solutions, kSolutions, r.stopped ? "true" : "false (reported complete)");
    }
  }
  std::printf("engine,threads,runs,runs_with_lost_solutions\n%s,%u,%u,%u\n", name, threads, runs,
              lost);
  std::fflush(stdout);
  return lost;
}

template <class T>
using StockDFS = Gecode::DFS<T>;

bool parse_unsigned(const char* s, unsigned lo, unsigned hi, unsigned* out) {
  char* end = nullptr;
  const long long v = std::strtoll(s, &end, 10);
  if (end == s || *end || v < lo || v > hi) return false;
  *out = static_cast<unsigned>(v);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string engine = "both";
  unsigned runs = 500, threads = 8;
  bool usage_error = false;
  for (int i = 1; i < argc; ++i) {
    const bool has_value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--engine") && has_value) {
      engine = argv[++i];
    } else if (!std::strcmp(argv[i], "--runs") && has_value) {
      usage_error |= !parse_unsigned(argv[++i], 1, 1000000, &runs);
    } else if (!std::strcmp(argv[i], "--threads") && has_value) {
      usage_error |= !parse_unsigned(argv[++i], 2, 256, &threads);
    } else {
      usage_error = true;
    }
  }
#ifdef STOCK_ONLY
  const bool fixed_known = false;
#else
  const bool fixed_known = true;
#endif
  if (usage_error ||
      (engine != "stock" && engine != "both" && (engine != "fixed" || !fixed_known))) {
    std::fprintf(stderr, "usage: gecode_par_race [--engine stock|fixed|both] [--runs N] "
                         "[--threads T (2..256)]\n");
    return 2;
  }
  std::printf("%d Booleans, sum (i+1) x_i = %d: %llu solutions; %u runs with %u threads\n", kVars,
              kTotal, kSolutions, runs, threads);
  unsigned judged = 0;
  if (engine != "fixed") judged = count_losses<StockDFS>("stock", runs, threads);
#ifndef STOCK_ONLY
  if (engine != "stock") judged = count_losses<hexcp::gecode_par::FixedDFS>("fixed", runs, threads);
#endif
  return judged == 0 ? 0 : 1;
}
