// hexcp — the command: options shared by `search` and `bound`.
#include "app/search_options.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <string_view>
#include <thread>

#include "app/commands.hpp"
#include "mesh/error.hpp"
#include "mesh/io.hpp"

namespace hexcp::app {

namespace {

std::atomic<bool> g_interrupt{false};
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int sig) {
  g_signal = sig;
  g_interrupt.store(true);
  std::signal(sig, SIG_DFL);  // a second signal ends the process at once
}

template <class T>
std::string names_of(const std::vector<const T*>& all) {
  std::string s;
  for (auto* x : all) {
    if (!s.empty()) s += '|';
    s += x->name();
  }
  return s;
}

/// "A,B" (spaces around the numbers allowed) into two vertex numbers from 1
/// to INT_MAX; false if malformed or out of range.
bool vertex_pair(const std::string& text, int* a, int* b) {
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos) return false;
  auto number = [](std::string_view t, int* out) {
    const std::size_t first = t.find_first_not_of(" \t"), last = t.find_last_not_of(" \t");
    long long v = 0;
    if (first == std::string_view::npos || !parse_integer(t.substr(first, last - first + 1), &v) ||
        v < 1 || v > std::numeric_limits<int>::max())
      return false;
    *out = static_cast<int>(v);
    return true;
  };
  const std::string_view t(text);
  return number(t.substr(0, comma), a) && number(t.substr(comma + 1), b);
}

}  // namespace

InterruptGuard::InterruptGuard() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

const std::atomic<bool>* InterruptGuard::flag() { return &g_interrupt; }

int InterruptGuard::status() {
  return g_interrupt.load() ? 128 + (g_signal ? static_cast<int>(g_signal) : SIGINT) : 0;
}

namespace {

/// One switch per switchable rule of the registry (model/rules.hpp): --no-FLAG
/// for a rule on by default, --FLAG for one off by default, both for a rule
/// decided by the boundary.
void add_rule_switches(po::options_description& desc) {
  for (const RuleDescriptor& r : rule_registry()) {
    if (r.flag.empty()) continue;
    if (r.by_default == RuleDefault::Balls) {
      desc.add_options()(r.flag.c_str(), ("force " + r.help + " on (default: on iff the boundary bounds balls)").c_str());
      desc.add_options()(("no-" + r.flag).c_str(), ("drop " + r.help).c_str());
    } else if (r.by_default == RuleDefault::On) {
      desc.add_options()(("no-" + r.flag).c_str(), r.help.c_str());
    } else if (r.by_default == RuleDefault::Off) {
      desc.add_options()(r.flag.c_str(), r.help.c_str());
    }
  }
}

/// The switches given on the command line; false (after a message) for a
/// rule both forced on and dropped.
bool read_rule_switches(const po::variables_map& vm, const std::string& cmd, ModelOptions* mo) {
  for (const RuleDescriptor& r : rule_registry()) {
    if (r.flag.empty()) continue;
    const std::string off = "no-" + r.flag;
    const bool has_on = r.by_default != RuleDefault::On && vm.count(r.flag);
    const bool has_off = r.by_default != RuleDefault::Off && vm.count(off);
    if (has_on && has_off) {
      std::cerr << "hexcp " << cmd << ": --" << r.flag << " and --" << off << " contradict each other\n";
      return false;
    }
    if (has_on || has_off) mo->set(r.name, has_on);
  }
  return true;
}

}  // namespace

void add_rule_options(po::options_description& desc, const char* symmetry_default) {
  std::string known;
  for (auto* h : branch::front_heuristics()) {
    if (!known.empty()) known += '|';
    known += h->name();
  }
  desc.add_options()(
      "front", po::value<std::string>()->default_value(""),
      ("front heuristic: " + known + " (default " + branch::front_heuristics().front()->name() +
       ")")
          .c_str())(
      "vertex-order", po::value<std::string>()->default_value(branch::vertex_orders().front()->name()),
      ("free vertex to branch on: " + names_of(branch::vertex_orders())).c_str())(
      "value-order", po::value<std::string>()->default_value(branch::value_orders().front()->name()),
      ("order of candidate labels: " + names_of(branch::value_orders())).c_str())(
      "precedence", po::value<std::string>()->default_value("builtin"),
      "interior-label symmetry breaking: builtin (in the brancher)|propagator (InteriorPrecedence)|"
      "gecode (precede() per hexahedron)|none")(
      "symmetry", po::value<std::string>()->default_value(symmetry_default),
      "boundary: break the boundary's automorphisms (dominance against explored siblings), find each "
      "class of meshes once (with its number of meshes); lex-leader: the same by a lex-leader "
      "rule on the boundary layer; none: find every mesh")(
      "full-dominance-test", "with --symmetry boundary: test every image of an explored sibling, not only "
                             "those through the newest hexahedron (the same nodes in a sequential search; "
                             "to measure the restriction)")(
      "forbid-edge", po::value<std::vector<std::string>>()->composing(),
      "A,B: vertices A and B (1-based) must not be joined by an edge (repeatable; the worked "
      "example of docs/extending.md)");
  add_rule_switches(desc);
}

