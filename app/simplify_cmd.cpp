// hexcp — the command: simplify. A smaller mesh with the same boundary, by
// remeshing cavities with the exhaustive search (and, with --table, the
// shelling search) (thesis 4.2, Table 6.1;
// simplify/cavity_simplify.hpp): parse, read and check, simplify (each
// better mesh checked and written at once, so that Ctrl-C or a kill keeps
// the best), report the steps as Table 6.1's rows.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <thread>

#include "app/commands.hpp"
#include "app/geometry.hpp"
#include "app/json.hpp"
#include "app/options.hpp"
#include "app/search_options.hpp"
#include "mesh/ball_test.hpp"
#include "mesh/error.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/io.hpp"
#include "mesh/topology.hpp"
#include "shelling/table.hpp"
#include "simplify/cavity_simplify.hpp"

namespace hexcp::app {

namespace {

struct SimplifyArgs {
  std::string boundary_file, mesh_file, out, table_file;
  SimplifyOptions opt;
  bool json = false, quiet = false;
  int ball_max_hexes = 500;
};

/// "MIN..MAX" (or "N": both) into two integers 2..60.
bool parse_sizes(const std::string& text, int* lo, int* hi) {
  const std::size_t dots = text.find("..");
  long long a = 0, b = 0;
  if (dots == std::string::npos) {
    if (!parse_integer(text, &a)) return false;
    b = a;
  } else if (!parse_integer(text.substr(0, dots), &a) || !parse_integer(text.substr(dots + 2), &b)) {
    return false;
  }
  if (a < 2 || b < a || b > 60) return false;
  *lo = static_cast<int>(a);
  *hi = static_cast<int>(b);
  return true;
}

/// "3,7-9" into 0-based hexahedra 2, 6, 7, 8 (sorted, each once).
bool parse_hex_list(const std::string& text, std::vector<int>* out) {
  std::istringstream in(text);
  std::string part;
  out->clear();
  while (std::getline(in, part, ',')) {
    const std::size_t dash = part.find('-');
    long long a = 0, b = 0;
    if (!parse_integer(part.substr(0, dash), &a)) return false;
    b = a;
    if (dash != std::string::npos && !parse_integer(part.substr(dash + 1), &b)) return false;
    if (a < 1 || b < a || b > max_limit) return false;
    for (long long k = a; k <= b; ++k) out->push_back(static_cast<int>(k - 1));
  }
  std::sort(out->begin(), out->end());
  out->erase(std::unique(out->begin(), out->end()), out->end());
  return !out->empty();
}

bool parse_geometry(const std::string& g, SimplifyGeometry* out) {
  if (g == "keep") *out = SimplifyGeometry::Keep;
  else if (g == "untangle") *out = SimplifyGeometry::Untangle;
  else if (g == "none") *out = SimplifyGeometry::None;
  else return false;
  return true;
}

/// -t: 0 for one worker per core, else 1..64 per core.
bool threads_option(const po::variables_map& vm, int* out) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (!integer_in_range(vm, "threads", 0, 64 * cores, "simplify", out)) return false;
  if (*out == 0) *out = cores;
  return true;
}

/// The options of hexcp simplify; the texts that need parsing go to the
/// strings given.
void describe(po::options_description& desc, SimplifyArgs* a, std::string* sizes, std::string* geometry) {
  desc.add_options()("boundary", po::value(&a->boundary_file)->required(), "the quad surface")(
      "mesh", po::value(&a->mesh_file)->required(), "a valid hexahedral mesh of it (.mesh)")(
      "output,o", po::value(&a->out)->required(), "the simplified mesh (.mesh or .vtk), rewritten at each step")(
      "time-limit", po::value<std::string>()->default_value("60"), "seconds for the whole run")(
      "seed", po::value<std::string>()->default_value("1"), "the random cavities' seed")(
      "cavity-size", po::value(sizes)->default_value("4..14"),
      "hexahedra per cavity, MIN..MAX (2..60): from MIN up while nothing improves")(
      "cavity-time", po::value<std::string>()->default_value("0.5"), "seconds of search per cavity at most")(
      "vertex-slack", po::value<std::string>()->default_value("-1"),
      "remeshings have at most the cavity's interior vertices plus this (-1, the thesis's: fewer; more "
      "searches more and slower)")(
      "parity-change", "also search remeshings of |C| - 1 hexahedra (rare; the thesis searches |C| - 2)")(
      "min-interior", po::value<std::string>()->default_value("1"),
      "search only cavities with at least this many interior vertices (the thesis: 4)")(
      "cavity", po::value<std::string>(),
      "remesh this cavity only, once: hexahedra (1-based) as a list of K or K-L ranges, e.g. 3,7-9")(
      "table", po::value(&a->table_file),
      "a table of shellable boundaries (hexcp table build): cavities the exhaustive search does not remesh are "
      "tried by the shelling search too (thesis 5.2), with the same context")(
      "shelling-time", po::value<std::string>()->default_value("0.5"),
      "with --table: seconds of shelling search per cavity at most")(
      "no-context", "search each cavity without the rest of the mesh, and refuse what does not fit once put "
                    "back (for measuring the context; counted as context_failures)")(
      "stop-at", po::value<std::string>()->default_value("1"), "stop at this many hexahedra or fewer")(
      "geometry", po::value(geometry)->default_value("keep"),
      "keep (every step untangled, undone if that fails; the input must be valid), untangle (the result "
      "untangled at the end) or none (combinatorial only)")(
      "step-untangle-time", po::value<std::string>()->default_value("5"),
      "keep: seconds of untangling per step at most")(
      "min-quality", po::value<std::string>()->default_value("0"),
      "keep: undo a step whose mesh's minimum scaled Jacobian would fall below this (0: valid is enough)")(
      "ball-max-hexes", po::value<std::string>()->default_value("500"),
      "run the ball test (Regina) on the input and the result only up to this many hexahedra (slow beyond)")(
      "threads,t", po::value<std::string>()->default_value("1"),
      "workers, each searching its own cavity (0: one per core)")(
      "quiet,q", "no progress on stderr")("json", "last stdout line: one JSON object with the figures and steps");
}

bool parse_simplify(const std::vector<std::string>& args, SimplifyArgs* a, int* status) {
  po::options_description desc("options");
  std::string sizes, geometry;
  describe(desc, a, &sizes, &geometry);
  po::positional_options_description pos;
  pos.add("boundary", 1).add("mesh", 1);
  po::variables_map vm;
  if (!parse("simplify", "BOUNDARY MESH -o OUT [--time-limit S] [--seed N] [--cavity-size MIN..MAX] [--json]",
             args, desc, pos, vm, status))
    return false;
  *status = exit_usage;
  if (!parse_sizes(sizes, &a->opt.min_cavity, &a->opt.max_cavity)) {
    std::cerr << "hexcp simplify: --cavity-size is MIN..MAX with 2 <= MIN <= MAX <= 60, not '" << sizes << "'\n";
    return false;
  }
  if (!parse_geometry(geometry, &a->opt.geometry)) {
    std::cerr << "hexcp simplify: --geometry is keep, untangle or none, not '" << geometry << "'\n";
    return false;
  }
  long long seed = 1;
  if (!integer_in_range(vm, "seed", 0, std::numeric_limits<long long>::max(), "simplify", &seed)) return false;
  a->opt.seed = static_cast<std::uint64_t>(seed);
  if (vm.count("cavity") && !parse_hex_list(vm["cavity"].as<std::string>(), &a->opt.cavity)) {
    std::cerr << "hexcp simplify: --cavity is a list of hexahedra K or ranges K-L (1-based, K <= L), not '"
              << vm["cavity"].as<std::string>() << "'\n";
    return false;
  }
  a->opt.parity_change = vm.count("parity-change") > 0;
  a->opt.context = vm.count("no-context") == 0;
  a->json = vm.count("json") > 0;
  a->quiet = vm.count("quiet") > 0;
  return seconds_option(vm, "time-limit", "simplify", &a->opt.time_limit_s, "no simplification") &&
         seconds_option(vm, "cavity-time", "simplify", &a->opt.cavity_time_s, "") &&
         seconds_option(vm, "shelling-time", "simplify", &a->opt.shelling_time_s, "") &&
         seconds_option(vm, "step-untangle-time", "simplify", &a->opt.step_geometry_s, "") &&
         real_in_range(vm, "min-quality", 0, 1, "simplify", &a->opt.min_quality, "a scaled Jacobian") &&
         integer_in_range(vm, "vertex-slack", -1, 64, "simplify", &a->opt.vertex_slack) &&
         threads_option(vm, &a->opt.threads) &&
         integer_in_range(vm, "ball-max-hexes", 0, max_limit, "simplify", &a->ball_max_hexes) &&
         integer_in_range(vm, "min-interior", 1, max_limit, "simplify", &a->opt.min_interior) &&
         integer_in_range(vm, "stop-at", 1, max_limit, "simplify", &a->opt.stop_at);
}

/// The boundary and a valid mesh of it (reordered if mirrored); with Keep,
/// its geometry valid. Throws InputError naming the file.
SimplifyMesh read_input(const SimplifyArgs& a, QuadMesh* boundary, bool* mirrored) {
  *boundary = QuadMesh::from_data(read_mesh(a.boundary_file));
  MeshData d = read_mesh(a.mesh_file);
  const int nv = static_cast<int>(d.points.size());
  const HexMeshReport r = check_hex_mesh(*boundary, d.hexes, nv, 1);
  if (!r.valid)
    throw InputError(a.mesh_file + ": not a valid mesh of " + a.boundary_file + ": " +
                     (r.failures.empty() ? "no hexahedra" : r.failures.front()) + " (hexcp check lists every failure)");
  if (static_cast<int>(d.hexes.size()) <= a.ball_max_hexes &&
      regina_is_ball(d.hexes, nv) == BallAnswer::NotBall)
    throw InputError(a.mesh_file + ": not a mesh of the 3-ball (Regina)");
  *mirrored = r.mirrored;
  if (r.mirrored)
    for (Hex& h : d.hexes) h = {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]};
  // The boundary's points are BOUNDARY's (to the bit) from here on.
  for (int v = 0; v < boundary->num_vertices(); ++v) d.points[v] = boundary->points()[v];
  if (a.opt.geometry == SimplifyGeometry::Keep) {
    const QualityReport q = mesh_quality(d.points, d.hexes, 1);
    if (!q.valid()) {
      const int k = q.worst.empty() ? 0 : q.worst[0].hex;
      std::ostringstream m;
      m << where(a.mesh_file, k < static_cast<int>(d.hex_line.size()) ? d.hex_line[k] : 0) << "hexahedron "
        << k + 1 << " has scaled Jacobian " << (q.worst.empty() ? 0.0 : q.worst[0].scaled_jacobian)
        << ": --geometry keep needs a mesh whose every hexahedron is valid (hexcp untangle it first, or "
           "use --geometry untangle or none)";
      throw InputError(m.str());
    }
  }
  for (int k : a.opt.cavity)
    if (k >= static_cast<int>(d.hexes.size()))
      throw InputError("--cavity: hexahedron " + std::to_string(k + 1) + " is not in " + a.mesh_file + " (" +
                       std::to_string(d.hexes.size()) + " hexahedra)");
  return SimplifyMesh{d.hexes, nv, d.points};
}

