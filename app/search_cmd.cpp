// hexcp — the command: search.
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/commands.hpp"
#include "app/geometry.hpp"
#include "app/job.hpp"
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

/// The rank of this process in an MPI job, from the launcher's
/// environment (Open MPI, MPICH); 0 outside MPI.
int launcher_rank() {
  for (const char* v : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"})
    if (const char* r = std::getenv(v)) return std::atoi(r);
  return 0;
}

/// `--resume DIR [run options]`: the job's arguments from DIR/job, then
/// the run options given now, then --work-dir DIR, and the job's
/// fingerprint. False (with a message) if the arguments do not fit.
bool resume_args(const std::vector<std::string>& args, std::vector<std::string>* out,
                 std::string* fingerprint) {
  std::string dir;
  std::vector<std::string> rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--resume") {
      if (i + 1 == args.size()) {
        std::cerr << "hexcp search: --resume wants a work directory\n";
        return false;
      }
      dir = args[++i];
    } else if (args[i].rfind("--resume=", 0) == 0) {
      dir = args[i].substr(9);
    } else {
      rest.push_back(args[i]);
    }
  }
  // Only the options of a run may be given again.
  po::options_description run("run options");
  add_engine_options(run);
  run.add_options()("json", "")("quiet,q", "")("mpi", "")("help,h", "");
  try {
    po::parsed_options parsed = po::command_line_parser(rest).options(run).run();
    for (const po::option& o : parsed.options)
      if (!is_run_option(o.string_key)) {
        std::cerr << "hexcp search --resume: " << o.string_key
                  << " is fixed by the job; only the options of a run may be given\n";
        return false;
      }
  } catch (const po::error& e) {
    std::cerr << "hexcp search --resume: " << e.what()
              << " (the job's own options are kept in " << dir
              << "/job; only the options of a run may be given)\n";
    return false;
  }
  try {
    Job job = read_job(dir);
    *out = job.args;
    *fingerprint = job.fingerprint;
  } catch (const std::exception& e) {
    std::cerr << "hexcp search: " << e.what() << "\n";
    return false;
  }
  out->insert(out->end(), rest.begin(), rest.end());
  out->push_back("--work-dir");
  out->push_back(dir);
  return true;
}

}  // namespace

