// hexcp — search: the decomposed search over MPI (Boost.MPI).
//
// Rank 0 is the master: it makes or reads the plan, keeps the journal,
// numbers and hands out the solutions, and prints; it solves nothing. The
// other ranks are workers: each builds the same model from the same command
// line, then asks for a subproblem, replays its path, solves it with a
// sequential DFS and sends back the record (the journal's line, with its
// checksum). Messages:
//   worker -> master  Ready (first), Result (a record line), Aborted (an id)
//   master -> worker  Work (a subproblem line), Stop
// A worker stopped by a signal or the time limit answers Aborted; the
// subproblem stays pending in the journal. Both sides poll with short
// sleeps (20 us doubling to 1 ms) rather than block, so idle ranks do not
// spin on a shared machine.
#include <chrono>
#include <iostream>
#include <stdexcept>
#include <thread>

#include <boost/mpi.hpp>
#include <boost/serialization/string.hpp>

#include "search/decomposed.hpp"

namespace hexcp::detail {

namespace {

namespace mpi = boost::mpi;

enum Tag : int { Ready = 1, Result = 2, Aborted = 3, Work = 4, Stop = 5 };

/// Polling without spinning: sleeps from 20 us, doubling to 1 ms while
/// nothing arrives (a subproblem often takes a few milliseconds, so a fixed
/// 1 ms sleep on both sides would cost a noticeable share).
class Backoff {
 public:
  void nap() {
    std::this_thread::sleep_for(std::chrono::microseconds(us_));
    us_ = std::min(us_ * 2, 1000);
  }
  void reset() { us_ = 20; }

 private:
  int us_ = 20;
};

bool stop_requested(const SearchOptions& opt, const Clock::time_point start) {
  return (opt.interrupt && opt.interrupt->load()) ||
         (opt.time_limit_s > 0 && seconds_since(start) > opt.time_limit_s);
}

SearchStats worker(const mpi::communicator& world, DecomposedJob& job, const SearchOptions& opt) {
  DriverStop stop(opt, job.halt());
  world.send(0, Ready, 0);
  while (true) {
    mpi::status st;
    Backoff wait;
    while (true) {
      if (auto s = world.iprobe(0, mpi::any_tag)) {
        st = *s;
        break;
      }
      wait.nap();
    }
    if (st.tag() == Stop) {
      int dummy;
      world.recv(0, Stop, dummy);
      break;
    }
    std::string line;
    world.recv(0, Work, line);
    std::uint64_t id = 0;
    Path path;
    if (!decode_subproblem(line, &id, &path))
      throw std::runtime_error("MPI worker: a damaged subproblem message");
    SubproblemResult r;
    if (job.solve(id, path, job.root(), stop, &r)) {
      world.send(0, Result, encode_record(r));
    } else {
      world.send(0, Aborted, static_cast<unsigned long long>(id));
    }
  }
  SearchStats st;
  st.mpi_worker = true;
  return st;
}

/// Rank 0: hands out the subproblems and records the results.
class Master {
 public:
  Master(const mpi::communicator& world, DecomposedJob& job, const SearchOptions& opt)
      : world_(world), job_(job), opt_(opt), workers_(world.size() - 1), stop_(opt, job.halt()) {}

  SearchStats run(const ProgressCallback& on_progress) {
    const bool ok = job_.prepare(static_cast<unsigned>(workers_), stop_);
    if (ok) todo_ = job_.pending();
    stopping_ = !ok;
    auto last_progress = Clock::now();
    Backoff wait;
    while (stopped_workers_ < workers_) {
      if (!stopping_ && (stop_requested(opt_, start_) || job_.halt().load())) stopping_ = true;
      if (on_progress && opt_.progress_every_s > 0 &&
          seconds_since(last_progress) >= opt_.progress_every_s) {
        last_progress = Clock::now();
        on_progress(job_.progress(start_, stop_));
      }
      if (auto s = world_.iprobe(mpi::any_source, mpi::any_tag)) {
        wait.reset();
        take(*s);
      } else {
        wait.nap();
      }
    }
    if (!error_.empty()) throw std::runtime_error(error_);
    return stats(ok);
  }

