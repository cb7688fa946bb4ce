// hexcp — search: parts shared by the engines of the driver (internal).
//
// deliver_all: every solution an engine returns, to a sink. Collector: the
// thread-safe sink of the in-memory searches. DriverStop:
// the Gecode stop object of every engine (interrupt, time limit, a halt
// flag) that also keeps per-worker node counts for progress reports.
// SubproblemSink: the sink of the decomposed searches, which gathers the
// solutions of the subproblem being solved on this thread. run_threads: a
// team of worker threads that is always joined. ProgressReporter: the
// thread that calls the progress callback.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include <gecode/search.hh>

#include "search/driver.hpp"
#include "search/solution_sink.hpp"

namespace hexcp::detail {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// The nodes a sequential engine explored. Gecode's DFS tests the root in
/// its constructor and counts a failed root as a failure but not as a node;
/// the tree has that node all the same (a sequential search of the whole
/// tree counts it when it reaches it), so it is added here.
inline std::uint64_t engine_nodes(const Gecode::Search::Statistics& s) {
  return s.node == 0 && s.fail > 0 ? 1 : s.node;
}

/// Hands every mesh the engine returns (a solved space) to the sink, until
/// the engine has none left or is stopped.
template <class Engine>
void deliver_all(Engine& engine, SolutionSink& sink) {
  while (HexSpace* solution = engine.next()) {
    sink.found(*solution);
    delete solution;
  }
}

/// Counts solutions in 64 bits and passes them to the callback under a lock.
class Collector : public SolutionSink {
 public:
  Collector(std::uint64_t limit, const SolutionCallback& cb) : limit_(limit), cb_(cb) {}

  using SolutionSink::found;
  void found(const std::vector<Hex>& hexes, int interior) override {
    std::lock_guard<std::mutex> lock(m_);
    if (limit_ && count_ >= limit_) return;
    const std::uint64_t index = ++count_;
    const int h = static_cast<int>(hexes.size());
    if (min_hexes_ < 0 || h < min_hexes_) min_hexes_ = h;
    if (min_interior_ < 0 || interior < min_interior_) min_interior_ = interior;
    published_.store(index, std::memory_order_relaxed);
    if (cb_ && !cb_(index, hexes, interior)) halt_.store(true);
    if (limit_ && count_ >= limit_) halt_.store(true);
  }

  std::uint64_t count() const { return published_.load(std::memory_order_relaxed); }
  /// Set when the callback asked to stop or the limit is reached.
  const std::atomic<bool>& halt() const { return halt_; }
  std::atomic<bool>& halt() { return halt_; }
  int min_hexes() const { return min_hexes_; }
  int min_interior() const { return min_interior_; }

 private:
  std::mutex m_;
  std::uint64_t limit_;
  const SolutionCallback& cb_;
  std::uint64_t count_ = 0;
  std::atomic<std::uint64_t> published_{0};
  std::atomic<bool> halt_{false};
  int min_hexes_ = -1, min_interior_ = -1;
};

/// Stops on interrupt, the halt flag or the time limit; records per-worker
/// node and failure counts for progress reports. Called concurrently.
class DriverStop : public Gecode::Search::Stop {
 public:
  static constexpr int max_workers = 256;
  DriverStop(const SearchOptions& o, const std::atomic<bool>& halt)
      : opt_(o), halt_(halt), start_(Clock::now()) {}

  bool stop(const Gecode::Search::Statistics& s, const Gecode::Search::Options&) override {
    const int slot = this->slot();
    w_[slot].nodes.store(s.node, std::memory_order_relaxed);
    w_[slot].fails.store(s.fail, std::memory_order_relaxed);
    return should_stop(slot);
  }
  /// The same test, outside an engine (between subproblems).
  bool should_stop() { return should_stop(slot(), true); }
  /// A sequential engine on this thread has finished: keep its counts.
  void retire(const Gecode::Search::Statistics& s) {
    done_nodes_.fetch_add(s.node, std::memory_order_relaxed);
    done_fails_.fetch_add(s.fail, std::memory_order_relaxed);
    w_[slot()].nodes.store(0, std::memory_order_relaxed);
    w_[slot()].fails.store(0, std::memory_order_relaxed);
  }
  /// An engine on this thread was abandoned: forget its counts.
  void discard() {
    w_[slot()].nodes.store(0, std::memory_order_relaxed);
    w_[slot()].fails.store(0, std::memory_order_relaxed);
  }
  std::uint64_t nodes() const {
    std::uint64_t n = done_nodes_.load(std::memory_order_relaxed);
    for (auto& x : w_) n += x.nodes.load(std::memory_order_relaxed);
    return n;
  }
  std::uint64_t fails() const {
    std::uint64_t n = done_fails_.load(std::memory_order_relaxed);
    for (auto& x : w_) n += x.fails.load(std::memory_order_relaxed);
    return n;
  }
  bool interrupted() const { return interrupted_.load(); }
  bool timed_out() const { return timed_out_.load(); }

 private:
  bool should_stop(int slot, bool check_time_now = false) {
    if (halt_.load(std::memory_order_relaxed)) return true;
    if (opt_.interrupt && opt_.interrupt->load(std::memory_order_relaxed)) {
      interrupted_.store(true);
      return true;
    }
    if (opt_.time_limit_s > 0 && (check_time_now || (++w_[slot].calls & 1023) == 0) &&
        seconds_since(start_) > opt_.time_limit_s) {
      timed_out_.store(true);
      return true;
    }
    return timed_out_.load(std::memory_order_relaxed);
  }
  /// This thread's counter slot.
  int slot() {
    thread_local int slot = -1;
    thread_local const DriverStop* owner = nullptr;
    if (owner != this) {
      owner = this;
      slot = next_slot_.fetch_add(1) % max_workers;
    }
    return slot;
  }

  /// One cache line per worker: every node writes its worker's line.
  struct alignas(64) PerWorker {
    std::atomic<std::uint64_t> nodes{0}, fails{0};
    std::uint64_t calls = 0;
  };
  const SearchOptions& opt_;
  const std::atomic<bool>& halt_;
  Clock::time_point start_;
  std::atomic<int> next_slot_{0};
  PerWorker w_[max_workers];
  std::atomic<bool> interrupted_{false}, timed_out_{false};
  std::atomic<std::uint64_t> done_nodes_{0}, done_fails_{0};
};

/// Throws std::invalid_argument if the options cannot be run: more threads
/// than max_threads(), or a time that is not a finite number of seconds in
/// [0, 1e9].
void check_search_options(const SearchOptions& opt);

/// Runs body(0) .. body(n - 1) on n threads and joins them all, even when a
/// thread cannot be started or a body throws; then rethrows the first
/// exception. `on_error` is called at the first one (to stop the others).
void run_threads(unsigned n, const std::function<void(unsigned)>& body,
                 const std::function<void()>& on_error);

/// Calls `report` every `period_s` seconds on a thread of its own, from
/// construction to stop() or destruction; does nothing if period_s <= 0 or
/// `report` is empty.
class ProgressReporter {
 public:
  ProgressReporter(double period_s, std::function<void()> report);
  ~ProgressReporter();
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;
  void stop();

 private:
  std::mutex m_;
  std::condition_variable cv_;
  bool finished_ = false;
  std::thread thread_;
};

}  // namespace hexcp::detail
