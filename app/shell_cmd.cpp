// hexcp — the command: shell. Every shellable mesh of a sphere within H
// hexahedra (and V interior vertices), each class up to the boundary's
// symmetries once (thesis 5.1, Algorithm 4 with dominance detection).
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include "app/commands.hpp"
#include "app/json.hpp"
#include "app/search_options.hpp"
#include "app/shelling_common.hpp"
#include "mesh/error.hpp"
#include "mesh/io.hpp"
#include "shelling/shell_search.hpp"

namespace hexcp::app {

namespace {

std::string mesh_name(std::uint64_t i) {
  std::ostringstream s;
  s << "mesh-" << std::setw(6) << std::setfill('0') << i << ".mesh";
  return s.str();
}

struct ShellRun {
  std::string file, out_dir;
  bool json = false, quiet = false, overwrite = false;
  shell::ShellOptions opt;
};

/// Parses the options; false with *status set on --help or bad usage.
bool parse_shell(const std::vector<std::string>& args, ShellRun* run, int* status) {
  po::options_description desc("options");
  long long limit = 0;
  desc.add_options()("boundary", po::value(&run->file)->required(), "the quad surface (a sphere)")(
      "max-hexes,H", po::value<std::string>()->required(), "at most this many hexahedra")(
      "max-interior-vertices,V", po::value<std::string>()->default_value("-1"),
      "at most this many interior vertices (-1: no limit)")(
      "output,o", po::value(&run->out_dir), "write DIR/mesh-000001.mesh, ... (one per class)")(
      "overwrite", "with -o: remove the mesh-* files already in DIR first")(
      "limit,n", po::value<std::string>()->default_value("0"), "stop after N classes (0 = all)")(
      "time-limit", po::value<std::string>()->default_value("0"), "stop after S seconds (0 = none)")(
      "no-symmetry", "no dominance detection (every image and order is explored)")(
      "budget", po::value<std::string>()->default_value("10"),
      "orders tried when testing a dominance (thesis Algorithm 7)")(
      "json", "last stdout line: one JSON object with the statistics")(
      "quiet,q", "no progress and no per-mesh lines");
  po::positional_options_description pos;
  pos.add("boundary", 1);
  po::variables_map vm;
  if (!parse("shell", "BOUNDARY -H H [-V V] [-o DIR] [--json]", args, desc, pos, vm, status))
    return false;
  if (!integer_in_range(vm, "max-hexes", 1, max_limit, "shell", &run->opt.max_hexes) ||
      !integer_in_range(vm, "max-interior-vertices", -1, max_limit, "shell", &run->opt.max_interior,
                        "-1: no limit") ||
      !integer_in_range(vm, "limit", 0LL, std::numeric_limits<long long>::max(), "shell", &limit) ||
      !seconds_option(vm, "time-limit", "shell", &run->opt.time_limit_s) ||
      !integer_in_range(vm, "budget", 1, max_limit, "shell", &run->opt.reverse_shell_budget)) {
    *status = exit_usage;
    return false;
  }
  run->opt.limit = static_cast<std::uint64_t>(limit);
  run->opt.symmetry = vm.count("no-symmetry") == 0;
  run->json = vm.count("json") > 0;
  run->quiet = vm.count("quiet") > 0;
  run->overwrite = vm.count("overwrite") > 0;
  return true;
}

void report_shell(const ShellRun& run, const shell::ShellStats& st, std::ostream& human,
                  const std::string& write_error) {
  human << (st.complete ? "complete" : st.interrupted ? "INTERRUPTED" : "stopped") << ": "
        << plural(st.solutions, "class", "classes") << " of shellable meshes with at most "
        << plural(run.opt.max_hexes, "hexahedron", "hexahedra");
  if (run.opt.max_interior >= 0)
    human << " and " << plural(run.opt.max_interior, "interior vertex", "interior vertices");
  human << (st.complete ? "" : " found so far (the search is not complete)") << "\n"
        << "  nodes " << st.nodes << ", flips " << st.flips << " (" << st.incompatible
        << " incompatible), dominated " << st.dominated << ", duplicates removed "
        << st.duplicates << ", " << st.group_order << " boundary automorphisms"
        << (run.opt.symmetry ? "" : " (dominance detection off)") << ", " << std::fixed
        << std::setprecision(3) << st.time_s << " s\n";
  human.unsetf(std::ios::floatfield);
  if (!write_error.empty()) std::cerr << "hexcp shell: " << write_error << "\n";
  if (!run.json) return;
  Json j;
  j.unum("classes", st.solutions)
      .boolean("complete", st.complete)
      .boolean("interrupted", st.interrupted)
      .num("max_hexes", run.opt.max_hexes)
      .num_or_null("max_interior_vertices", run.opt.max_interior)
      .num_or_null("min_hexes_found", st.min_hexes_found)
      .unum("nodes", st.nodes)
      .unum("flips", st.flips)
      .unum("incompatible", st.incompatible)
      .unum("dominated", st.dominated)
      .unum("duplicates", st.duplicates)
      .num("group_order", st.group_order)
      .boolean("symmetry", run.opt.symmetry)
      .real("time_s", st.time_s)
      .str("output", run.out_dir);
  std::cout << j.dump() << std::endl;
}

}  // namespace

int cmd_shell(const std::vector<std::string>& args) {
  ShellRun run;
  int status = 0;
  if (!parse_shell(args, &run, &status)) return status;
  std::ostream& human = run.json ? std::cerr : std::cout;
  QuadMesh boundary;
  try {
    boundary = QuadMesh::from_data(read_mesh(run.file));
    shell::require_even_sphere(boundary);
  } catch (const InputError& e) {
    std::cerr << "hexcp shell: " << e.what() << "\n";
    return exit_usage;
  }
  if (int s = prepare_output_dir(run.out_dir, "mesh-", run.overwrite, false, "shell"); s >= 0) return s;
  std::string write_error;
  std::uint64_t count = 0;
  auto on_mesh = [&](const std::vector<Hex>& hexes, int interior) {
    ++count;
    if (!run.out_dir.empty()) {
      const std::string path = (std::filesystem::path(run.out_dir) / mesh_name(count)).string();
      if (!write_checked_mesh(boundary, hexes, boundary.num_vertices() + interior, path, &write_error))
        return false;
    }
    if (!run.quiet && !run.json)
      std::cerr << "class " << count << ": " << plural(hexes.size(), "hexahedron", "hexahedra") << ", "
                << plural(interior, "interior vertex", "interior vertices") << "\n";
    return true;
  };
  InterruptGuard guard;
  run.opt.interrupt = InterruptGuard::flag();
  run.opt.progress_every_s = run.quiet ? 0 : 2;
  const shell::ShellStats st = shell::shell_search(boundary, run.opt, on_mesh, [](const shell::ShellProgress& p) {
    std::cerr << "  " << std::fixed << std::setprecision(1) << p.time_s << " s: " << p.nodes
              << " nodes, " << p.solutions << " classes, " << p.dominated << " dominated, depth "
              << p.depth << "\n";
    std::cerr.unsetf(std::ios::floatfield);
  });
  report_shell(run, st, human, write_error);
  if (st.interrupted) return InterruptGuard::status();
  return write_error.empty() ? 0 : 1;
}

}  // namespace hexcp::app
