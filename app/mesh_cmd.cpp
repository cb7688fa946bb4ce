// hexcp — the command: mesh. One hexahedral mesh of a sphere, by quad
// flips finished from the table of small shellable boundaries (thesis
// 5.2.2); with a time limit, the smallest found in that time.
#include <chrono>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "app/commands.hpp"
#include "app/construct_run.hpp"
#include "app/json.hpp"
#include "app/search_options.hpp"
#include "app/shelling_common.hpp"
#include "mesh/error.hpp"
#include "mesh/io.hpp"
#include "simplify/cavity_simplify.hpp"
#include "shelling/mesh_search.hpp"
#include "shelling/shell_search.hpp"

namespace hexcp::app {

namespace {

struct MeshRun {
  std::string file, table_file, out_dir;
  bool json = false, quiet = false, overwrite = false;
  std::string weights, fallback;
  long long fallback_after = 0;  ///< checked, then opt.later_after
  bool construct = true;         ///< no mesh found: Erickson's construction
  double construct_after_s = 30; ///< with --time-limit 0: give the search this long
  shell::MeshSearchOptions opt;
  SimplifyOptions simplify;  ///< time_limit_s 0: no simplification
};

/// "SC,Q,F" into one region score; false if malformed.
bool parse_score(const std::string& text, shell::RegionScore* w) {
  int v[3];
  std::istringstream in(text);
  std::string part;
  for (int& x : v) {
    long long n = 0;
    if (!std::getline(in, part, ',') || !parse_integer(part, &n) || n < 0 || n > 10000) return false;
    x = static_cast<int>(n);
  }
  if (in.peek() != std::istringstream::traits_type::eof()) return false;
  *w = {v[0], v[1], v[2]};
  return true;
}

/// What --weights and --fallback take, for their error messages.
constexpr const char* kScoresSyntax = "one to 8 scores SC,Q,F of integers 0..10000, joined by '/'";

/// "SC,Q,F[/SC,Q,F...]" into scores (at most 8); false if malformed.
bool parse_weights(const std::string& text, std::vector<shell::RegionScore>* out) {
  std::vector<shell::RegionScore> scores;
  std::istringstream in(text);
  for (std::string one; std::getline(in, one, '/');) {
    shell::RegionScore w;
    if (!parse_score(one, &w)) return false;
    scores.push_back(w);
  }
  if (scores.empty() || scores.size() > 8 || text.back() == '/') return false;
  *out = scores;
  return true;
}

/// The numeric options, each in its range; false with a message.
bool read_mesh_numbers(const po::variables_map& vm, MeshRun* r) {
  shell::CompletionOptions& c = r->opt.completion;
  return seconds_option(vm, "time-limit", "mesh", &r->opt.time_limit_s, "stop at the first") &&
         integer_in_range(vm, "max-hexes", 0, max_limit, "mesh", &r->opt.max_hexes, "0: any") &&
         integer_in_range(vm, "max-flips", 1, 4000, "mesh", &r->opt.max_flips) &&
         integer_in_range(vm, "descent-budget", 0, max_limit, "mesh", &c.descent_budget) &&
         integer_in_range(vm, "descent-slack", 0, 64, "mesh", &c.descent_slack) &&
         integer_in_range(vm, "fallback-after", 0LL, std::numeric_limits<long long>::max(), "mesh",
                          &r->fallback_after) &&
         seconds_option(vm, "simplify", "mesh", &r->simplify.time_limit_s, "no simplification") &&
         integer_in_range(vm, "cavity-size", 2, 30, "mesh", &r->simplify.max_cavity) &&
         seconds_option(vm, "cavity-time", "mesh", &r->simplify.cavity_time_s, "") &&
         seconds_option(vm, "construct-after", "mesh", &r->construct_after_s, "wait for the search");
}

/// The options' ranges (and the weights parsed); false with a message.
bool valid_mesh_options(const po::variables_map& vm, MeshRun* r) {
  if (!read_mesh_numbers(vm, r)) return false;
  if (!parse_weights(r->weights, &r->opt.scores)) {
    std::cerr << "hexcp mesh: --weights takes " << kScoresSyntax << " (got '" << r->weights << "')\n";
    return false;
  }
  r->opt.later_after = static_cast<std::uint64_t>(r->fallback_after);
  if (r->fallback != "none" && !parse_weights(r->fallback, &r->opt.later_scores)) {
    std::cerr << "hexcp mesh: --fallback takes 'none' or " << kScoresSyntax << " (got '" << r->fallback << "')\n";
    return false;
  }
  return true;
}

bool parse_mesh(const std::vector<std::string>& args, MeshRun* r, int* status) {
  po::options_description desc("options");
  desc.add_options()("boundary", po::value(&r->file)->required(), "the quad surface (a sphere)")(
      "table", po::value(&r->table_file), "the table of small shellable boundaries (hexcp table build)")(
      "time-limit", po::value<std::string>()->default_value("0"),
      "keep the smallest mesh found in S seconds (0: stop at the first)")(
      "max-hexes,H", po::value<std::string>()->default_value("0"),
      "only meshes with fewer hexahedra (0: any)")(
      "max-flips", po::value<std::string>()->default_value("80"), "flips of the search at most (1..4000)")(
      "descent-budget", po::value<std::string>()->default_value("200"),
      "regions a descent may visit when a stored shelling does not fit")(
      "descent-slack", po::value<std::string>()->default_value("2"),
      "hexahedra a descent may use beyond the stored shelling's (0..64)")(
      "weights", po::value(&r->weights)->default_value("0,1,0"),
      "SC,Q,F: a region's score is SC per self-crossing quad + Q per quad + F per flip, smallest "
      "first; several scores joined by '/' keep one queue each and share the time")(
      "fallback", po::value(&r->fallback)->default_value("100,1,0"),
      "scores (as --weights) added when --fallback-after regions have been expanded without a mesh: the "
      "search then starts again from the boundary, one queue per score; or 'none'")(
      "fallback-after", po::value<std::string>()->default_value("20000"),
      "regions expanded without a mesh before the search starts again with the --fallback scores")(
      "simplify", po::value<std::string>()->default_value("0"),
      "then remesh cavities of the best mesh with fewer hexahedra for S seconds (thesis 4.2; 0: no)")(
      "cavity-size", po::value<std::string>()->default_value("14"),
      "with --simplify: hexahedra per cavity at most (2..30; hexcp simplify has every option)")(
      "cavity-time", po::value<std::string>()->default_value("0.5"),
      "with --simplify: seconds of exhaustive search per cavity at most (above 0)")(
      "construct-after", po::value<std::string>()->default_value("30"),
      "with --time-limit 0: if the search has found no mesh in S seconds, stop it and construct one "
      "(hexcp construct; 0: wait for the search)")(
      "no-construct", "when the search finds no mesh, do not fall back to Erickson's construction")(
      "output,o", po::value(&r->out_dir), "write each better mesh to DIR/mesh.mesh")(
      "overwrite", "with -o: remove a mesh.mesh already in DIR first")(
      "json", "last stdout line: one JSON object with the statistics")(
      "quiet,q", "no progress and no per-mesh lines");
  po::positional_options_description pos;
  pos.add("boundary", 1);
  po::variables_map vm;
  if (!parse("mesh", "BOUNDARY [--table FILE] [--time-limit S] [-o DIR] [--json]", args, desc, pos,
             vm, status))
    return false;
  if (!valid_mesh_options(vm, r)) {
    *status = exit_usage;
    return false;
  }
  r->json = vm.count("json") > 0;
  r->quiet = vm.count("quiet") > 0;
  r->overwrite = vm.count("overwrite") > 0;
  r->construct = vm.count("no-construct") == 0;
  if (r->construct && r->opt.time_limit_s <= 0) r->opt.give_up_s = r->construct_after_s;
  return true;
}

/// Remeshes cavities of the best mesh (thesis 4.2); each better mesh goes
/// to on_found (checked, written, reported) as the search's do.
/// (The times reported count from the start of the search, which took t0.)
SimplifyStats simplify_best(const MeshRun& r, const QuadMesh& boundary, const shell::MeshFound& best,
                            double t0, const std::function<void(const shell::MeshFound&)>& on_found) {
  SimplifyOptions o = r.simplify;
  o.interrupt = InterruptGuard::flag();
  o.progress_every_s = r.quiet ? 0 : 5;
  const auto start = std::chrono::steady_clock::now();
  SimplifyStats s;
  auto better = [&](const SimplifyMesh& b, const SimplifyStep&) {
    shell::MeshFound m;
    m.hexes = b.hexes;
    m.num_vertices = b.num_vertices;
    m.time_s = t0 + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    on_found(m);
  };
  simplify_mesh(boundary, SimplifyMesh{best.hexes, best.num_vertices, {}}, o, &s, better, [&](const SimplifyStats& p) {
    std::cerr << "  " << std::fixed << std::setprecision(0) << t0 + p.time_s << " s: simplifying, "
              << plural(p.hexes_after, "hexahedron", "hexahedra") << ", " << p.replaced << " of " << p.spheres
              << " cavities remeshed\n";
  });
  return s;
}

void report_simplified(const SimplifyStats& s, std::ostream& human, int nb, Json* j) {
  human << "simplified: " << plural(s.hexes_after, "hexahedron", "hexahedra") << ", "
        << plural(s.vertices_after - nb, "interior vertex", "interior vertices") << " (from "
        << s.hexes_before << "; " << s.replaced << " of " << s.spheres << " cavities bounded by a sphere "
        << "remeshed, " << s.cavities << " selected, " << std::fixed << std::setprecision(1) << s.time_s
        << " s)\n";
  human.unsetf(std::ios::floatfield);
  if (!j) return;
  j->num("simplified_hexes", s.hexes_after)
      .num("simplified_interior_vertices", s.vertices_after - nb)
      .unum("cavities", s.cavities)
      .unum("cavities_remeshed", s.replaced)
      .real("simplify_s", s.time_s);
}

/// No mesh found: Erickson's construction (hexcp construct), checked and
/// written to DIR/mesh.mesh; *error says why not.
std::unique_ptr<ConstructRun> construct_fallback(const MeshRun& r, const QuadMesh& boundary, std::string* error) {
  const construct::TemplateSet templates = construct::TemplateSet::builtin();
  ConstructRunOptions o;
  o.family = templates.smaller_family();
  auto c = std::make_unique<ConstructRun>(run_construct(boundary, templates, o));
  if (c->error.empty() && r.opt.max_hexes > 0 && c->stats.hexes >= r.opt.max_hexes)
    c->error = "the construction has " + std::to_string(c->stats.hexes) + " hexahedra, not fewer than --max-hexes " +
               std::to_string(r.opt.max_hexes) + ": not written";
  if (!c->error.empty()) {
    *error = c->error;
    return c;
  }
  try {
    if (!r.out_dir.empty()) write_mesh((std::filesystem::path(r.out_dir) / "mesh.mesh").string(), c->mesh);
  } catch (const std::exception& e) {
    *error = e.what();
  }
  return c;
}

void report_mesh(const MeshRun& r, const shell::MeshSearchStats& st, const SimplifyStats& simplified,
                 const ConstructRun* constructed, std::ostream& human, const std::string& error, int nb) {
  const shell::MeshFound* best = st.found.empty() ? nullptr : &st.found.back();
  if (best)
    human << (st.interrupted ? "INTERRUPTED; " : "") << "mesh: "
          << plural(best->hexes.size(), "hexahedron", "hexahedra") << " (" << best->search_hexes
          << " by flips, " << best->buffer_hexes << " in a buffer layer, " << best->table_hexes
          << " from the table), " << plural(best->num_vertices - nb, "interior vertex", "interior vertices")
          << ", found after " << std::fixed << std::setprecision(2) << best->time_s
          << " s\n";
  else if (!constructed)
    human << (st.interrupted ? "INTERRUPTED: " : "") << "no mesh found"
          << (st.exhausted ? " (the search ran out of regions)" : "") << "\n";
  if (constructed) {
    human << "no mesh by the search in " << std::fixed << std::setprecision(1) << st.time_s
          << " s: constructed one instead (Erickson's construction, hexcp construct)\n";
    report_construct(*constructed, human);
  }
  if (st.restarted_after >= 0)
    human << "  no mesh after " << st.restarted_after
          << " regions expanded: searched again from the boundary with the --fallback scores added\n";
  human << "  " << st.expanded << " regions expanded, " << st.nodes << " kept, " << st.lookups
        << " table lookups, " << plural(st.hits, "hit", "hits") << " (" << st.direct << " finished directly, "
        << st.buffered << " through a buffer layer), " << st.time_s << " s\n";
  human.unsetf(std::ios::floatfield);
  const bool simplify = simplified.hexes_before > 0;
  if (simplify && !r.json) report_simplified(simplified, human, nb, nullptr);
  if (!error.empty()) std::cerr << "hexcp mesh: " << error << "\n";
  if (!r.json) return;
  Json j;
  if (simplify) report_simplified(simplified, human, nb, &j);
  j.boolean("found", best != nullptr || (constructed && constructed->error.empty()))
      .boolean("constructed", constructed != nullptr);
  if (constructed) j.object("construction", construct_json(*constructed));
  if (constructed && constructed->error.empty())
    j.num("hexes", constructed->stats.hexes)
        .num("interior_vertices", constructed->stats.vertices - nb);
  if (best)
    j.num("hexes", static_cast<long long>(best->hexes.size()))
        .num("interior_vertices", best->num_vertices - nb)
        .num("search_hexes", best->search_hexes)
        .num("buffer_hexes", best->buffer_hexes)
        .num("table_hexes", best->table_hexes)
        .real("found_after_s", best->time_s);
  j.unum("improvements", st.found.size())
      .unum("expanded", st.expanded)
      .unum("nodes", st.nodes)
      .unum("lookups", st.lookups)
      .unum("hits", st.hits)
      .boolean("interrupted", st.interrupted)
      .num_or_null("fallback_started_after", st.restarted_after)
      .real("time_s", st.time_s)
      .str("table", r.table_file)
      .str("output", r.out_dir);
  std::cout << j.dump() << std::endl;
}

}  // namespace

int cmd_mesh(const std::vector<std::string>& args) {
  MeshRun r;
  int status = 0;
  if (!parse_mesh(args, &r, &status)) return status;
  std::ostream& human = r.json ? std::cerr : std::cout;
  QuadMesh boundary;
  std::unique_ptr<shell::ShellTable> table;
  try {
    boundary = QuadMesh::from_data(read_mesh(r.file));
    shell::require_even_sphere(boundary);
    if (!r.table_file.empty())
      table = std::make_unique<shell::ShellTable>(shell::ShellTable::open(r.table_file));
  } catch (const InputError& e) {
    std::cerr << "hexcp mesh: " << e.what() << "\n";
    return exit_usage;
  }
  if (int s = prepare_output_dir(r.out_dir, "mesh.mesh", r.overwrite, false, "mesh"); s >= 0) return s;
  r.opt.table = table.get();
  std::string error;
  auto on_found = [&](const shell::MeshFound& m) {
    std::string why;
    if (!valid_ball_mesh(boundary, m.hexes, m.num_vertices, &why)) {
      error = "a mesh found failed its check (" + why + "); please report it";
      return;
    }
    if (!r.out_dir.empty() &&
        !write_mesh_checked_before(boundary, m.hexes, m.num_vertices,
                                   (std::filesystem::path(r.out_dir) / "mesh.mesh").string(), &why))
      error = why;
    if (!r.quiet && !r.json)
      std::cerr << "  " << std::fixed << std::setprecision(2) << m.time_s << " s: a mesh of "
                << plural(m.hexes.size(), "hexahedron", "hexahedra") << "\n";
  };
  InterruptGuard guard;
  r.opt.interrupt = InterruptGuard::flag();
  r.opt.progress_every_s = r.quiet ? 0 : 5;
  const shell::MeshSearchStats st = shell::find_mesh(boundary, r.opt, on_found, [](const shell::MeshProgress& p) {
    std::cerr << "  " << std::fixed << std::setprecision(0) << p.time_s << " s: " << p.expanded
              << " regions expanded, " << p.hits << " table hits, best " << p.best_hexes << "; next: ";
    if (p.self_crossings >= 0) std::cerr << p.self_crossings << " self-crossings, ";
    std::cerr << p.quads << " quads, " << p.flips << " flips\n";
  });
  SimplifyStats simplified;
  if (!st.found.empty() && !st.interrupted && r.simplify.time_limit_s > 0)
    simplified = simplify_best(r, boundary, st.found.back(), st.time_s, on_found);
  std::unique_ptr<ConstructRun> constructed;
  if (st.found.empty() && !st.interrupted && r.construct) constructed = construct_fallback(r, boundary, &error);
  report_mesh(r, st, simplified, constructed.get(), human, error, boundary.num_vertices());
  if (st.interrupted || simplified.interrupted) return InterruptGuard::status();
  if (!error.empty()) return 1;
  return st.found.empty() && !constructed ? 1 : 0;
}

}  // namespace hexcp::app