void print_step(const SimplifyStep& s, std::ostream& out) {
  out << std::setw(6) << s.mesh_hexes << std::setw(7) << s.mesh_vertices << " | " << std::setw(5)
      << s.cavity_hexes << std::setw(6) << s.cavity_vertices << std::setw(6) << s.cavity_quads << " | "
      << std::setw(5) << s.remeshed_hexes << std::setw(6) << s.remeshed_vertices << " | " << std::setw(6)
      << s.mesh_hexes - s.cavity_hexes + s.remeshed_hexes << std::setw(7)
      << s.mesh_vertices - s.cavity_vertices + s.remeshed_vertices << " | " << std::setw(10) << s.seed
      << std::setw(9) << s.engine
      << std::fixed << std::setprecision(2) << std::setw(8) << s.search_s << std::setw(8) << s.at_s;
  if (s.min_quality > -2) out << std::setprecision(3) << std::setw(8) << s.min_quality;
  out << "\n";
  out.unsetf(std::ios::floatfield);
}

Json step_json(const SimplifyStep& s) {
  Json j;
  j.num("mesh_hexes", s.mesh_hexes).num("mesh_vertices", s.mesh_vertices)
      .num("cavity_hexes", s.cavity_hexes).num("cavity_vertices", s.cavity_vertices)
      .num("cavity_quads", s.cavity_quads).num("remeshed_hexes", s.remeshed_hexes)
      .num("remeshed_vertices", s.remeshed_vertices)
      .num("new_hexes", s.mesh_hexes - s.cavity_hexes + s.remeshed_hexes)
      .num("new_vertices", s.mesh_vertices - s.cavity_vertices + s.remeshed_vertices)
      .str("seed", s.seed).str("engine", s.engine).unum("nodes", s.nodes).real("search_s", s.search_s)
      .real("geometry_s", s.geometry_s).real("at_s", s.at_s);
  if (s.min_quality > -2) j.real("min_scaled_jacobian", s.min_quality);
  else j.null("min_scaled_jacobian");
  return j;
}

