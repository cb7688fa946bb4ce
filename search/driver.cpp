// hexcp — search: the driver.
#include "search/driver.hpp"

#include <optional>

#include "search/classes.hpp"
#include "search/decompose.hpp"
#include "search/decomposed.hpp"
#include "search/engine_parts.hpp"
#include "state/mesh_state.hpp"
#include "search/gecode_par/fixed_dfs.hpp"

#include <chrono>
#include <deque>
#include <mutex>
#include <thread>

#include <gecode/search.hh>

namespace hexcp {

namespace {

using detail::Clock;
using detail::Collector;
using detail::DriverStop;

/// What an in-memory engine explored.
struct EngineResult {
  Gecode::Search::Statistics stats;
  bool stopped = false;
  std::size_t subproblems = 0;
};

/// The open nodes of a split, handed out to the threads one at a time.
class OpenNodes {
 public:
  struct Item {
    Gecode::Space* space = nullptr;
    unsigned long depth = 0;
  };
  explicit OpenNodes(detail::Expansion& ex) {
    for (auto& n : ex.open) open_.push_back({n.space, n.path.depth});
  }
  ~OpenNodes() {
    for (Item& it : open_) delete it.space;
  }
  std::size_t size() const { return open_.size(); }
  /// The next subproblem; false when none is left or the search halted.
  bool take(Item* it) {
    std::lock_guard<std::mutex> lock(m_);
    if (open_.empty() || halted_.load()) return false;
    *it = open_.front();
    open_.pop_front();
    return true;
  }
  void halt() { halted_.store(true); }
  bool stopped() {
    std::lock_guard<std::mutex> lock(m_);
    return halted_.load() || !open_.empty();
  }
  /// Adds a thread's statistics to `total`.
  void add(const Gecode::Search::Statistics& mine, Gecode::Search::Statistics* total) {
    std::lock_guard<std::mutex> lock(m_);
    total->node += mine.node;
    total->fail += mine.fail;
    total->propagate += mine.propagate;
    total->depth = std::max(total->depth, mine.depth);
  }