int cmd_search(const std::vector<std::string>& given) {
  std::vector<std::string> args = given;
  bool resuming = false;
  for (const std::string& a : given)
    if (a == "--resume" || a.rfind("--resume=", 0) == 0) resuming = true;
  std::string resumed_fingerprint;
  if (resuming && !resume_args(given, &args, &resumed_fingerprint)) return exit_usage;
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
      "quiet,q", "no progress and no per-solution lines")(
      "work-dir", po::value<std::string>(),
      "resumable: split into subproblems and record each finished one in DIR (thesis 4.1.3)")(
      "resume", po::value<std::string>(),
      "DIR: finish the job in DIR (hexcp search --resume DIR [run options])")(
      "mpi", "the subproblems over MPI ranks: mpirun -np N hexcp search --mpi ... (rank 0 is the "
             "master)");
  add_engine_options(desc);
  add_rule_options(desc);
  add_untangle_options(desc);
  po::positional_options_description pos;
  pos.add("boundary", 1);
  po::variables_map vm;
  int status;
  if (!parse("search", "BOUNDARY --max-hexes H --max-interior-vertices V [options]", args, desc,
             pos, vm, &status))
    return status;
  const bool mpi = vm.count("mpi") > 0;
  const bool worker = mpi && launcher_rank() != 0;  // an MPI worker reports nothing
  const bool json = vm.count("json") > 0, quiet = vm.count("quiet") > 0 || worker;
  std::ostringstream discard;
  std::ostream& human = worker ? discard : json ? std::cerr : std::cout;
  const std::string work_dir = vm.count("work-dir") ? vm["work-dir"].as<std::string>() : "";
  ModelOptions mo;
  SearchOptions so;
  SolutionGeometry geometry;
  if (!read_rule_options(vm, "search", &mo) || !read_engine_options(vm, "search", &so) ||
      !geometry.read(vm, "search"))
    return exit_usage;
  if (limit < 0) {
    std::cerr << "hexcp search: --limit must not be negative\n";
    return exit_usage;
  }
  so.limit = static_cast<std::uint64_t>(limit);
  if (quiet) so.progress_every_s = 0;
  so.mpi = mpi;
  so.work_dir = work_dir;
  if ((mpi || !work_dir.empty()) && limit > 0) {
    std::cerr << "hexcp search: --limit cannot be used with --work-dir or --mpi (a journal records "
                 "whole subproblems)\n";
    return exit_usage;
  }
  if ((mpi || !work_dir.empty()) && so.parallel == ParallelMode::GecodeStealing) {
    std::cerr << "hexcp search: --parallel gecode cannot be used with --work-dir or --mpi\n";
    return exit_usage;
  }
  if (mpi && !mpi_available()) {
    std::cerr << "hexcp search: --mpi: this hexcp was built without MPI (install libboost-mpi-dev "
                 "and openmpi-bin, then rebuild)\n";
    return exit_usage;
  }

  std::unique_ptr<Problem> pb;
  try {
    QuadMesh b = QuadMesh::from_data(read_mesh(file));
    pb = std::make_unique<Problem>(std::move(b), Limits{max_hexes, max_interior}, mo.label_bound);
    (void)resolve_rules(*pb, mo);
  } catch (const InputError& e) {
    std::cerr << "hexcp search: " << e.what() << "\n";
    return exit_usage;
  }
  if (!check_user_constraints(*pb, mo, "search")) return exit_usage;
  if (!worker) {
    warn_unsound_rules(*pb, mo, "search");
    for (auto& o : pb->obstructions())
      std::cerr << "hexcp search: " << file << ": no mesh exists: " << o << "\n";
    if (!make_output_dir(out_dir, "search")) return 1;
  }
  if (!work_dir.empty()) {
    try {
      if (!resuming && !worker && has_job(work_dir)) {
        std::cerr << "hexcp search: " << work_dir << " holds a job already: hexcp search --resume "
                  << work_dir << " finishes it (or give another directory)\n";
        return exit_usage;
      }
      if (!resuming && !worker) {
        const po::parsed_options parsed =
            po::command_line_parser(args).options(desc).positional(pos).run();
        so.fingerprint = create_job(work_dir, parsed, file).fingerprint;
      } else {
        so.fingerprint = resumed_fingerprint;
      }
    } catch (const std::exception& e) {
      std::cerr << "hexcp search: " << e.what() << "\n";
      return 1;
    }
  }

  std::string write_error;
  const bool vtk = vm.count("vtk") > 0;
  auto on_solution = [&](std::uint64_t i, const std::vector<Hex>& hexes, int interior) {
    if (out_dir.empty()) return true;
    try {
      std::string quality;
      MeshData m = geometry.place(pb->boundary(), hexes, pb->nb() + interior, &quality);
      auto path = std::filesystem::path(out_dir) / solution_name(i);
      write_mesh(path.string(), m);
      if (vtk) write_mesh(std::filesystem::path(path).replace_extension(".vtk").string(), m);
      if (!quiet && !json)
        std::cerr << "solution " << i << ": " << plural(hexes.size(), "hexahedron", "hexahedra")
                  << ", " << plural(interior, "interior vertex", "interior vertices") << " -> "
                  << path.string() << " (" << quality << ")\n";
    } catch (const std::exception& e) {
      write_error = e.what();
      return false;
    }
    return true;
  };

  SearchStats st;
  try {
    InterruptGuard guard;
    st = run_search(*pb, mo, so, on_solution, print_progress);
  } catch (const std::exception& e) {
    std::cerr << "hexcp search: " << e.what() << "\n";
    return 1;
  }
  if (st.mpi_worker) return InterruptGuard::status();
  for (const std::string& w : st.warnings) std::cerr << "hexcp search: " << w << "\n";

  if (!write_error.empty()) std::cerr << "hexcp search: " << write_error << "\n";
  human << (st.complete ? "complete" : st.interrupted ? "INTERRUPTED" : "stopped") << ": "
        << plural(st.solutions, "mesh", "meshes") << " with at most "
        << plural(max_hexes, "hexahedron", "hexahedra") << " and "
        << plural(max_interior, "interior vertex", "interior vertices")
        << (st.complete ? "" : " found so far (the search is not complete)") << "\n"
        << "  nodes " << st.nodes << ", failures " << st.failures << ", max depth "
        << st.max_depth << ", " << std::fixed << std::setprecision(3) << st.time_s << " s, "
        << (st.engine == "processes" || st.engine == "mpi"
                ? plural(st.threads, "worker process", "worker processes")
                : plural(st.threads, "thread", "threads"))
        << ", " << st.slots
        << " slots\n";
  human.unsetf(std::ios::floatfield);
  if (st.subproblems > 0 || !work_dir.empty() || mpi) {
    if (work_dir.empty() && !mpi)
      human << "  subproblems: " << st.subproblems << " (split search)";
    else
      human << "  subproblems: " << st.subproblems_done << " of " << st.subproblems << " done";
    if (st.subproblems_resumed) human << " (" << st.subproblems_resumed << " in earlier runs)";
    if (st.ranks) human << ", " << st.ranks << " MPI processes";
    human << "\n";
    if (!st.complete && !work_dir.empty())
      human << "  hexcp search --resume " << work_dir << " finishes the search\n";
  }
  human << geometry.summary();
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
        .str("engine", st.engine)
        .num("max_hexes", max_hexes)
        .num("max_interior_vertices", max_interior)
        .num_or_null("min_hexes_found", st.min_hexes_found)
        .num_or_null("min_interior_vertices_found", st.min_interior_vertices_found)
        .num("slots", st.slots)
        .str("front", st.rules.front)
        .str("vertex_order", st.rules.vertex_order)
        .str("value_order", st.rules.value_order)
        .strs("rules", st.rules.names())
        .unum("subproblems", st.subproblems)
        .unum("subproblems_done", st.subproblems_done)
        .unum("subproblems_resumed", st.subproblems_resumed)
        .boolean("plan_resumed", st.plan_resumed)
        .num("mpi_ranks", st.ranks)
        .str("work_dir", work_dir)
        .strs("warnings", st.warnings)
        .raw("quality", geometry.json())
        .unum("state_copies", st.state_copies)
        .real("state_bytes_per_copy", st.state_bytes_per_copy)
        .boolean("interrupted", st.interrupted);
    std::cout << j.dump() << std::endl;
  }
  if (st.interrupted) return InterruptGuard::status();
  if (!write_error.empty() || geometry.failed()) return 1;
  return 0;
}

}  // namespace hexcp::app