void add_engine_options(po::options_description& desc) {
  desc.add_options()("threads,t", po::value<std::string>()->default_value("1"),
                     ("search threads; 0 = all cores; at most 64 per core (" +
                      std::to_string(max_threads()) + " here)")
                         .c_str())(
      "parallel", po::value<std::string>()->default_value("processes"),
      "with several threads: processes (split breadth-first into subproblems, each solved by a "
      "sequential DFS in one of T worker processes; thesis 4.1.3), threads (the same on T "
      "threads of this process: slower, Gecode's memory locks are process-wide; also used with "
      "--limit), or gecode (Gecode's work-stealing parallel DFS, with the termination race of "
      "Gecode 6.2 fixed: docs/gecode-par-dfs-race.md)")(
      "split", po::value<std::string>()->default_value("64"),
      "split: at least K subproblems per thread (1..10000)")(
      "subproblems", po::value<std::string>(),
      "split: at least N subproblems in all, whatever the threads (1..1000000; default K per "
      "thread; a --work-dir job keeps the number of its first run, so that its plan does not "
      "depend on the threads)")(
      "time-limit", po::value<std::string>()->default_value("0"), "stop after S seconds (0 = none)")(
      "progress", po::value<std::string>()->default_value("5"),
      "progress on stderr every S seconds (0 = never)")(
      "copy-distance", po::value<std::string>()->default_value("2"),
      "Gecode's recomputation c_d (0..65536; 2: measured best, docs/benchmarks/exhaustive-search.md)")(
      "adaptive-distance", po::value<std::string>()->default_value("2"),
      "Gecode's adaptive recomputation a_d (0..65536)");
}

bool read_rule_options(const po::variables_map& vm, const std::string& cmd, ModelOptions* mo) {
  auto bad = [&](const std::string& m) {
    std::cerr << "hexcp " << cmd << ": " << m << "\n";
    return false;
  };
  mo->front = vm["front"].as<std::string>();
  if (!read_rule_switches(vm, cmd, mo)) return false;
  const std::string sym = vm["symmetry"].as<std::string>();
  if (sym != "boundary" && sym != "lex-leader" && sym != "none")
    return bad("--symmetry is boundary, lex-leader or none, not '" + sym + "'");
  mo->symmetry = sym == "boundary" ? Symmetry::Boundary : sym == "lex-leader" ? Symmetry::LexLeader : Symmetry::None;
  mo->dominance_through_newest = vm.count("full-dominance-test") == 0;
  if (vm.count("forbid-edge"))
    for (const std::string& p : vm["forbid-edge"].as<std::vector<std::string>>()) {
      int a = 0, b = 0;
      if (!vertex_pair(p, &a, &b) || a == b)
        return bad("--forbid-edge wants two different 1-based vertex numbers A,B, not '" + p + "'");
      mo->forbidden_edges.emplace_back(a - 1, b - 1);
    }
  const std::string precedence = vm["precedence"].as<std::string>();
  if (precedence == "builtin")
    mo->precedence = Precedence::Builtin;
  else if (precedence == "propagator")
    mo->precedence = Precedence::Propagator;
  else if (precedence == "gecode")
    mo->precedence = Precedence::Gecode;
  else if (precedence == "none")
    mo->precedence = Precedence::None;
  else
    return bad("--precedence must be builtin, propagator, gecode or none");
  mo->vertex_order = vm["vertex-order"].as<std::string>();
  mo->value_order = vm["value-order"].as<std::string>();
  if (!branch::find_vertex_order(mo->vertex_order))
    return bad("unknown --vertex-order '" + mo->vertex_order + "'");
  if (!branch::find_value_order(mo->value_order))
    return bad("unknown --value-order '" + mo->value_order + "'");
  return true;
}

bool read_engine_options(const po::variables_map& vm, const std::string& cmd, SearchOptions* so) {
  long long threads = 0, split = 0, subproblems = 0, cd = 0, ad = 0;
  const std::string cores = std::to_string(std::max(1u, std::thread::hardware_concurrency()));
  if (!integer_in_range(vm, "threads", 0, max_threads(), cmd, &threads,
                        "0: all cores; at most 64 per core, and this machine has " + cores) ||
      !integer_in_range(vm, "split", 1, 10000, cmd, &split) ||
      (vm.count("subproblems") &&
       !integer_in_range(vm, "subproblems", 1, 1000000, cmd, &subproblems)) ||
      !integer_in_range(vm, "copy-distance", 0, 65536, cmd, &cd) ||
      !integer_in_range(vm, "adaptive-distance", 0, 65536, cmd, &ad) ||
      !seconds_option(vm, "time-limit", cmd, &so->time_limit_s) ||
      !seconds_option(vm, "progress", cmd, &so->progress_every_s))
    return false;
  so->threads = static_cast<unsigned>(threads);
  so->split = static_cast<unsigned>(split);
  so->subproblems = static_cast<std::uint64_t>(subproblems);
  so->copy_distance = static_cast<unsigned>(cd);
  so->adaptive_distance = static_cast<unsigned>(ad);
  if (vm.count("quiet")) so->progress_every_s = 0;
  const std::string parallel = vm["parallel"].as<std::string>();
  if (parallel == "processes") so->parallel = ParallelMode::Processes;
  else if (parallel == "threads" || parallel == "split") so->parallel = ParallelMode::Split;
  else if (parallel == "gecode") so->parallel = ParallelMode::GecodeStealing;
  else {
    std::cerr << "hexcp " << cmd << ": --parallel must be processes, threads or gecode\n";
    return false;
  }
  so->interrupt = InterruptGuard::flag();
  return true;
}

