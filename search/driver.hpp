// hexcp — search: runs the model with Gecode's (parallel) DFS.
//
// Solutions are handed to a thread-safe collector from inside the search
// (the front brancher's solution choice), counted in 64 bits, and passed to
// a callback under a lock. A Stop object ends the search on an interrupt
// (SIGINT/SIGTERM), a solution limit or a time limit; the result says
// whether the search was complete.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "model/hex_space.hpp"

namespace hexcp {

/// How several threads share the tree.
enum class ParallelMode {
  /// Expand the tree breadth-first into at least split * threads
  /// subproblems, then solve each with a sequential DFS on a pool of
  /// threads (thesis 4.1.3). The default.
  Split,
  /// Gecode's parallel DFS with work stealing. In our measurements it
  /// sometimes loses solutions on this model (about 1 run in 25 with 8
  /// threads, 1 in 300 with 2, block_3x1x1 H<=12 V<=6), most likely through
  /// a race in Gecode 6.2's termination detection (a thief is counted busy
  /// only after it has released the victim's lock; see docs/model.md).
  /// Kept to reproduce that, not for proofs.
  GecodeStealing,
};

struct SearchOptions {
  unsigned threads = 1;          ///< 0 = all cores
  ParallelMode parallel = ParallelMode::Split;
  unsigned split = 64;           ///< Split: subproblems per thread (at least)
  std::uint64_t limit = 0;       ///< stop after this many solutions (0 = all)
  double time_limit_s = 0;       ///< 0 = none
  unsigned copy_distance = 8;    ///< Gecode's c_d
  unsigned adaptive_distance = 2;///< Gecode's a_d
  /// Progress every this many seconds (0 = never), to the progress callback.
  double progress_every_s = 0;
  const std::atomic<bool>* interrupt = nullptr;  ///< set by a signal handler
};

struct SearchStats {
  std::uint64_t solutions = 0;
  bool complete = false;   ///< the whole tree was explored
  bool interrupted = false;
  std::uint64_t nodes = 0;
  std::uint64_t failures = 0;  ///< failed nodes, not counting solution leaves
  std::uint64_t max_depth = 0;
  std::uint64_t propagations = 0;
  double time_s = 0;
  unsigned threads = 1;
  int min_hexes_found = -1;             ///< -1: no solution
  int min_interior_vertices_found = -1;
  int slots = 0;                        ///< hexahedron slots of the model
  RuleSet rules;
};

struct Progress {
  std::uint64_t nodes, failures, solutions;
  double time_s;
};

/// Called for every solution, under the collector's lock (so it may write
/// files); `index` counts from 1. Return false to stop the search.
using SolutionCallback = std::function<bool(std::uint64_t index, const std::vector<Hex>& hexes,
                                            int interior)>;
using ProgressCallback = std::function<void(const Progress&)>;

SearchStats run_search(const Problem& pb, const ModelOptions& model, const SearchOptions& opt,
                       const SolutionCallback& on_solution = {},
                       const ProgressCallback& on_progress = {});

}  // namespace hexcp
