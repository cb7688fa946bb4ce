// hexcp — search: the decomposed search with a journal (internal; thesis
// 4.1.3). A DecomposedJob owns the root space, the plan and the journal;
// the thread engine (decomposed.cpp) and the MPI engine (mpi_search.cpp)
// drive it. Every subproblem is solved by a sequential DFS from its replayed
// path; its result is recorded (journal first, then the solutions are
// handed to the callback, numbered in journal order), so a resumed run
// numbers them as an uninterrupted one would have and counts each once.
#pragma once

#include <memory>
#include <mutex>

#include "search/decompose.hpp"
#include "search/engine_parts.hpp"
#include "search/journal.hpp"
#include "search/work_dir.hpp"

namespace hexcp::detail {

/// The model's sink in a decomposed search: collects the solutions of the
/// subproblem being solved on this thread (or of the expansion).
class SubproblemSink : public SolutionSink {
 public:
  using SolutionSink::found;
  void found(const std::vector<Hex>& hexes, int interior) override;
  /// Where this thread's solutions go, until reset.
  static void collect_into(std::vector<Solution>* target);
};

class DecomposedJob {
 public:
  DecomposedJob(const Problem& pb, const ModelOptions& model, const SearchOptions& opt,
                const SolutionCallback& on_solution);
  ~DecomposedJob();

  /// Locks the work directory (search/work_dir.hpp) and removes the
  /// temporary files a killed run left there (each in the warnings); reads
  /// the plan, or makes it (split_target(workers) subproblems) and writes
  /// it; opens the journal and hands the recorded solutions to the
  /// callback. False if the expansion was stopped (nothing is written).
  /// Throws InputError if the directory is in use or the journal is not
  /// the plan's (a journal without a plan included).
  bool prepare(unsigned workers, DriverStop& stop);

  /// The subproblems not yet finished.
  std::vector<std::uint64_t> pending() const;
  const Path& path(std::uint64_t id) const { return plan_.subproblems[id]; }
  std::uint64_t size() const { return plan_.subproblems.size(); }

  /// A root space of its own for a worker thread (status() done). Spaces
  /// cloned from one root share Gecode's per-search data (the propagators'
  /// failure counts, which every failure writes, and the heap-chunk cache),
  /// so threads replaying from one root slow each other down; a root per
  /// thread keeps them apart, as separate processes are.
  std::unique_ptr<Gecode::Space> make_root() const;
  /// The job's own root (one worker per process, as under MPI).
  Gecode::Space& root() { return *root_; }

  /// Solves subproblem `id` (from `path`, replayed on a clone of `root`)
  /// with a sequential DFS on this thread; false if it was stopped (the
  /// result is then incomplete).
  bool solve(std::uint64_t id, const Path& path, Gecode::Space& root, DriverStop& stop,
             SubproblemResult* r);

  /// Records a finished subproblem: journal, then the callback. Thread-safe.
  /// False if the callback asked to stop.
  bool record(const SubproblemResult& r);
  /// Records a result line from a worker (process or MPI rank). False if
  /// the search should stop: the callback asked to, or the line is damaged
  /// or the journal cannot take it (then *error says why, if still empty).
  /// `from` names the sender in the message.
  bool record_line(const std::string& line, const std::string& from, std::string* error);

  /// A progress report: the totals recorded so far, the nodes of `live`
  /// engines (this process's threads), and the time left estimated from the
  /// subproblems this run has finished since prepare().
  Progress progress(Clock::time_point start, const DriverStop& live) const;

  /// Totals so far (plan + every record).
  SearchStats totals() const;
  std::uint64_t done() const;
  const std::vector<std::string>& warnings() const { return warnings_; }
  bool plan_read() const { return plan_read_; }
  const std::atomic<bool>& halt() const { return halt_; }
  /// Stops the search (an error elsewhere).
  void halt_now() { halt_.store(true); }

 private:
  /// Expands the root into the plan (not written); false if stopped.
  bool make_plan(unsigned workers, DriverStop& stop);
  void deliver(const Solution& s);
  /// Adds a finished subproblem to the totals and hands on its solutions
  /// (m_ held).
  void add(const SubproblemResult& r);

  const Problem& pb_;
  const ModelOptions& model_;
  const SearchOptions& opt_;
  const SolutionCallback& cb_;
  mutable SubproblemSink sink_;  // stateless: shared by every root
  std::unique_ptr<Gecode::Space> root_;
  std::shared_ptr<WorkDirLock> lock_;  ///< held while the job writes its work directory
  Plan plan_;
  bool plan_read_ = false;
  std::unique_ptr<Journal> journal_;
  mutable std::mutex m_;  ///< the journal, the counts and the callback
  std::uint64_t done_ = 0, resumed_ = 0, solutions_ = 0;
  std::uint64_t nodes_resumed_ = 0;  ///< what earlier runs explored (plan and records)
  Clock::time_point work_start_ = Clock::now();  ///< when prepare() ended
  std::uint64_t nodes_ = 0, failures_ = 0, propagations_ = 0;
  unsigned long depth_ = 0;
  int min_hexes_ = -1, min_interior_ = -1;
  std::vector<std::string> warnings_;
  std::atomic<bool> halt_{false};
};

/// The thread engine: `opt.threads` threads take the pending subproblems.
SearchStats run_decomposed(const Problem& pb, const ModelOptions& model, const SearchOptions& opt,
                           const SolutionCallback& on_solution, const ProgressCallback& on_progress);

/// The MPI engine (mpi_search.cpp, or mpi_none.cpp in a build without MPI,
/// which throws).
SearchStats run_decomposed_mpi(const Problem& pb, const ModelOptions& model,
                               const SearchOptions& opt, const SolutionCallback& on_solution,
                               const ProgressCallback& on_progress);

/// Gecode's options for one sequential subproblem engine.
Gecode::Search::Options subproblem_options(const SearchOptions& opt, DriverStop& stop);

}  // namespace hexcp::detail
