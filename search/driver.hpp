// hexcp — search: runs the model: Gecode's DFS (one thread), the split
// parallel search (several threads), the decomposed search with a journal
// (resumable) and its MPI version.
//
// Every engine returns solved spaces (meshes); each is handed to a
// thread-safe collector (search/solution_sink.hpp), counted in 64 bits, and
// passed to a callback under a lock. A Stop object ends the search on an interrupt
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
  /// subproblems (thesis 4.1.3), then solve each with a sequential DFS in
  /// one of `threads` forked worker processes (search/process_pool.hpp:
  /// two threads of one process contend on Gecode's global memory locks).
  /// The default; with a solution limit the in-memory threads below are used.
  Processes,
  /// The same split, solved on a pool of threads in this process, each
  /// replaying subproblems from a root of its own; with a solution limit,
  /// from subproblem spaces kept in memory (which share one root's data).
  Split,
  /// Gecode's parallel DFS with work stealing, built from Gecode 6.2's own
  /// headers with its termination race fixed (search/gecode_par/: Gecode's
  /// stock engine counts a thief busy only after releasing the victim's
  /// lock, and can then end a search early and call it complete; see
  /// docs/gecode-par-dfs-race.md). Sound; no subproblems, no journal.
  GecodeStealing,
};

struct SearchOptions {
  unsigned threads = 1;          ///< 0 = all cores
  ParallelMode parallel = ParallelMode::Processes;
  unsigned split = 64;           ///< Split: subproblems per thread (at least)
  /// Split: at least this many subproblems in all, whatever the threads (0:
  /// split per thread). A work directory's job fixes it, so that its plan
  /// does not depend on the threads of the run that makes it.
  std::uint64_t subproblems = 0;
  std::uint64_t limit = 0;       ///< stop after this many solutions (0 = all)
  double time_limit_s = 0;       ///< 0 = none
  unsigned copy_distance = 2;    ///< Gecode's c_d (2: measured best, docs/benchmarks/exhaustive-search.md)
  unsigned adaptive_distance = 2;///< Gecode's a_d
  /// Progress every this many seconds (0 = never), to the progress callback.
  double progress_every_s = 0;
  const std::atomic<bool>* interrupt = nullptr;  ///< set by a signal handler
  /// The decomposed search with a journal (thesis 4.1.3; search/journal.hpp):
  /// the tree is split into at least split * threads subproblems (split *
  /// workers under MPI), each solved by a sequential DFS and recorded when
  /// finished. A search given a directory that already holds a plan resumes
  /// it: finished subproblems are not redone. Empty: no journal.
  std::string work_dir;
  /// The job's fingerprint, stored in the plan and checked on resuming.
  std::string fingerprint;
  /// The decomposed search over MPI: rank 0 is the master (plan, journal,
  /// solutions), the other ranks solve subproblems. Needs a build with MPI.
  bool mpi = false;
};

struct SearchStats {
  /// Meshes (up to interior renaming). With the boundary's symmetry broken:
  /// the sum of the classes' orbit sizes, the count of the search without it.
  std::uint64_t solutions = 0;
  /// With the boundary's symmetry broken (else 0 and empty): the classes,
  /// the meshes the engine reported (representatives, ties included), the
  /// group's order and each class's orbit size (search/classes.hpp).
  std::uint64_t classes = 0, representatives = 0;
  int group_order = 0;
  std::vector<std::uint64_t> class_orbits;
  bool complete = false;   ///< the whole tree was explored
  bool interrupted = false;
  std::uint64_t nodes = 0;
  std::uint64_t failures = 0;  ///< failed nodes (a solution is a node, not a failure)
  std::uint64_t max_depth = 0;
  std::uint64_t propagations = 0;
  double time_s = 0;
  unsigned threads = 1;  ///< threads, worker processes or MPI workers
  /// What ran: "dfs" (one thread), "threads", "processes", "mpi" or "gecode"
  /// (Gecode's work-stealing DFS).
  std::string engine = "dfs";
  int min_hexes_found = -1;             ///< -1: no solution
  int min_interior_vertices_found = -1;
  int slots = 0;                        ///< hexahedron slots of the model
  RuleSet rules;
  // The decomposed search (work_dir or mpi):
  std::uint64_t subproblems = 0;          ///< the plan's size (0: not decomposed)
  std::uint64_t subproblems_done = 0;     ///< finished, in this run and earlier ones
  std::uint64_t subproblems_resumed = 0;  ///< finished by earlier runs
  bool plan_resumed = false;              ///< the plan was read, not made
  std::vector<std::string> warnings;      ///< e.g. damaged journal records dropped
  unsigned ranks = 0;                     ///< MPI: the number of processes
  /// Partial-mesh states copied by clones in this process, and their mean
  /// size in bytes (counted for the one-thread engine only: 0 otherwise).
  std::uint64_t state_copies = 0;
  double state_bytes_per_copy = 0;
  bool mpi_worker = false;                ///< MPI: this process was a worker; report nothing
};

struct Progress {
  std::uint64_t nodes = 0, failures = 0, solutions = 0;
  double time_s = 0;
  std::uint64_t subproblems_done = 0, subproblems = 0;  ///< decomposed search (else 0)
  double eta_s = -1;  ///< decomposed search: estimated time left (-1: unknown)
  std::uint64_t nodes_resumed = 0;  ///< decomposed search: nodes recorded by earlier runs
};

/// Called for every solution, under the collector's lock (so it may write
/// files); `index` counts from 1. Return false to stop the search.
using SolutionCallback = std::function<bool(std::uint64_t index, const std::vector<Hex>& hexes,
                                            int interior)>;
using ProgressCallback = std::function<void(const Progress&)>;

/// The most threads a search takes: 64 per core (more would only cost
/// memory and switching; the system's own limit is not much higher).
unsigned max_threads();

/// The threads a search runs on: `opt.threads`, or every core for 0.
unsigned resolved_threads(const SearchOptions& opt);

/// How many subproblems a split aims at for `workers` workers (it makes
/// fewer when the tree is smaller): opt.subproblems if set, else opt.split
/// per worker.
std::size_t split_target(const SearchOptions& opt, unsigned workers);

/// The longest time option (time limit, progress period): 1e9 s, 31 years.
inline constexpr double max_seconds = 1e9;

/// Runs the search; throws std::invalid_argument if the options are out of
/// range (more than max_threads() threads, a time that is not a finite
/// number of seconds up to max_seconds), InputError if a work directory is
/// in use by another run or its journal does not belong to its plan, and
/// std::runtime_error if a work directory's files cannot be used (the
/// message names the file), or MPI is asked for in a build without it. A
/// search never starts more threads or worker processes than it has
/// subproblems.
SearchStats run_search(const Problem& pb, const ModelOptions& model, const SearchOptions& opt,
                       const SolutionCallback& on_solution = {},
                       const ProgressCallback& on_progress = {});

/// Whether this build has the MPI engine (SearchOptions::mpi).
bool mpi_available();

}  // namespace hexcp
