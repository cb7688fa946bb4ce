// hexcp — search: the driver.
#include "search/driver.hpp"

#include <chrono>
#include <condition_variable>
#include <deque>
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
    const int slot = this->slot();
    w_[slot].nodes.store(s.node, std::memory_order_relaxed);
    w_[slot].fails.store(s.fail, std::memory_order_relaxed);
    if (col_.wants_stop()) return true;
    if (opt_.interrupt && opt_.interrupt->load(std::memory_order_relaxed)) {
      interrupted_.store(true);
      return true;
    }
    if (opt_.time_limit_s > 0 && (++w_[slot].calls & 1023) == 0 &&
        std::chrono::duration<double>(Clock::now() - start_).count() > opt_.time_limit_s)
      return true;
    return false;
  }
  /// A sequential engine on this thread has finished: keep its counts.
  void retire(const Gecode::Search::Statistics& s) {
    done_nodes_.fetch_add(s.node, std::memory_order_relaxed);
    done_fails_.fetch_add(s.fail, std::memory_order_relaxed);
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

 private:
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

 private:
  /// One cache line per worker: every node writes its worker's line.
  struct alignas(64) PerWorker {
    std::atomic<std::uint64_t> nodes{0}, fails{0};
    std::uint64_t calls = 0;
  };
  const SearchOptions& opt_;
  const Collector& col_;
  Clock::time_point start_;
  std::atomic<int> next_slot_{0};
  PerWorker w_[max_workers];
  std::atomic<bool> interrupted_{false};
  std::atomic<std::uint64_t> done_nodes_{0}, done_fails_{0};
};

struct SplitResult {
  Gecode::Search::Statistics stats;
  bool stopped = false;
};

/// The embarrassingly parallel search of thesis 4.1.3: expand the tree
/// breadth-first (one space per open node) until there are at least
/// split * threads subproblems or nothing left to expand, then solve the
/// subproblems with sequential DFS engines on `threads` threads. The
/// subtrees partition the tree, so every solution is found exactly once.
SplitResult split_search(HexSpace* root, const Gecode::Search::Options& base, unsigned threads,
                         unsigned split, DriverStop& stop) {
  SplitResult res;
  struct Item {
    Gecode::Space* space;
    unsigned long depth;
  };
  std::deque<Item> open{{root, 0}};
  const std::size_t target = static_cast<std::size_t>(std::max(1u, split)) * threads;
  // Breadth-first expansion (sequential).
  std::size_t expanded = 0;
  while (!open.empty() && open.size() < target) {
    Item it = open.front();
    open.pop_front();
    ++res.stats.node;
    res.stats.depth = std::max(res.stats.depth, it.depth);
    if (it.space->status() != Gecode::SS_BRANCH) {  // failed (solutions fail too)
      ++res.stats.fail;
      delete it.space;
      continue;
    }
    const Gecode::Choice* ch = it.space->choice();
    const unsigned alts = ch->alternatives();
    for (unsigned a = 0; a < alts; ++a) {
      Gecode::Space* c = a + 1 < alts ? it.space->clone() : it.space;
      c->commit(*ch, a);
      open.push_back({c, it.depth + 1});
    }
    delete ch;
    if (++expanded % 1024 == 0 && stop.stop(res.stats, base)) break;
  }
  // Solve the subproblems.
  std::mutex m;
  std::atomic<bool> halted{false};
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      Gecode::Search::Statistics mine;
      while (true) {
        Item it;
        {
          std::lock_guard<std::mutex> lock(m);
          if (open.empty() || halted.load()) break;
          it = open.front();
          open.pop_front();
        }
        Gecode::Search::Options o = base;
        o.threads = 1;
        o.clone = false;
        Gecode::DFS<HexSpace> engine(static_cast<HexSpace*>(it.space), o);
        while (HexSpace* sol = engine.next()) delete sol;
        const Gecode::Search::Statistics es = engine.statistics();
        stop.retire(es);
        mine.node += es.node;
        mine.fail += es.fail;
        mine.propagate += es.propagate;
        mine.depth = std::max(mine.depth, it.depth + es.depth);
        if (engine.stopped()) halted.store(true);
      }
      std::lock_guard<std::mutex> lock(m);
      res.stats.node += mine.node;
      res.stats.fail += mine.fail;
      res.stats.propagate += mine.propagate;
      res.stats.depth = std::max(res.stats.depth, mine.depth);
    });
  for (auto& th : pool) th.join();
  res.stopped = halted.load() || !open.empty();
  for (Item& it : open) delete it.space;
  return res;
}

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

  const unsigned threads =
      opt.threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : opt.threads;
  st.threads = threads;
  Gecode::Search::Statistics s;
  bool stopped = false;
  if (threads == 1 || opt.parallel == ParallelMode::GecodeStealing) {
    Gecode::DFS<HexSpace> engine(root, so);
    // Every solution is taken by the collector inside the search, so the
    // engine itself returns none; next() returns null when the tree is
    // exhausted or the search is stopped.
    while (HexSpace* sol = engine.next()) delete sol;
    s = engine.statistics();
    stopped = engine.stopped();
  } else {
    SplitResult r = split_search(root, so, threads, opt.split, stop);
    s = r.stats;
    stopped = r.stopped;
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
