// hexcp — the command: search.
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <tuple>

#include "app/commands.hpp"
#include "app/json.hpp"
#include "app/options.hpp"
#include "mesh/error.hpp"
#include "mesh/io.hpp"
#include "mesh/placement.hpp"
#include "search/driver.hpp"

namespace hexcp::app {

namespace {

std::atomic<bool> g_interrupt{false};
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int sig) {
  g_signal = sig;
  g_interrupt.store(true);
  std::signal(sig, SIG_DFL);  // a second signal ends the process at once
}

template <class N>
std::string plural(N n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string solution_name(std::uint64_t i) {
  std::ostringstream s;
  s << "solution-" << std::setw(6) << std::setfill('0') << i << ".mesh";
  return s.str();
}

}  // namespace

int cmd_search(const std::vector<std::string>& args) {
  po::options_description desc("options");
  std::string file, out_dir, front, precedence = "builtin", vorder = "min-domain",
                                     valorder = "increasing";
  int max_hexes = -1, max_interior = -1;
  int threads = 1;
  long long limit = 0;
  double time_limit = 0, progress = 5;
  std::string known_fronts;
  for (auto* h : branch::front_heuristics())
    known_fronts += (known_fronts.empty() ? "" : "|") + h->name();
  desc.add_options()("boundary", po::value(&file)->required(), "the quad surface")(
      "max-hexes,H", po::value(&max_hexes)->required(), "at most this many hexahedra")(
      "max-interior-vertices,V", po::value(&max_interior)->required(),
      "at most this many interior vertices")(
      "threads,t", po::value(&threads)->default_value(1),
      "search threads (Gecode's parallel DFS); 0 = all cores")(
      "parallel", po::value<std::string>()->default_value("split"),
      "with several threads: split (breadth-first split into subproblems, each solved by a "
      "sequential DFS; thesis 4.1.3) or gecode (Gecode's work-stealing parallel DFS, which has "
      "been seen to lose solutions on this model: not for proofs)")(
      "split", po::value<unsigned>()->default_value(64), "split: at least K subproblems per thread")(
      "limit,n", po::value(&limit)->default_value(0), "stop after N solutions (0 = all)")(
      "output,o", po::value(&out_dir), "write DIR/solution-000001.mesh, ...")(
      "vtk", "also write each solution as .vtk")(
      "front", po::value(&front), ("front heuristic: " + known_fronts + " (default " +
                                   branch::front_heuristics().front()->name() + ")")
                                      .c_str())(
      "vertex-order", po::value(&vorder)->default_value("min-domain"),
      "free vertex to branch on: min-domain|in-order")(
      "value-order", po::value(&valorder)->default_value("increasing"),
      "order of candidate labels: increasing|decreasing")(
      "precedence", po::value(&precedence)->default_value("builtin"),
      "interior-label symmetry breaking: builtin (in the brancher)|gecode (precede())|none")(
      "no-front-bound", "do not fail when the slots left cannot close the front")(
      "bipartite", "force the bipartite rule on (default: on iff the boundary bounds balls)")(
      "no-bipartite", "drop the bipartite rule")(
      "homology", "force the Z2-homology rule on (default: on iff the boundary bounds balls)")(
      "no-homology", "drop the Z2-homology rule")(
      "no-front-lookahead", "do not fail when a front quad has a free vertex without candidates")(
      "time-limit", po::value(&time_limit)->default_value(0), "stop after S seconds (0 = none)")(
      "progress", po::value(&progress)->default_value(5),
      "progress on stderr every S seconds (0 = never)")(
      "copy-distance", po::value<unsigned>()->default_value(8), "Gecode's recomputation c_d")(
      "adaptive-distance", po::value<unsigned>()->default_value(2), "Gecode's adaptive recomputation a_d")(
      "json", "last stdout line: one JSON object with the statistics")(
      "quiet,q", "no progress and no per-solution lines");
  po::positional_options_description pos;
  pos.add("boundary", 1);
  po::variables_map vm;
  int status;
  if (!parse("search", "BOUNDARY --max-hexes H --max-interior-vertices V [options]", args, desc,
             pos, vm, &status))
    return status;
  const bool json = vm.count("json") > 0, quiet = vm.count("quiet") > 0;
  if (threads < 0 || limit < 0 || time_limit < 0 || progress < 0) {
    std::cerr << "hexcp search: --threads, --limit, --time-limit and --progress must not be "
                 "negative\n";
    return exit_usage;
  }
  std::ostream& human = json ? std::cerr : std::cout;

  ModelOptions mo;
  mo.front = front;
  mo.front_bound = vm.count("no-front-bound") == 0;
  for (auto [on, off, sw] : {std::tuple{"bipartite", "no-bipartite", &mo.bipartite},
                             std::tuple{"homology", "no-homology", &mo.homology}}) {
    if (vm.count(on) && vm.count(off)) {
      std::cerr << "hexcp search: --" << on << " and --" << off << " contradict each other\n";
      return exit_usage;
    }
    *sw = vm.count(on) ? Switch::On : vm.count(off) ? Switch::Off : Switch::Auto;
  }
  mo.front_lookahead = vm.count("no-front-lookahead") == 0;
  if (precedence == "builtin") {
  } else if (precedence == "gecode") {
    mo.builtin_precedence = false;
    mo.gecode_precede = true;
  } else if (precedence == "none") {
    mo.builtin_precedence = false;
  } else {
    std::cerr << "hexcp search: --precedence must be builtin, gecode or none\n";
    return exit_usage;
  }
  if (vorder == "min-domain") mo.vertex_order = branch::VertexOrder::MinDomain;
  else if (vorder == "in-order") mo.vertex_order = branch::VertexOrder::InOrder;
  else {
    std::cerr << "hexcp search: --vertex-order must be min-domain or in-order\n";
    return exit_usage;
  }
  if (valorder == "increasing") mo.value_order = branch::ValueOrder::Increasing;
  else if (valorder == "decreasing") mo.value_order = branch::ValueOrder::Decreasing;
  else {
    std::cerr << "hexcp search: --value-order must be increasing or decreasing\n";
    return exit_usage;
  }

  std::unique_ptr<Problem> pb;
  try {
    QuadMesh b = QuadMesh::from_data(read_mesh(file));
    pb = std::make_unique<Problem>(std::move(b), Limits{max_hexes, max_interior});
    (void)resolve_rules(*pb, mo);
  } catch (const InputError& e) {
    std::cerr << "hexcp search: " << e.what() << "\n";
    return exit_usage;
  }
  // Forced topological rules where they are unsound (see hexcp info).
  if (mo.bipartite == Switch::On && !pb->boundary().bipartite())
    std::cerr << "hexcp search: warning: --bipartite on a boundary that is not bipartite: no mesh "
                 "can pass it\n";
  if (mo.homology == Switch::On)
    for (const auto& c : pb->boundary().components())
      if (c.nesting != 0) {
        std::cerr << "hexcp search: warning: --homology with a boundary component "
                  << (c.nesting > 0 ? "inside another" : "that may lie inside another")
                  << ": unsound when H2(domain; Z2) != 0 (see hexcp info)\n";
        break;
      }
  for (auto& o : pb->obstructions())
    std::cerr << "hexcp search: " << file << ": no mesh exists: " << o << "\n";
  if (!out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec) {
      std::cerr << "hexcp search: " << out_dir << ": cannot create directory: " << ec.message()
                << "\n";
      return 1;
    }
  }

