// hexcp — the command: search. In steps: read the arguments (a resumed
// job's, then the run's), check them, load the boundary, prepare the work
// directory (its lock and job) and the output directory, run, report.
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include "app/commands.hpp"
#include "app/geometry.hpp"
#include "app/job.hpp"
#include "app/json.hpp"
#include "app/search_options.hpp"
#include "mesh/error.hpp"
#include "mesh/io.hpp"
#include "mesh/links.hpp"
#include "search/work_dir.hpp"

namespace hexcp::app {

namespace {

constexpr int go_on = -1;  ///< a step's "no exit yet"

std::string solution_name(std::uint64_t i) {
  std::ostringstream s;
  s << "solution-" << std::setw(6) << std::setfill('0') << i << ".mesh";
  return s.str();
}

/// A number from the MPI launcher's environment (Open MPI, MPICH), or
/// `fallback` outside MPI.
int launcher_value(std::initializer_list<const char*> names, int fallback) {
  for (const char* v : names)
    if (const char* r = std::getenv(v)) return std::atoi(r);
  return fallback;
}

/// The rank of this process in an MPI job; 0 outside MPI.
int launcher_rank() { return launcher_value({"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"}, 0); }
/// The number of processes of an MPI job; 1 outside MPI.
int launcher_size() { return launcher_value({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}, 1); }

/// Whether the arguments resume a job.
bool resumes(const std::vector<std::string>& args) {
  for (const std::string& a : args)
    if (a == "--resume" || a.rfind("--resume=", 0) == 0) return true;
  return false;
}

/// Splits `--resume DIR [run options]` into DIR and the run options; false
/// (with a message) if DIR is missing.
bool split_resume(const std::vector<std::string>& args, std::string* dir,
                  std::vector<std::string>* rest) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--resume") {
      if (i + 1 == args.size()) {
        std::cerr << "hexcp search: --resume wants a work directory\n";
        return false;
      }
      *dir = args[++i];
    } else if (args[i].rfind("--resume=", 0) == 0) {
      *dir = args[i].substr(9);
    } else {
      rest->push_back(args[i]);
    }
  }
  return true;
}

/// Only the options of a run may be given with --resume; false (with a
/// message) if another is.
bool only_run_options(const std::vector<std::string>& rest, const std::string& dir) {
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
    std::cerr << "hexcp search --resume: " << e.what() << " (the job's own options are kept in "
              << dir << "/job; only the options of a run may be given)\n";
    return false;
  }
  return true;
}

