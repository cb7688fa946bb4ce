// hexcp — search: the driver.
#include "search/driver.hpp"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include <gecode/search.hh>

namespace hexcp {

namespace {

using Clock = std::chrono::steady_clock;

class Collector : public branch::SolutionSink {
 public:
  Collector(std::uint64_t limit, const SolutionCallback& cb) : limit_(limit), cb_(cb) {}

  void found(const std::vector<Hex>& hexes, int interior) override {
    std::lock_guard<std::mutex> lock(m_);
    if (limit_ && count_ >= limit_) return;
    const std::uint64_t index = ++count_;
    const int h = static_cast<int>(hexes.size());
    if (min_hexes_ < 0 || h < min_hexes_) min_hexes_ = h;
    if (min_interior_ < 0 || interior < min_interior_) min_interior_ = interior;
    published_.store(index, std::memory_order_relaxed);
    if (cb_ && !cb_(index, hexes, interior)) stop_.store(true);
    if (limit_ && count_ >= limit_) stop_.store(true);
  }

  std::uint64_t count() const { return published_.load(std::memory_order_relaxed); }
  bool wants_stop() const { return stop_.load(std::memory_order_relaxed); }
  int min_hexes() const { return min_hexes_; }
  int min_interior() const { return min_interior_; }

 private:
  std::mutex m_;
  std::uint64_t limit_;
  const SolutionCallback& cb_;
  std::uint64_t count_ = 0;
  std::atomic<std::uint64_t> published_{0};
  std::atomic<bool> stop_{false};
  int min_hexes_ = -1, min_interior_ = -1;
};

/// Stops on interrupt, solution limit or time; records per-worker node and
/// failure counts for progress reports. Called concurrently by workers.
class DriverStop : public Gecode::Search::Stop {
 public:
  static constexpr int max_workers = 256;
  DriverStop(const SearchOptions& o, const Collector& c) : opt_(o), col_(c), start_(Clock::now()) {}

  bool stop(const Gecode::Search::Statistics& s, const Gecode::Search::Options&) override {
    thread_local int slot = -1;
    thread_local const DriverStop* owner = nullptr;
    if (owner != this) {
      owner = this;
      slot = next_slot_.fetch_add(1) % max_workers;
    }
    nodes_[slot].store(s.node, std::memory_order_relaxed);
    fails_[slot].store(s.fail, std::memory_order_relaxed);
    if (col_.wants_stop()) return true;
    if (opt_.interrupt && opt_.interrupt->load(std::memory_order_relaxed)) {
      interrupted_.store(true);
      return true;
    }
    if (opt_.time_limit_s > 0 && (++calls_[slot].v & 1023) == 0 &&
        std::chrono::duration<double>(Clock::now() - start_).count() > opt_.time_limit_s)
      return true;
    return false;
  }
  std::uint64_t nodes() const {
    std::uint64_t n = 0;
    for (auto& x : nodes_) n += x.load(std::memory_order_relaxed);
    return n;
  }
  std::uint64_t fails() const {
    std::uint64_t n = 0;
    for (auto& x : fails_) n += x.load(std::memory_order_relaxed);
    return n;
  }
  bool interrupted() const { return interrupted_.load(); }

 private:
  struct alignas(64) Counter {
    std::uint64_t v = 0;
  };
  const SearchOptions& opt_;
  const Collector& col_;
  Clock::time_point start_;
  std::atomic<int> next_slot_{0};
  std::atomic<std::uint64_t> nodes_[max_workers] = {};
  std::atomic<std::uint64_t> fails_[max_workers] = {};
  Counter calls_[max_workers];
  std::atomic<bool> interrupted_{false};
};

}  // namespace

SearchStats run_search(const Problem& pb, const ModelOptions& model, const SearchOptions& opt,
                       const SolutionCallback& on_solution, const ProgressCallback& on_progress) {
  SearchStats st;
  st.rules = resolve_rules(pb, model);
  st.slots = pb.slots();
  const auto start = Clock::now();
  Collector col(opt.limit, on_solution);
  DriverStop stop(opt, col);

  auto* root = new HexSpace(pb, model, col);
  Gecode::Search::Options so;
  so.threads = opt.threads == 0 ? 0.0 : static_cast<double>(opt.threads);
  so.c_d = opt.copy_distance;
  so.a_d = opt.adaptive_distance;
  so.stop = &stop;
  so.clone = false;  // the engine takes the root

  // Progress reporter.
  std::mutex pm;
  std::condition_variable pcv;
  bool finished = false;
  std::thread reporter;
  if (on_progress && opt.progress_every_s > 0) {
    reporter = std::thread([&] {
      std::unique_lock<std::mutex> lock(pm);
      while (!pcv.wait_for(lock, std::chrono::duration<double>(opt.progress_every_s),
                           [&] { return finished; })) {
        on_progress({stop.nodes(), stop.fails(), col.count(),
                     std::chrono::duration<double>(Clock::now() - start).count()});
      }
    });
  }

  Gecode::Search::Statistics s;
  bool stopped = false;
  {
    Gecode::DFS<HexSpace> engine(root, so);
    // Every solution is taken by the collector inside the search, so the
    // engine itself returns none; next() returns null when the tree is
    // exhausted or the search is stopped.
    while (HexSpace* sol = engine.next()) delete sol;
    s = engine.statistics();
    stopped = engine.stopped();
    st.threads = so.threads < 1 ? std::max(1u, std::thread::hardware_concurrency())
                                : static_cast<unsigned>(so.threads);
  }
  {
    std::lock_guard<std::mutex> lock(pm);
    finished = true;
  }
  pcv.notify_all();
  if (reporter.joinable()) reporter.join();

  st.time_s = std::chrono::duration<double>(Clock::now() - start).count();
  st.solutions = col.count();
  st.complete = !stopped;
  st.interrupted = stop.interrupted();
  st.nodes = s.node;
  st.failures = s.fail >= st.solutions ? s.fail - st.solutions : s.fail;
  st.max_depth = s.depth;
  st.propagations = s.propagate;
  st.min_hexes_found = col.min_hexes();
  st.min_interior_vertices_found = col.min_interior();
  return st;
}

}  // namespace hexcp
