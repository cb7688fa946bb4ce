// hexcp — search: worker processes for the decomposed search (internal).
//
// Why processes: two search threads in one process spend about a third more
// CPU time per node than two processes doing the same work (measured:
// docs/benchmarks/parallel.md). Gecode keeps
// process-wide locks on its memory paths (every heap chunk a space takes or
// gives back goes through one global mutex, and so do the Regions some of
// its propagators use), which threads contend for and processes do not.
//
// A ProcessPool forks its workers when it is made, so it must be made while
// the process has a single thread (before any reporter thread starts). Each
// worker builds its own root and reads subproblem lines (journal.hpp) from a
// pipe; it answers each with the record line, or "aborted ID" when a signal
// or the time limit stopped it. The parent records the results (journal,
// solutions) in the order they arrive. A worker dies with its parent
// (PR_SET_PDEATHSIG), so kill -9 of hexcp leaves nothing running.
#pragma once

#include <sys/types.h>

#include <string>
#include <vector>

#include "search/decomposed.hpp"

namespace hexcp::detail {

class ProcessPool {
 public:
  /// Forks `workers` worker processes.
  ProcessPool(DecomposedJob& job, DriverStop& stop, const SearchOptions& opt, unsigned workers);
  ~ProcessPool();
  ProcessPool(const ProcessPool&) = delete;
  ProcessPool& operator=(const ProcessPool&) = delete;

  /// Hands out `todo` and records the results until all are done or the
  /// search is stopped. Throws std::runtime_error if a worker fails.
  void run(const std::vector<std::uint64_t>& todo);

 private:
  struct Worker {
    pid_t pid = -1;
    int to = -1, from = -1;  ///< the parent's ends of the pipes
    bool busy = false;
    std::string buf;
  };
  void finish();
  /// Gives the worker its next subproblem, or closes its input.
  void hand_out(Worker& w);
  /// Records the first error and stops handing out work.
  void fail(const std::string& why);
  /// Stops the workers' subproblems in progress and closes the idle ones.
  void stop_workers();
  /// Waits up to 0.1 s for the workers' output and takes it; false when
  /// every worker has ended.
  bool poll_workers();
  /// Takes what the worker wrote: results, aborts, errors, or its end.
  void read_worker(Worker& w);

  DecomposedJob& job_;
  DriverStop& stop_;
  const SearchOptions& opt_;
  std::vector<Worker> w_;
  // The state of run():
  const std::vector<std::uint64_t>* todo_ = nullptr;
  std::size_t next_ = 0;
  bool stopping_ = false, signalled_ = false;
  std::string error_;
};

}  // namespace hexcp::detail