const char* geometry_name(SimplifyGeometry g) {
  return g == SimplifyGeometry::Keep ? "keep" : g == SimplifyGeometry::Untangle ? "untangle" : "none";
}

void report(const SimplifyArgs& a, const SimplifyStats& st, int nb, const std::string& ball,
            const std::string& error) {
  std::ostream& human = a.json ? std::cerr : std::cout;
  if (!st.steps.empty()) {
    human << "  mesh (hex vert) | cavity (hex vert quads) | remeshed (hex vert) | new mesh (hex vert) |"
             "       seed   engine search_s    at_s"
          << (a.opt.geometry == SimplifyGeometry::Keep ? "  min SJ" : "") << "\n";
    for (const SimplifyStep& s : st.steps) print_step(s, human);
  }
  human << (st.interrupted ? "INTERRUPTED; " : "") << "simplified: " << st.hexes_before << " -> "
        << plural(st.hexes_after, "hexahedron", "hexahedra") << ", "
        << plural(st.vertices_after - nb, "interior vertex", "interior vertices") << "; " << st.replaced
        << " cavities remeshed of " << st.spheres << " searched (" << st.exhausted << " without a smaller mesh, "
        << st.timed_out << " out of time, " << st.undone << " undone), " << st.cavities << " selected, "
        << std::fixed << std::setprecision(1) << st.time_s << " s\n";
  human.unsetf(std::ios::floatfield);
  human << "  a 3-ball: " << ball << "\n";
  if (a.opt.geometry != SimplifyGeometry::None)
    human << "  geometry (" << geometry_name(a.opt.geometry) << "): " << quality_text(st.quality)
          << (st.geometry_valid ? "" : "; NOT VALID") << "\n";
  if (!error.empty()) std::cerr << "hexcp simplify: " << error << "\n";
  if (!a.json) return;
  std::string steps = "[";
  for (std::size_t i = 0; i < st.steps.size(); ++i) steps += (i ? "," : "") + step_json(st.steps[i]).dump();
  Json j;
  j.str("boundary", a.boundary_file).str("mesh", a.mesh_file).str("output", error.empty() ? a.out : "")
      .num("hexes_before", st.hexes_before).num("hexes", st.hexes_after)
      .num("interior_vertices", st.vertices_after - nb).unum("cavities", st.cavities)
      .unum("searched", st.spheres).unum("exhausted", st.exhausted).unum("timed_out", st.timed_out)
      .unum("replaced", st.replaced).unum("by_shelling", st.by_shelling).unum("undone", st.undone).unum("stale", st.stale).unum("repeated", st.repeated)
      .unum("not_balls", st.not_balls).unum("context_failures", st.context_failures).unum("nodes", st.nodes)
      .real("search_s", st.search_s).num("largest_cavity", st.largest_cavity).str("geometry", geometry_name(a.opt.geometry))
      .boolean("geometry_valid", st.geometry_valid).unum("seed", a.opt.seed)
      .boolean("interrupted", st.interrupted).str("ball", ball).real("time_s", st.time_s).raw("steps", steps + "]");
  if (a.opt.geometry != SimplifyGeometry::None) j.object("quality", quality_json(st.quality));
  std::cout << j.dump() << std::endl;
}