 private:
  std::mutex m_;
  std::deque<Item> open_;
  std::atomic<bool> halted_{false};
};

/// Solves open nodes with sequential DFS engines until none is left; adds
/// what it explored to `mine`.
void solve_open_nodes(OpenNodes& open, const Gecode::Search::Options& base, DriverStop& stop,
                      SolutionSink& sink, Gecode::Search::Statistics* mine) {
  OpenNodes::Item it;
  while (open.take(&it)) {
    Gecode::Search::Options o = base;
    o.threads = 1;
    o.clone = false;
    Gecode::DFS<HexSpace> engine(static_cast<HexSpace*>(it.space), o);
    detail::deliver_all(engine, sink);
    const Gecode::Search::Statistics es = engine.statistics();
    stop.retire(es);
    mine->node += detail::engine_nodes(es);
    mine->fail += es.fail;
    mine->propagate += es.propagate;
    mine->depth = std::max(mine->depth, it.depth + es.depth);
    if (engine.stopped()) open.halt();
  }
}

/// With a solution limit (whole-subproblem reports would overshoot it):
/// the embarrassingly parallel search of thesis 4.1.3: expand the tree
/// breadth-first (one space per open node) until there are at least
/// split_target() subproblems or nothing left to expand, then solve the
/// subproblems with sequential DFS engines on at most `threads` threads
/// (never more than there are subproblems). The subtrees partition the
/// tree, so every solution is found exactly once.
EngineResult split_search(HexSpace* root, const Gecode::Search::Options& base,
                          const SearchOptions& opt, unsigned threads, DriverStop& stop, Collector& col) {
  EngineResult res;
  detail::Expansion ex = detail::expand(
      root, split_target(opt, threads), false, col,
      [&](const Gecode::Search::Statistics& s) { return stop.stop(s, base); });
  res.stats = ex.stats;
  OpenNodes open(ex);
  res.subproblems = open.size();
  const unsigned team = static_cast<unsigned>(std::min<std::size_t>(threads, open.size()));
  detail::run_threads(
      team,
      [&](unsigned) {
        Gecode::Search::Statistics mine;
        solve_open_nodes(open, base, stop, col, &mine);
        open.add(mine, &res.stats);
      },
      [&] { open.halt(); });
  res.stopped = open.stopped();
  return res;
}

/// One engine over the whole tree: Gecode's sequential DFS, or with several
/// threads its work-stealing parallel DFS (the fixed copy: see
/// search/gecode_par/fixed_dfs.hpp).
EngineResult whole_tree_search(HexSpace* root, const Gecode::Search::Options& so, Collector& col) {
  gecode_par::FixedDFS<HexSpace> engine(root, so);
  detail::deliver_all(engine, col);
  EngineResult r;
  r.stats = engine.statistics();
  r.stopped = engine.stopped();
  return r;
}

/// The partial-mesh states the one-thread engine copied since `before`
/// (with several threads the counts of other searches could mix in).
void count_state_copies(const prop::MeshState::CopyCount& before, unsigned threads, SearchStats* st) {
  const auto after = prop::MeshState::copies();
  if (threads != 1 || after.copies == before.copies) return;
  st->state_copies = after.copies - before.copies;
  st->state_bytes_per_copy = static_cast<double>(after.bytes - before.bytes) / st->state_copies;
}

Gecode::Search::Options gecode_options(const SearchOptions& opt, unsigned threads,
                                       DriverStop& stop) {
  Gecode::Search::Options so;
  so.threads = static_cast<double>(threads);
  so.c_d = opt.copy_distance;
  so.a_d = opt.adaptive_distance;
  so.stop = &stop;
  so.clone = false;  // the engine takes the root
  return so;
}

/// The in-memory searches: one thread, Gecode's work stealing, or the split
/// with a solution limit.
SearchStats run_in_memory(const Problem& pb, const ModelOptions& model, const SearchOptions& opt,
                          const SolutionCallback& on_solution,
                          const ProgressCallback& on_progress) {
  const auto start = Clock::now();
  Collector col(opt.limit, on_solution);
  DriverStop stop(opt, col.halt());
  const unsigned threads = resolved_threads(opt);
  const Gecode::Search::Options so = gecode_options(opt, threads, stop);
  SearchStats st;
  st.threads = threads;
  EngineResult r;
  {
    auto report = [&] {
      Progress p;
      p.nodes = stop.nodes();
      p.failures = stop.fails();
      p.solutions = col.count();
      p.time_s = detail::seconds_since(start);
      on_progress(p);
    };
    detail::ProgressReporter reporter(on_progress ? opt.progress_every_s : 0, report);
    auto* root = new HexSpace(pb, model);
    if (threads == 1 || opt.parallel == ParallelMode::GecodeStealing) {
      if (threads > 1) st.engine = "gecode";
      const auto before = prop::MeshState::copies();
      r = whole_tree_search(root, so, col);
      count_state_copies(before, threads, &st);
    } else {
      st.engine = "threads";
      r = split_search(root, so, opt, threads, stop, col);
      st.subproblems = r.subproblems;
      st.threads = static_cast<unsigned>(
          std::max<std::size_t>(1, std::min<std::size_t>(threads, r.subproblems)));
    }
  }
  st.time_s = detail::seconds_since(start);
  st.solutions = col.count();
  st.complete = !r.stopped;
  st.interrupted = stop.interrupted();
  st.nodes = r.stats.node;
  st.failures = r.stats.fail;
  st.max_depth = r.stats.depth;
  st.propagations = r.stats.propagate;
  st.min_hexes_found = col.min_hexes();
  st.min_interior_vertices_found = col.min_interior();
  return st;
}

}  // namespace

void SolutionSink::found(const HexSpace& solution) {
  found(solution.mesh().hexes(), solution.mesh().interior_used());
}

SearchStats run_search(const Problem& pb, const ModelOptions& model, const SearchOptions& opt,
                       const SolutionCallback& on_solution, const ProgressCallback& on_progress) {
  detail::check_search_options(opt);
  const unsigned want = resolved_threads(opt);
  // Several workers replay subproblems from roots of their own (see
  // DecomposedJob::make_root); they report whole subproblems, so a solution
  // limit uses the in-memory split instead.
  const bool decomposed =
      opt.mpi || !opt.work_dir.empty() ||
      (want > 1 && opt.parallel != ParallelMode::GecodeStealing && opt.limit == 0);
  const RuleSet rules = resolve_rules(pb, model);
  // One mesh per class: the callback sees each new class once (it runs
  // under the collector's lock, so the filter needs none of its own).
  std::optional<MeshClasses> classes;
  if (rules.breaks_symmetry()) classes.emplace(pb.boundary());
  std::uint64_t delivered = 0;
  const SolutionCallback filtered = [&](std::uint64_t, const std::vector<Hex>& hexes, int interior) {
    if (classes->add(hexes) == 0) return true;
    return !on_solution || on_solution(++delivered, hexes, interior);
  };
  const SolutionCallback& cb = classes ? filtered : on_solution;
  SearchStats st =
      !decomposed ? run_in_memory(pb, model, opt, cb, on_progress)
      : opt.mpi   ? detail::run_decomposed_mpi(pb, model, opt, cb, on_progress)
                  : detail::run_decomposed(pb, model, opt, cb, on_progress);
  if (classes && !st.mpi_worker) {
    st.representatives = st.solutions;
    st.classes = classes->classes();
    st.solutions = classes->meshes();
    st.group_order = classes->group_order();
    st.class_orbits = classes->orbit_sizes();
  }
  st.rules = rules;
  st.slots = pb.slots();
  return st;
}

}  // namespace hexcp
