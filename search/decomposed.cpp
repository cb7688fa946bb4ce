// hexcp — search: the decomposed search with a journal, on threads.
#include "search/decomposed.hpp"

#include "search/process_pool.hpp"

#include "mesh/error.hpp"
#include "mesh/io.hpp"

#include <filesystem>
#include <stdexcept>
#include <thread>

namespace hexcp::detail {

namespace {

thread_local std::vector<Solution>* t_target = nullptr;

std::string in_dir(const std::string& dir, const char* name) {
  return (std::filesystem::path(dir) / name).string();
}

}  // namespace

void SubproblemSink::found(const std::vector<Hex>& hexes, int interior) {
  // Every engine of a decomposed search sets the target before it searches.
  if (!t_target) throw std::logic_error("hexcp: a solution outside any subproblem");
  t_target->push_back({hexes, interior});
}

void SubproblemSink::collect_into(std::vector<Solution>* target) { t_target = target; }

Gecode::Search::Options subproblem_options(const SearchOptions& opt, DriverStop& stop) {
  Gecode::Search::Options o;
  o.threads = 1;
  o.c_d = opt.copy_distance;
  o.a_d = opt.adaptive_distance;
  o.stop = &stop;
  o.clone = false;
  return o;
}

DecomposedJob::DecomposedJob(const Problem& pb, const ModelOptions& model, const SearchOptions& opt,
                             const SolutionCallback& on_solution)
    : pb_(pb), model_(model), opt_(opt), cb_(on_solution), root_(make_root()) {}

std::unique_ptr<Gecode::Space> DecomposedJob::make_root() const {
  std::unique_ptr<Gecode::Space> root(new HexSpace(pb_, model_));
  std::vector<Solution> none;
  SubproblemSink::collect_into(&none);
  (void)root->status();  // a failed root has no subproblems
  SubproblemSink::collect_into(nullptr);
  return root;
}

DecomposedJob::~DecomposedJob() = default;

bool DecomposedJob::prepare(unsigned workers, DriverStop& stop) {
  const std::string dir = opt_.work_dir;
  if (!dir.empty()) {
    lock_ = WorkDirLock::acquire(dir);
    for (std::string& n : remove_stale_temporaries(dir, "").notes)
      warnings_.push_back(std::move(n));
    plan_read_ = read_plan(in_dir(dir, "plan"), &plan_);
    if (plan_read_ && plan_.fingerprint != opt_.fingerprint)
      throw std::runtime_error(in_dir(dir, "plan") +
                               ": the plan was made for another job (fingerprint " +
                               plan_.fingerprint + ", this job " + opt_.fingerprint + ")");
    std::string journal;
    if (!plan_read_ && read_file(in_dir(dir, "journal"), &journal) && !journal.empty())
      throw InputError(in_dir(dir, "journal") + ": a journal without its plan (" +
                       in_dir(dir, "plan") +
                       " is missing): its records name subproblems of a plan that is gone, and a "
                       "new plan would give their ids to other subproblems; it is not merged "
                       "(move the journal away to search the job again)");
  }
  if (!plan_read_) {
    if (!make_plan(workers, stop)) return false;
    if (!dir.empty()) write_plan(in_dir(dir, "plan"), &plan_);
  }
  std::lock_guard<std::mutex> lock(m_);
  nodes_ = plan_.nodes;
  failures_ = plan_.failures;
  propagations_ = plan_.propagations;
  depth_ = plan_.depth;
  for (const Solution& s : plan_.solutions) deliver(s);
  if (!dir.empty()) {
    journal_ = std::make_unique<Journal>(in_dir(dir, "journal"), plan_.subproblems.size(),
                                         &warnings_, plan_.id);
    for (const SubproblemResult& r : journal_->records()) add(r);
    resumed_ = done_;
  }
  // What this run did not explore (a new plan's expansion is this run's work).
  nodes_resumed_ = nodes_ - (plan_read_ ? 0 : plan_.nodes);
  work_start_ = Clock::now();
  return true;
}

bool DecomposedJob::make_plan(unsigned workers, DriverStop& stop) {
  const auto start = Clock::now();
  plan_ = Plan{};
  plan_.fingerprint = opt_.fingerprint;
  if (root_->failed()) {
    plan_.failures = 1;  // as Gecode's DFS counts a failed root: no node
  } else {
    SubproblemSink::collect_into(&plan_.solutions);
    Gecode::Search::Options so;
    Expansion ex = expand(root_->clone(), split_target(opt_, workers), true, sink_,
                          [&](const Gecode::Search::Statistics& s) { return stop.stop(s, so); });
    SubproblemSink::collect_into(nullptr);
    for (OpenNode& n : ex.open) delete n.space;
    stop.discard();
    if (ex.stopped) return false;
    plan_.nodes = ex.stats.node;
    plan_.failures = ex.stats.fail;
    plan_.propagations = ex.stats.propagate;
    plan_.depth = ex.stats.depth;
    for (OpenNode& n : ex.open) plan_.subproblems.push_back(std::move(n.path));
  }
  plan_.time_s = seconds_since(start);
  return true;
}

std::vector<std::uint64_t> DecomposedJob::pending() const {
  std::vector<std::uint64_t> ids;
  for (std::uint64_t i = 0; i < plan_.subproblems.size(); ++i)
    if (!journal_ || !journal_->done(i)) ids.push_back(i);
  return ids;
}

bool DecomposedJob::solve(std::uint64_t id, const Path& path, Gecode::Space& root, DriverStop& stop,
                          SubproblemResult* r) {
  const auto start = Clock::now();
  *r = SubproblemResult{};
  r->id = id;
  if (root.failed()) throw std::logic_error("hexcp: a subproblem of a failed root");
  Gecode::Space* s = root.clone();
  SubproblemSink::collect_into(&r->solutions);
  struct Reset {
    ~Reset() { SubproblemSink::collect_into(nullptr); }
  } reset;
  s = replay(s, path);
  Gecode::DFS<HexSpace> engine(static_cast<HexSpace*>(s), subproblem_options(opt_, stop));
  deliver_all(engine, sink_);
  const Gecode::Search::Statistics es = engine.statistics();
  stop.discard();
  r->nodes = engine_nodes(es);
  r->failures = es.fail;
  r->propagations = es.propagate;
  r->depth = es.depth;
  r->time_s = seconds_since(start);
  return !engine.stopped();
}

void DecomposedJob::deliver(const Solution& s) {
  const std::uint64_t index = ++solutions_;
  const int h = static_cast<int>(s.hexes.size());
  if (min_hexes_ < 0 || h < min_hexes_) min_hexes_ = h;
  if (min_interior_ < 0 || s.interior < min_interior_) min_interior_ = s.interior;
  if (cb_ && !cb_(index, s.hexes, s.interior)) halt_.store(true);
}

void DecomposedJob::add(const SubproblemResult& r) {
  ++done_;
  nodes_ += r.nodes;
  failures_ += r.failures;
  propagations_ += r.propagations;
  depth_ = std::max<unsigned long>(depth_, plan_.subproblems[r.id].depth + r.depth);
  for (const Solution& s : r.solutions) deliver(s);
}

bool DecomposedJob::record(const SubproblemResult& r) {
  std::lock_guard<std::mutex> lock(m_);
  if (journal_) journal_->append(r);
  add(r);
  return !halt_.load();
}

bool DecomposedJob::record_line(const std::string& line, const std::string& from,
                                std::string* error) {
  SubproblemResult r;
  if (!decode_record(line, &r) || r.id >= size()) {
    if (error->empty()) *error = "a damaged result from " + from;
    return false;
  }
  try {
    return record(r);
  } catch (const std::exception& e) {
    if (error->empty()) *error = e.what();
    return false;
  }
}

Progress DecomposedJob::progress(Clock::time_point start, const DriverStop& live) const {
  const SearchStats t = totals();
  Progress p;
  p.time_s = seconds_since(start);
  p.nodes = t.nodes + live.nodes();
  p.failures = t.failures + live.fails();
  p.solutions = t.solutions;
  p.subproblems = t.subproblems;
  p.subproblems_done = t.subproblems_done;
  p.nodes_resumed = nodes_resumed_;
  const std::uint64_t now_done = t.subproblems_done - t.subproblems_resumed;
  if (now_done > 0)
    p.eta_s = seconds_since(work_start_) / static_cast<double>(now_done) *
              static_cast<double>(t.subproblems - t.subproblems_done);
  return p;
}

std::uint64_t DecomposedJob::done() const {
  std::lock_guard<std::mutex> lock(m_);
  return done_;
}

SearchStats DecomposedJob::totals() const {
  std::lock_guard<std::mutex> lock(m_);
  SearchStats st;
  st.solutions = solutions_;
  st.nodes = nodes_;
  st.failures = failures_;
  st.propagations = propagations_;
  st.max_depth = depth_;
  st.min_hexes_found = min_hexes_;
  st.min_interior_vertices_found = min_interior_;
  st.subproblems = plan_.subproblems.size();
  st.subproblems_done = done_;
  st.subproblems_resumed = resumed_;
  st.plan_resumed = plan_read_;
  st.warnings = warnings_;
  return st;
}

namespace {

/// Solves the pending subproblems on `threads` threads of this process,
/// each with a root of its own.
void solve_on_threads(DecomposedJob& job, const std::vector<std::uint64_t>& todo, unsigned threads,
                      DriverStop& stop) {
  std::atomic<std::size_t> next{0};
  run_threads(
      threads,
      [&](unsigned) {
        std::unique_ptr<Gecode::Space> root;
        for (std::size_t i; (i = next.fetch_add(1)) < todo.size();) {
          if (stop.should_stop()) break;
          if (!root) root = job.make_root();
          SubproblemResult r;
          if (!job.solve(todo[i], job.path(todo[i]), *root, stop, &r)) break;
          if (!job.record(r)) break;
        }
      },
      [&] { job.halt_now(); });
}

}  // namespace

SearchStats run_decomposed(const Problem& pb, const ModelOptions& model, const SearchOptions& opt,
                           const SolutionCallback& on_solution,
                           const ProgressCallback& on_progress) {
  const auto start = Clock::now();
  const unsigned threads = resolved_threads(opt);
  DecomposedJob job(pb, model, opt, on_solution);
  DriverStop stop(opt, job.halt());

  // The plan first, on this thread alone (the worker processes are forked
  // after it, while this process has one thread).
  const bool ok = job.prepare(threads, stop);
  const std::vector<std::uint64_t> todo = ok ? job.pending() : std::vector<std::uint64_t>{};
  // Never more workers than subproblems.
  const unsigned workers =
      static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, todo.size())));
  const bool processes = workers > 1 && opt.parallel == ParallelMode::Processes;
  std::unique_ptr<ProcessPool> pool;
  if (processes) pool = std::make_unique<ProcessPool>(job, stop, opt, workers);
  {
    ProgressReporter reporter(ok && on_progress ? opt.progress_every_s : 0,
                              [&] { on_progress(job.progress(start, stop)); });
    if (pool)
      pool->run(todo);
    else if (ok)
      solve_on_threads(job, todo, workers, stop);
  }
  SearchStats st = job.totals();
  st.time_s = seconds_since(start);
  st.threads = workers;
  st.engine = threads == 1                              ? "dfs"
              : opt.parallel == ParallelMode::Processes ? "processes"
                                                        : "threads";
  st.complete = ok && st.subproblems_done == st.subproblems;
  st.interrupted = stop.interrupted() || (opt.interrupt && opt.interrupt->load());
  return st;
}

}  // namespace hexcp::detail