/// Writes a mesh after checking it (check_hex_mesh). It is a ball when
/// the input was: each step glues a ball (the cavity's remeshing, tested)
/// along a sphere into the ball that remains; the ball test of the whole
/// mesh is run on the input and the result (ball_checked), up to
/// --ball-max-hexes.
bool write_checked(const SimplifyArgs& a, const QuadMesh& b, const SimplifyMesh& m, std::string* error) {
  const HexMeshReport r = check_hex_mesh(b, m.hexes, m.num_vertices, 1);
  if (!r.valid) {
    *error = "a simplified mesh failed its check (" + (r.failures.empty() ? std::string("no hexahedra") : r.failures[0]) +
             "); not written; please report it";
    return false;
  }
  try {
    write_mesh(a.out, MeshData{a.mesh_file, m.points, b.quads(), m.hexes, {}, {}, {}});
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
  return true;
}

/// The result's ball test: "yes", "no" (then *error says so), "unknown"
/// (a build without Regina) or "not tested (N hexahedra > ...)".
std::string ball_verdict(const SimplifyArgs& a, const SimplifyMesh& m, std::string* error) {
  if (static_cast<int>(m.hexes.size()) > a.ball_max_hexes)
    return "not tested (" + std::to_string(m.hexes.size()) + " hexahedra > --ball-max-hexes)";
  std::string why;
  switch (regina_is_ball(m.hexes, m.num_vertices, &why)) {
    case BallAnswer::Ball: return "yes";
    case BallAnswer::Unknown: return "unknown (" + why + ")";
    case BallAnswer::NotBall: break;
  }
  if (error->empty()) *error = "the result is not a ball (" + why + "); please report it";
  return "no";
}

}  // namespace