 private:
  /// Takes the message `s` announces; the sender gets its next subproblem
  /// (or is stopped), unless the message was not one of ours.
  void take(const mpi::status& s) {
    const int w = s.source();
    switch (s.tag()) {
      case Ready: {
        int dummy;
        world_.recv(w, Ready, dummy);
        break;
      }
      case Result: {
        std::string line;
        world_.recv(w, Result, line);
        if (!job_.record_line(line, "MPI rank " + std::to_string(w), &error_)) stopping_ = true;
        break;
      }
      case Aborted: {
        unsigned long long id;
        world_.recv(w, Aborted, id);
        stopping_ = true;
        break;
      }
      default: {
        if (error_.empty()) error_ = "MPI master: an unknown message from rank " + std::to_string(w);
        std::string junk;
        world_.recv(w, s.tag(), junk);
        stopping_ = true;
        return;
      }
    }
    hand_out(w);
  }

  /// Gives the worker its next subproblem, or stops it.
  void hand_out(int w) {
    if (!stopping_ && next_ < todo_.size()) {
      const std::uint64_t id = todo_[next_++];
      world_.send(w, Work, encode_subproblem(id, job_.path(id)));
    } else {
      world_.send(w, Stop, 0);
      ++stopped_workers_;
    }
  }

  SearchStats stats(bool ok) const {
    SearchStats st = job_.totals();
    st.time_s = seconds_since(start_);
    st.threads = static_cast<unsigned>(workers_);
    st.ranks = static_cast<unsigned>(world_.size());
    st.engine = "mpi";
    st.complete = ok && st.subproblems_done == st.subproblems;
    st.interrupted = stop_.interrupted() || (opt_.interrupt && opt_.interrupt->load());
    return st;
  }

  const mpi::communicator& world_;
  DecomposedJob& job_;
  const SearchOptions& opt_;
  const int workers_;
  const Clock::time_point start_ = Clock::now();
  DriverStop stop_;
  std::vector<std::uint64_t> todo_;
  std::size_t next_ = 0;
  int stopped_workers_ = 0;
  bool stopping_ = false;
  std::string error_;
};

}  // namespace

SearchStats run_decomposed_mpi(const Problem& pb, const ModelOptions& model,
                               const SearchOptions& opt, const SolutionCallback& on_solution,
                               const ProgressCallback& on_progress) {
  mpi::environment env(mpi::threading::single, true);
  mpi::communicator world;
  if (world.size() < 2) {
    SearchOptions one = opt;
    one.mpi = false;
    SearchStats st = run_decomposed(pb, model, one, on_solution, on_progress);
    st.ranks = 1;
    st.warnings.push_back("--mpi with one process: the subproblems were solved on " +
                          std::to_string(st.threads) + " thread(s) of this process");
    return st;
  }
  // An error on any rank (a damaged plan, a journal that cannot be written)
  // ends the whole job: the other ranks would otherwise wait for messages
  // that never come. The message is printed here because MPI_Abort ends
  // this process before the caller could.
  try {
    DecomposedJob job(pb, model, opt, on_solution);
    if (world.rank() == 0) return Master(world, job, opt).run(on_progress);
    SearchStats st = worker(world, job, opt);
    st.ranks = static_cast<unsigned>(world.size());
    return st;
  } catch (const std::exception& e) {
    std::cerr << "hexcp search: " << (world.rank() ? "MPI rank " + std::to_string(world.rank()) + ": " : "")
              << e.what() << std::endl;
    world.abort(1);
  }
  return {};
}

}  // namespace hexcp::detail

namespace hexcp {
bool mpi_available() { return true; }
}  // namespace hexcp