  SearchOptions so;
  so.threads = static_cast<unsigned>(threads);
  const std::string parallel = vm["parallel"].as<std::string>();
  if (parallel == "split") so.parallel = ParallelMode::Split;
  else if (parallel == "gecode") so.parallel = ParallelMode::GecodeStealing;
  else {
    std::cerr << "hexcp search: --parallel must be split or gecode\n";
    return exit_usage;
  }
  so.split = vm["split"].as<unsigned>();
  so.limit = static_cast<std::uint64_t>(limit);
  so.time_limit_s = time_limit;
  so.copy_distance = vm["copy-distance"].as<unsigned>();
  so.adaptive_distance = vm["adaptive-distance"].as<unsigned>();
  so.progress_every_s = quiet ? 0 : progress;
  so.interrupt = &g_interrupt;

  std::string write_error;
  const bool vtk = vm.count("vtk") > 0;
  auto on_solution = [&](std::uint64_t i, const std::vector<Hex>& hexes, int interior) {
    if (out_dir.empty()) return true;
    try {
      MeshData m = solution_mesh(pb->boundary().points(), pb->boundary().quads(), hexes,
                                 pb->nb() + interior);
      auto path = std::filesystem::path(out_dir) / solution_name(i);
      write_mesh(path.string(), m);
      if (vtk) write_mesh(std::filesystem::path(path).replace_extension(".vtk").string(), m);
      if (!quiet && !json)
        std::cerr << "solution " << i << ": " << plural(hexes.size(), "hexahedron", "hexahedra")
                  << ", " << plural(interior, "interior vertex", "interior vertices") << " -> "
                  << path.string() << "\n";
    } catch (const std::exception& e) {
      write_error = e.what();
      return false;
    }
    return true;
  };
  auto on_progress = [&](const Progress& p) {
    std::fprintf(stderr, "[%8.1fs] %llu nodes (%.0f/s), %llu failures, %llu solutions\n", p.time_s,
                 static_cast<unsigned long long>(p.nodes), p.time_s > 0 ? p.nodes / p.time_s : 0.0,
                 static_cast<unsigned long long>(p.failures),
                 static_cast<unsigned long long>(p.solutions));
  };

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  SearchStats st = run_search(*pb, mo, so, on_solution, on_progress);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  if (!write_error.empty()) std::cerr << "hexcp search: " << write_error << "\n";
  human << (st.complete ? "complete" : st.interrupted ? "INTERRUPTED" : "stopped") << ": "
        << plural(st.solutions, "mesh", "meshes") << " with at most "
        << plural(max_hexes, "hexahedron", "hexahedra") << " and "
        << plural(max_interior, "interior vertex", "interior vertices")
        << (st.complete ? "" : " found so far (the search is not complete)") << "\n"
        << "  nodes " << st.nodes << ", failures " << st.failures << ", max depth "
        << st.max_depth << ", " << std::fixed << std::setprecision(3) << st.time_s << " s, "
        << st.threads << " thread" << (st.threads == 1 ? "" : "s") << ", " << st.slots
        << " slots\n";
  human.unsetf(std::ios::floatfield);
  if (st.min_hexes_found >= 0)
    human << "  smallest found: " << plural(st.min_hexes_found, "hexahedron", "hexahedra") << ", "
          << plural(st.min_interior_vertices_found, "interior vertex", "interior vertices") << "\n";
  if (json) {
    Json j;
    j.unum("solutions", st.solutions)
        .boolean("complete", st.complete)
        .unum("nodes", st.nodes)
        .unum("failures", st.failures)
        .unum("max_depth", st.max_depth)
        .real("time_s", st.time_s)
        .num("threads", st.threads)
        .num("max_hexes", max_hexes)
        .num("max_interior_vertices", max_interior)
        .num_or_null("min_hexes_found", st.min_hexes_found)
        .num_or_null("min_interior_vertices_found", st.min_interior_vertices_found)
        .num("slots", st.slots)
        .str("front", st.rules.front)
        .strs("rules", st.rules.names())
        .boolean("interrupted", st.interrupted);
    std::cout << j.dump() << std::endl;
  }
  if (st.interrupted) return 128 + (g_signal ? static_cast<int>(g_signal) : SIGINT);
  if (!write_error.empty()) return 1;
  return 0;
}

}  // namespace hexcp::app
