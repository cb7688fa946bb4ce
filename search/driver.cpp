// hexcp — search: the driver.
#include "search/driver.hpp"
#include "search/decompose.hpp"
#include "search/decomposed.hpp"
#include "search/engine_parts.hpp"
#include "propagators/mesh_state.hpp"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include <gecode/search.hh>

namespace hexcp {

namespace {

using detail::Clock;
using detail::Collector;
using detail::DriverStop;

struct SplitResult {
  Gecode::Search::Statistics stats;
  bool stopped = false;
  std::size_t subproblems = 0;
};

/// With a solution limit (whole-subproblem reports would overshoot it):
/// the embarrassingly parallel search of thesis 4.1.3: expand the tree
/// breadth-first (one space per open node) until there are at least
/// split * threads subproblems or nothing left to expand, then solve the
/// subproblems with sequential DFS engines on `threads` threads. The
/// subtrees partition the tree, so every solution is found exactly once.
SplitResult split_search(HexSpace* root, const Gecode::Search::Options& base, unsigned threads,
                         unsigned split, DriverStop& stop) {
  SplitResult res;
  const std::size_t target = static_cast<std::size_t>(std::max(1u, split)) * threads;
  detail::Expansion ex = detail::expand(root, target, false, [&](const Gecode::Search::Statistics& s) {
    return stop.stop(s, base);
  });
  res.stats = ex.stats;
  struct Item {
    Gecode::Space* space;
    unsigned long depth;
  };
  std::deque<Item> open;
  for (auto& n : ex.open) open.push_back({n.space, n.path.depth});
  res.subproblems = open.size();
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
        mine.node += detail::engine_nodes(es);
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
  const unsigned want =
      opt.threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : opt.threads;
  // Several workers replay subproblems from roots of their own (see
  // DecomposedJob::make_root); they report whole subproblems, so a solution
  // limit uses the in-memory split below instead.
  if (opt.mpi || !opt.work_dir.empty() ||
      (want > 1 && opt.parallel != ParallelMode::GecodeStealing && opt.limit == 0)) {
    SearchStats st = opt.mpi ? detail::run_decomposed_mpi(pb, model, opt, on_solution, on_progress)
                             : detail::run_decomposed(pb, model, opt, on_solution, on_progress);
    st.rules = resolve_rules(pb, model);
    st.slots = pb.slots();
    return st;
  }
  SearchStats st;
  st.rules = resolve_rules(pb, model);
  st.slots = pb.slots();
  const auto start = Clock::now();
  Collector col(opt.limit, on_solution);
  DriverStop stop(opt, col.halt());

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
        Progress p;
        p.nodes = stop.nodes();
        p.failures = stop.fails();
        p.solutions = col.count();
        p.time_s = detail::seconds_since(start);
        on_progress(p);
      }
    });
  }

  const unsigned threads =
      opt.threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : opt.threads;
  st.threads = threads;
  Gecode::Search::Statistics s;
  bool stopped = false;
  if (threads == 1 || opt.parallel == ParallelMode::GecodeStealing) {
    if (threads > 1) st.engine = "gecode";
    const auto before = prop::MeshState::copies();
    Gecode::DFS<HexSpace> engine(root, so);
    // Every solution is taken by the collector inside the search, so the
    // engine itself returns none; next() returns null when the tree is
    // exhausted or the search is stopped.
    while (HexSpace* sol = engine.next()) delete sol;
    s = engine.statistics();
    stopped = engine.stopped();
    const auto after = prop::MeshState::copies();
    if (threads == 1 && after.copies > before.copies) {
      st.state_copies = after.copies - before.copies;
      st.state_bytes_per_copy = static_cast<double>(after.bytes - before.bytes) / st.state_copies;
    }
  } else {
    st.engine = "threads";
    SplitResult r = split_search(root, so, threads, opt.split, stop);
    s = r.stats;
    stopped = r.stopped;
    st.subproblems = r.subproblems;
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
