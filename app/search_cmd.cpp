// hexcp — the command: search.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/commands.hpp"
#include "app/json.hpp"
#include "app/search_options.hpp"
#include "mesh/error.hpp"
#include "mesh/io.hpp"
#include "mesh/placement.hpp"

namespace hexcp::app {

namespace {

std::string solution_name(std::uint64_t i) {
  std::ostringstream s;
  s << "solution-" << std::setw(6) << std::setfill('0') << i << ".mesh";
  return s.str();
}

}  // namespace

int cmd_search(const std::vector<std::string>& args) {
  po::options_description desc("options");
  std::string file, out_dir;
  int max_hexes = -1, max_interior = -1;
  long long limit = 0;
  desc.add_options()("boundary", po::value(&file)->required(), "the quad surface")(
      "max-hexes,H", po::value(&max_hexes)->required(), "at most this many hexahedra")(
      "max-interior-vertices,V", po::value(&max_interior)->required(),
      "at most this many interior vertices")(
      "limit,n", po::value(&limit)->default_value(0), "stop after N solutions (0 = all)")(
      "output,o", po::value(&out_dir), "write DIR/solution-000001.mesh, ...")(
      "vtk", "also write each solution as .vtk")(
      "json", "last stdout line: one JSON object with the statistics")(
      "quiet,q", "no progress and no per-solution lines");
  add_engine_options(desc);
  add_rule_options(desc);
  po::positional_options_description pos;
  pos.add("boundary", 1);
  po::variables_map vm;
  int status;
  if (!parse("search", "BOUNDARY --max-hexes H --max-interior-vertices V [options]", args, desc,
             pos, vm, &status))
    return status;
  const bool json = vm.count("json") > 0, quiet = vm.count("quiet") > 0;
  std::ostream& human = json ? std::cerr : std::cout;
  ModelOptions mo;
  SearchOptions so;
  if (!read_rule_options(vm, "search", &mo) || !read_engine_options(vm, "search", &so))
    return exit_usage;
  if (limit < 0) {
    std::cerr << "hexcp search: --limit must not be negative\n";
    return exit_usage;
  }
  so.limit = static_cast<std::uint64_t>(limit);

  std::unique_ptr<Problem> pb;
  try {
    QuadMesh b = QuadMesh::from_data(read_mesh(file));
    pb = std::make_unique<Problem>(std::move(b), Limits{max_hexes, max_interior});
    (void)resolve_rules(*pb, mo);
  } catch (const InputError& e) {
    std::cerr << "hexcp search: " << e.what() << "\n";
    return exit_usage;
  }
  if (!check_user_constraints(*pb, mo, "search")) return exit_usage;
  warn_unsound_rules(*pb, mo, "search");
  for (auto& o : pb->obstructions())
    std::cerr << "hexcp search: " << file << ": no mesh exists: " << o << "\n";
  if (!make_output_dir(out_dir, "search")) return 1;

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

  SearchStats st;
  {
    InterruptGuard guard;
    st = run_search(*pb, mo, so, on_solution, print_progress);
  }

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
        .str("vertex_order", st.rules.vertex_order)
        .str("value_order", st.rules.value_order)
        .strs("rules", st.rules.names())
        .boolean("interrupted", st.interrupted);
    std::cout << j.dump() << std::endl;
  }
  if (st.interrupted) return InterruptGuard::status();
  if (!write_error.empty()) return 1;
  return 0;
}

}  // namespace hexcp::app