bool check_user_constraints(const Problem& pb, const ModelOptions& mo, const std::string& cmd) {
  for (auto [a, b] : mo.forbidden_edges)
    if (a >= pb.nb() || b >= pb.nb()) {
      std::cerr << "hexcp " << cmd << ": --forbid-edge " << a + 1 << "," << b + 1
                << ": only boundary vertices (1.." << pb.nb() << ") can be named\n";
      return false;
    }
  return true;
}

void warn_unsound_rules(const Problem& pb, const ModelOptions& mo, const std::string& cmd) {
  for (const RuleDescriptor& r : rule_registry()) {
    if (!r.soundness || mo.get(r.name) != Switch::On || on_by_default(r, pb.boundary())) continue;
    const prop::Soundness s = r.soundness(pb.boundary());
    if (s.sound != 1)
      std::cerr << "hexcp " << cmd << ": warning: --" << r.flag << " may be unsound here: " << s.why << "\n";
  }
  const RuleSet rules = resolve_rules(pb, mo);
  if (!rules.symmetry_dropped.empty())
    std::cerr << "hexcp " << cmd << ": the boundary's symmetry is not broken: " << rules.symmetry_dropped
              << " (every mesh is searched for)\n";
}

namespace {

/// The files in `dir` whose names start with `prefix`, sorted (temporary
/// files of running processes included).
std::vector<std::filesystem::path> files_named(const std::string& dir, const std::string& prefix) {
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().filename().string().rfind(prefix, 0) == 0) found.push_back(e.path());
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace

int prepare_output_dir(const std::string& dir, const std::string& prefix, bool overwrite, bool own,
                       const std::string& cmd) {
  if (dir.empty()) return -1;
  const std::string me = "hexcp " + cmd + ": ";
  try {
    check_output_dir(dir);
  } catch (const InputError& e) {
    std::cerr << me << e.what() << "\n";
    return exit_usage;
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    std::cerr << me << dir << ": cannot create directory: " << ec.message() << "\n";
    return 1;
  }
  const TemporaryFiles tmp = remove_stale_temporaries(dir, prefix);
  for (const std::string& n : tmp.notes) std::cerr << me << n << "\n";
  if (tmp.running > 0) {
    std::cerr << me << dir << ": another process is writing there (see above): give another "
              << "directory\n";
    return exit_usage;
  }
  const std::vector<std::filesystem::path> old = own ? std::vector<std::filesystem::path>{}
                                                     : files_named(dir, prefix);
  if (!old.empty() && !overwrite) {
    std::cerr << me << dir << ": already holds " << old.size() << " " << prefix << "* file"
              << (old.size() == 1 ? "" : "s") << " (" << old.front().filename().string()
              << (old.size() > 1 ? ", ..." : "") << ") that this run's would be mixed with: give "
              << "another directory, or --overwrite to remove them first\n";
    return exit_usage;
  }
  for (const auto& f : old)
    if (std::filesystem::remove(f, ec); ec) {
      std::cerr << me << f.string() << ": cannot remove: " << ec.message() << "\n";
      return 1;
    }
  if (!old.empty())
    std::cerr << me << dir << ": --overwrite: removed " << old.size() << " " << prefix
              << "* file" << (old.size() == 1 ? "" : "s") << " of an earlier run\n";
  return -1;
}

void print_progress(const Progress& p) {
  std::string sub;
  if (p.subproblems > 0) {
    char buf[128];
    std::snprintf(buf, sizeof buf, ", subproblems %llu/%llu",
                  static_cast<unsigned long long>(p.subproblems_done),
                  static_cast<unsigned long long>(p.subproblems));
    sub = buf;
    if (p.eta_s >= 0) {
      std::snprintf(buf, sizeof buf, ", about %.0f s left", p.eta_s);
      sub += buf;
    }
  }
  std::fprintf(stderr, "[%8.1fs] %llu nodes (%.0f/s), %llu failures, %llu solutions%s\n", p.time_s,
               static_cast<unsigned long long>(p.nodes),
               p.time_s > 0 ? static_cast<double>(p.nodes - p.nodes_resumed) / p.time_s : 0.0,
               static_cast<unsigned long long>(p.failures),
               static_cast<unsigned long long>(p.solutions), sub.c_str());
}

}  // namespace hexcp::app