/// `--resume DIR [run options]`: the job's arguments from DIR/job, then
/// the run options given now, then --work-dir DIR, and the job's
/// fingerprint. False (with a message) if the arguments do not fit.
bool resume_args(const std::vector<std::string>& args, std::vector<std::string>* out,
                 std::string* fingerprint) {
  std::string dir;
  std::vector<std::string> rest;
  if (!split_resume(args, &dir, &rest) || !only_run_options(rest, dir)) return false;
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

class SearchCommand {
 public:
  int run(const std::vector<std::string>& given);

 private:
  int parse(const std::vector<std::string>& given);
  int validate();
  int load_problem();
  int lock_work_dir();
  int create_or_resume_job();
  SolutionCallback solution_writer();
  int search();
  void report_text(const SearchStats& st);
  void report_json(const SearchStats& st) const;

  std::vector<std::string> args_;  ///< after --resume: the job's, then this run's
  bool resuming_ = false;
  std::string resumed_fingerprint_;
  po::options_description desc_{"options"};
  po::positional_options_description pos_;
  po::variables_map vm_;
  std::string file_, out_dir_, work_dir_;
  int max_hexes_ = -1, max_interior_ = -1;
  std::uint64_t seen_ = 0, pinched_ = 0;  ///< meshes this process saw, and the pinched ones (mesh/links.hpp)
  long long limit_ = 0;
  bool json_ = false, quiet_ = false, mpi_ = false, worker_ = false, vtk_ = false;
  ModelOptions mo_;
  SearchOptions so_;
  SolutionGeometry geometry_;
  std::unique_ptr<Problem> pb_;
  std::shared_ptr<WorkDirLock> lock_;
  std::string write_error_;
  std::ostringstream discard_;
  std::ostream* human_ = &std::cout;
};

int SearchCommand::run(const std::vector<std::string>& given) {
  if (int s = parse(given); s != go_on) return s;
  if (int s = validate(); s != go_on) return s;
  if (int s = load_problem(); s != go_on) return s;
  if (int s = lock_work_dir(); s != go_on) return s;
  if (!worker_)
    if (int s = prepare_output_dir(out_dir_, "solution-", vm_.count("overwrite") > 0, resuming_,
                                   "search");
        s != go_on)
      return s;
  if (int s = create_or_resume_job(); s != go_on) return s;
  return search();
}

int SearchCommand::parse(const std::vector<std::string>& given) {
  args_ = given;
  resuming_ = resumes(given);
  if (resuming_ && !resume_args(given, &args_, &resumed_fingerprint_)) return exit_usage;
  desc_.add_options()("boundary", po::value(&file_)->required(), "the quad surface")(
      "max-hexes,H", po::value<std::string>()->required(), "at most this many hexahedra")(
      "max-interior-vertices,V", po::value<std::string>()->required(),
      "at most this many interior vertices")(
      "limit,n", po::value<std::string>()->default_value("0"), "stop after N solutions (0 = all)")(
      "output,o", po::value(&out_dir_), "write DIR/solution-000001.mesh, ...")(
      "overwrite", "with -o: remove the solution-* files already in DIR first (without it, such "
                   "a DIR is refused)")(
      "vtk", "also write each solution as .vtk")(
      "json", "last stdout line: one JSON object with the statistics")(
      "quiet,q", "no progress and no per-solution lines")(
      "work-dir", po::value(&work_dir_),
      "resumable: split into subproblems and record each finished one in DIR (thesis 4.1.3)")(
      "resume", po::value<std::string>(),
      "DIR: finish the job in DIR (hexcp search --resume DIR [run options])")(
      "mpi", "the subproblems over MPI ranks: mpirun -np N hexcp search --mpi ... (rank 0 is the "
             "master)");
  add_engine_options(desc_);
  add_rule_options(desc_, "none");
  add_untangle_options(desc_);
  pos_.add("boundary", 1);
  int status = 0;
  if (!app::parse("search", "BOUNDARY --max-hexes H --max-interior-vertices V [options]", args_,
                  desc_, pos_, vm_, &status))
    return status;
  return go_on;
}

int SearchCommand::validate() {
  mpi_ = vm_.count("mpi") > 0;
  worker_ = mpi_ && launcher_rank() != 0;  // an MPI worker reports nothing
  json_ = vm_.count("json") > 0;
  quiet_ = vm_.count("quiet") > 0 || worker_;
  vtk_ = vm_.count("vtk") > 0;
  human_ = worker_ ? &discard_ : json_ ? &std::cerr : &std::cout;
  auto bad = [](const char* why) {
    std::cerr << "hexcp search: " << why << "\n";
    return exit_usage;
  };
  if (!integer_in_range(vm_, "max-hexes", 0, max_limit, "search", &max_hexes_) ||
      !integer_in_range(vm_, "max-interior-vertices", 0, max_limit, "search", &max_interior_) ||
      !integer_in_range(vm_, "limit", 0LL, std::numeric_limits<long long>::max(), "search", &limit_) ||
      !read_rule_options(vm_, "search", &mo_) || !read_engine_options(vm_, "search", &so_) ||
      !geometry_.read(vm_, "search"))
    return exit_usage;
  so_.limit = static_cast<std::uint64_t>(limit_);
  if (quiet_) so_.progress_every_s = 0;
  so_.mpi = mpi_;
  so_.work_dir = work_dir_;
  if ((mpi_ || !work_dir_.empty()) && limit_ > 0)
    return bad("--limit cannot be used with --work-dir or --mpi (a journal records whole "
               "subproblems)");
  if ((mpi_ || !work_dir_.empty()) && so_.parallel == ParallelMode::GecodeStealing)
    return bad("--parallel gecode cannot be used with --work-dir or --mpi");
  if (mpi_ && !mpi_available())
    return bad("--mpi: this hexcp was built without MPI (install libboost-mpi-dev and "
               "openmpi-bin, then rebuild)");
  return go_on;
}

int SearchCommand::load_problem() {
  try {
    QuadMesh b = QuadMesh::from_data(read_mesh(file_));
    pb_ = std::make_unique<Problem>(std::move(b), Limits{max_hexes_, max_interior_}, mo_.label_bound());
    (void)resolve_rules(*pb_, mo_);
  } catch (const InputError& e) {
    std::cerr << "hexcp search: " << e.what() << "\n";
    return exit_usage;
  }
  if (!check_user_constraints(*pb_, mo_, "search")) return exit_usage;
  if (!worker_) {
    warn_unsound_rules(*pb_, mo_, "search");
    for (auto& o : pb_->obstructions())
      std::cerr << "hexcp search: " << file_ << ": no mesh exists: " << o << "\n";
  }
  return go_on;
}

/// The work directory belongs to this run from here on (search/work_dir.hpp);
/// a new job must not find another one there.
int SearchCommand::lock_work_dir() {
  if (work_dir_.empty() || worker_) return go_on;
  try {
    check_output_dir(work_dir_);
    std::error_code ec;
    std::filesystem::create_directories(work_dir_, ec);
    if (ec) throw std::runtime_error(work_dir_ + ": cannot create directory: " + ec.message());
    lock_ = WorkDirLock::acquire(work_dir_);
  } catch (const InputError& e) {
    std::cerr << "hexcp search: " << e.what() << "\n";
    return exit_usage;
  } catch (const std::exception& e) {
    std::cerr << "hexcp search: " << e.what() << "\n";
    return 1;
  }
  if (!resuming_ && has_job(work_dir_)) {
    std::cerr << "hexcp search: " << work_dir_ << " holds a job already: hexcp search --resume "
              << work_dir_ << " finishes it (or give another directory)\n";
    return exit_usage;
  }
  return go_on;
}

/// A new job is written to the work directory, with the size of its plan
/// (so that the plan does not depend on the threads of a later run); a
/// resumed one brings its fingerprint.
int SearchCommand::create_or_resume_job() {
  if (work_dir_.empty()) return go_on;
  if (resuming_ || worker_) {
    so_.fingerprint = resumed_fingerprint_;
    return go_on;
  }
  std::vector<std::string> extra;
  if (so_.subproblems == 0) {
    const unsigned workers = mpi_ ? static_cast<unsigned>(std::max(1, launcher_size() - 1))
                                  : resolved_threads(so_);
    so_.subproblems = split_target(so_, workers);
    extra = {"--subproblems", std::to_string(so_.subproblems)};
  }
  try {
    const po::parsed_options parsed =
        po::command_line_parser(args_).options(desc_).positional(pos_).run();
    so_.fingerprint = create_job(work_dir_, parsed, file_, extra).fingerprint;
  } catch (const std::exception& e) {
    std::cerr << "hexcp search: " << e.what() << "\n";
    return 1;
  }
  return go_on;
}

/// Writes each solution to DIR/solution-NNNNNN.mesh (and .vtk) as it is found.
SolutionCallback SearchCommand::solution_writer() {
  return [this](std::uint64_t i, const std::vector<Hex>& hexes, int interior) {
    ++seen_;
    const bool pinched = find_pinches(hexes, pb_->nb()).pinched();
    pinched_ += pinched;
    if (out_dir_.empty()) return true;
    try {
      std::string quality;
      MeshData m = geometry_.place(pb_->boundary(), hexes, pb_->nb() + interior, &quality);
      auto path = std::filesystem::path(out_dir_) / solution_name(i);
      write_mesh(path.string(), m);
      if (vtk_) write_mesh(std::filesystem::path(path).replace_extension(".vtk").string(), m);
      if (!quiet_ && !json_)
        std::cerr << "solution " << i << ": " << plural(hexes.size(), "hexahedron", "hexahedra")
                  << ", " << plural(interior, "interior vertex", "interior vertices") << " -> "
                  << path.string() << " (" << quality << (pinched ? "; PINCHED" : "") << ")\n";
    } catch (const std::exception& e) {
      write_error_ = e.what();
      return false;
    }
    return true;
  };
}

int SearchCommand::search() {
  SearchStats st;
  try {
    InterruptGuard guard;
    st = run_search(*pb_, mo_, so_, solution_writer(), print_progress);
  } catch (const InputError& e) {  // a work directory in use, a journal not of its plan
    std::cerr << "hexcp search: " << e.what() << "\n";
    return exit_usage;
  } catch (const std::invalid_argument& e) {
    std::cerr << "hexcp search: " << e.what() << "\n";
    return exit_usage;
  } catch (const std::exception& e) {
    std::cerr << "hexcp search: " << e.what() << "\n";
    return 1;
  }
  if (st.mpi_worker) return InterruptGuard::status();
  for (const std::string& w : st.warnings) std::cerr << "hexcp search: " << w << "\n";
  if (!write_error_.empty()) std::cerr << "hexcp search: " << write_error_ << "\n";
  report_text(st);
  if (json_) report_json(st);
  if (st.interrupted) return InterruptGuard::status();
  return write_error_.empty() && !geometry_.failed() ? 0 : 1;
}

void SearchCommand::report_text(const SearchStats& st) {
  std::ostream& human = *human_;
  human << (st.complete ? "complete" : st.interrupted ? "INTERRUPTED" : "stopped") << ": "
        << plural(st.solutions, "mesh", "meshes") << " with at most "
        << plural(max_hexes_, "hexahedron", "hexahedra") << " and "
        << plural(max_interior_, "interior vertex", "interior vertices")
        << (st.complete ? "" : " found so far (the search is not complete)") << "\n"
        << "  nodes " << st.nodes << ", failures " << st.failures << ", max depth "
        << st.max_depth << ", " << std::fixed << std::setprecision(3) << st.time_s << " s, "
        << (st.engine == "processes" || st.engine == "mpi"
                ? plural(st.threads, "worker process", "worker processes")
                : plural(st.threads, "thread", "threads"))
        << ", " << st.slots << " slots\n";
  human.unsetf(std::ios::floatfield);
  if (st.subproblems > 0 || !work_dir_.empty() || mpi_) {
    if (work_dir_.empty() && !mpi_)
      human << "  subproblems: " << st.subproblems << " (split search)";
    else
      human << "  subproblems: " << st.subproblems_done << " of " << st.subproblems << " done";
    if (st.subproblems_resumed) human << " (" << st.subproblems_resumed << " in earlier runs)";
    if (st.ranks) human << ", " << st.ranks << " MPI processes";
    human << "\n";
    if (!st.complete && !work_dir_.empty())
      human << "  hexcp search --resume " << work_dir_ << " finishes the search\n";
  }
  if (st.rules.breaks_symmetry())
    human << "  symmetry: the boundary's " << st.group_order << " automorphisms broken: "
          << plural(st.classes, "class", "classes") << " of meshes (each written once), "
          << st.representatives << " found before removing ties\n";
  human << geometry_.summary();
  if (pinched_)
    human << "  pinched: " << pinched_ << " of the " << plural(seen_, "mesh", "meshes")
          << " reported here (two groups of hexahedra meet only at a vertex or along an edge; "
             "the manifold rule is off)\n";
  if (st.min_hexes_found >= 0)
    human << "  smallest found: " << plural(st.min_hexes_found, "hexahedron", "hexahedra") << ", "
          << plural(st.min_interior_vertices_found, "interior vertex", "interior vertices") << "\n";
}

void SearchCommand::report_json(const SearchStats& st) const {
  Json j;
  j.unum("solutions", st.solutions)
      .boolean("complete", st.complete)
      .unum("nodes", st.nodes)
      .unum("failures", st.failures)
      .unum("max_depth", st.max_depth)
      .real("time_s", st.time_s)
      .num("threads", st.threads)
      .str("engine", st.engine)
      .num("max_hexes", max_hexes_)
      .num("max_interior_vertices", max_interior_)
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
      .str("work_dir", work_dir_)
      .strs("warnings", st.warnings)
      .raw("quality", geometry_.json())
      .unum("pinched", pinched_)
      .str("symmetry", st.rules.symmetry_name())
      .num("group_order", st.group_order)
      .unum("classes", st.classes)
      .unum("representatives", st.representatives)
      .nums("class_orbits", st.class_orbits)
      .unum("pinched_checked", seen_)
      .unum("state_copies", st.state_copies)
      .real("state_bytes_per_copy", st.state_bytes_per_copy)
      .boolean("interrupted", st.interrupted);
  std::cout << j.dump() << std::endl;
}

}  // namespace

int cmd_search(const std::vector<std::string>& given) {
  SearchCommand command;
  return command.run(given);
}

}  // namespace hexcp::app