int cmd_simplify(const std::vector<std::string>& args) {
  SimplifyArgs a;
  int status = 0;
  if (!parse_simplify(args, &a, &status)) return status;
  QuadMesh boundary;
  SimplifyMesh input;
  bool mirrored = false;
  try {
    check_output_file(a.out);
    if (const MeshFormat f = format_of(a.out); f != MeshFormat::Medit && f != MeshFormat::Vtk)
      throw InputError(a.out + ": simplify writes .mesh or .vtk");
    input = read_input(a, &boundary, &mirrored);
  } catch (const std::exception& e) {
    std::cerr << "hexcp simplify: " << e.what() << "\n";
    return exit_usage;
  }
  if (mirrored && !a.quiet)
    std::cerr << "hexcp simplify: the mesh is mirrored: every hexahedron reordered (v5..v8, v1..v4)\n";
  std::unique_ptr<shell::ShellTable> table;
  try {
    if (!a.table_file.empty()) table = std::make_unique<shell::ShellTable>(shell::ShellTable::open(a.table_file));
  } catch (const std::exception& e) {
    std::cerr << "hexcp simplify: " << e.what() << "\n";
    return exit_usage;
  }
  a.opt.table = table.get();
  InterruptGuard guard;
  a.opt.interrupt = InterruptGuard::flag();
  a.opt.progress_every_s = a.quiet ? 0 : 5;
  std::string error;
  SimplifyStats st;
  const SimplifyMesh out = simplify_mesh(
      boundary, input, a.opt, &st,
      [&](const SimplifyMesh& m, const SimplifyStep& s) {
        if (error.empty()) write_checked(a, boundary, m, &error);
        if (!a.quiet)
          std::cerr << "  " << std::fixed << std::setprecision(1) << s.at_s << " s: "
                    << plural(m.hexes.size(), "hexahedron", "hexahedra") << " (a cavity of " << s.cavity_hexes
                    << " remeshed with " << s.remeshed_hexes << ")\n";
      },
      [&](const SimplifyStats& p) {
        std::cerr << "  " << std::fixed << std::setprecision(0) << p.time_s << " s: "
                  << plural(p.hexes_after, "hexahedron", "hexahedra") << ", " << p.replaced << " of " << p.spheres
                  << " cavities remeshed, " << p.nodes << " nodes\n";
      });
  // The last write holds the result; the input itself when nothing improved, and the untangled points.
  if (error.empty() && (st.replaced == 0 || a.opt.geometry == SimplifyGeometry::Untangle))
    write_checked(a, boundary, out, &error);
  const std::string ball = ball_verdict(a, out, &error);
  report(a, st, boundary.num_vertices(), ball, error);
  if (st.interrupted) return InterruptGuard::status();
  if (!error.empty()) return 1;
  return a.opt.geometry == SimplifyGeometry::None || st.geometry_valid ? 0 : 1;
}

}  // namespace hexcp::app
