// hexcp — the command: bound. Exhaustive searches level by level (thesis
// 4.1.4): "no mesh with at most k interior vertices (or hexahedra)". In
// steps: read and check the arguments, load the boundary, prepare the
// output directory, then per level: search, judge each mesh found, report;
// then the summary.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>

#include "app/commands.hpp"
#include "app/geometry.hpp"
#include "app/json.hpp"
#include "app/search_options.hpp"
#include "mesh/ball_test.hpp"
#include "mesh/error.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/io.hpp"
#include "mesh/topology.hpp"
#include "search/classes.hpp"

namespace hexcp::app {

namespace {

constexpr int go_on = -1;  ///< a step's "no exit yet"

enum class Verdict { None, Ball, Undecided };

/// Each mesh found is tested for being a ball (the invariants are
/// necessary, not sufficient: thesis 4.1.4). Shown a ball (by shelling, or
/// by Regina): the level is the minimum. Shown not a ball (by Regina, or:
/// not bipartite, an odd 2-cycle, Euler characteristic not 1): counted,
/// kept on disk with -o, and the search goes on. Neither (a build without
/// Regina): the bound stops and says it cannot decide.
///
/// With the boundary's symmetry broken the search reports one mesh per
/// class (search/classes.hpp), so a non-ball mesh found stands for its
/// class: `classes` (not null then) gives the class's orbit size, the
/// number of meshes it holds.
class BallJudge {
 public:
  BallJudge(const Problem& pb, const std::string& out_dir, int level, SolutionGeometry& geometry,
            const MeshClasses* classes)
      : pb_(pb), out_dir_(out_dir), level_(level), geometry_(geometry), classes_(classes) {}

  /// The solution callback: false (stop) once the level is decided.
  bool operator()(std::uint64_t, const std::vector<Hex>& h, int interior) {
    const int nv = pb_.nb() + interior;
    found = h;
    found_interior = interior;
    if (ball_by_shelling(h)) return decided(Verdict::Ball);
    switch (regina_is_ball(h, nv)) {
      case BallAnswer::Ball:
        return decided(Verdict::Ball);
      case BallAnswer::NotBall:
        return not_a_ball(h, nv);
      case BallAnswer::Unknown:
        break;
    }
    const TopologyReport t = check_topology(pb_.boundary().quads(), h, nv);
    if (!t.bipartite || !t.even_2cycles || check_hex_mesh(pb_.boundary(), h, nv).euler != 1)
      return not_a_ball(h, nv);
    return decided(Verdict::Undecided);
  }

  Verdict verdict = Verdict::None;
  std::vector<Hex> found;
  int found_interior = 0;
  /// The non-ball meshes found: their classes (with the symmetry broken,
  /// else 0 as search's "classes") and the meshes of those classes.
  std::uint64_t non_ball_classes = 0, non_ball_meshes = 0;

 private:
  bool decided(Verdict v) {
    verdict = v;
    return false;
  }
  /// A mesh shown not to be a ball is counted and kept on disk (with -o)
  /// for study; the search goes on.
  bool not_a_ball(const std::vector<Hex>& h, int nv) {
    ++written_;
    if (classes_) ++non_ball_classes;
    non_ball_meshes += classes_ ? classes_->orbit_size(h) : 1;
    if (out_dir_.empty()) return true;
    const std::string path = (std::filesystem::path(out_dir_) /
                              ("level-" + std::to_string(level_) + "-non-ball-" +
                               std::to_string(written_) + ".mesh"))
                                 .string();
    try {
      write_mesh(path, geometry_.place(pb_.boundary(), h, nv));
    } catch (const std::exception& e) {
      std::cerr << "hexcp bound: " << e.what() << "\n";
    }
    return true;
  }

  const Problem& pb_;
  const std::string& out_dir_;
  int level_;
  SolutionGeometry& geometry_;
  const MeshClasses* classes_;
  std::uint64_t written_ = 0;  ///< non-ball meshes reported (one per class)
};

/// What one level gave.
struct Level {
  int level = 0;
  SearchStats st;
  Verdict verdict = Verdict::None;
  std::vector<Hex> found;
  int found_interior = 0;
  std::uint64_t non_ball_classes = 0, non_ball_meshes = 0;  ///< as BallJudge's
  std::string written;  ///< where the mesh found was written, if it was
  std::string quality;  ///< its quality line
};

/// ", 16 non-ball meshes (2 classes)" for the level's line; "" if none.
std::string non_balls_text(const Level& l) {
  if (l.non_ball_meshes == 0) return "";
  return ", " + plural(l.non_ball_meshes, "non-ball mesh", "non-ball meshes") +
         (l.non_ball_classes ? " (" + plural(l.non_ball_classes, "class", "classes") + ")" : "");
}

class BoundCommand {
 public:
  int run(const std::vector<std::string>& args);

 private:
  int parse(const std::vector<std::string>& args);
  int validate();
  int load_boundary();
  Level search_level(int level);
  void write_found(Level* l, const Problem& pb);
  void report_level(const Level& l);
  /// Reports what the level decides; false if the bound stops there.
  bool conclude(const Level& l);
  void report_summary();

  po::options_description desc_{"options"};
  po::variables_map vm_;
  std::string file_, by_, out_dir_;
  int from_ = -1, to_ = -1, max_hexes_ = 200, max_interior_ = -1;
  bool json_ = false, by_interior_ = true;
  const char* one_ = "";
  const char* what_ = "";
  std::ostream* human_ = &std::cout;
  ModelOptions mo_;
  SearchOptions so_;
  SolutionGeometry geometry_;
  QuadMesh boundary_;
  /// With the boundary's symmetry broken: its classes of meshes, for the
  /// orbit sizes of the non-ball meshes.
  std::optional<MeshClasses> classes_;
  int proven_ = -1, undecided_ = -1, minimum_ = -1, upper_ = -1;
  bool interrupted_ = false;
};

int BoundCommand::run(const std::vector<std::string>& args) {
  if (int s = parse(args); s != go_on) return s;
  if (int s = validate(); s != go_on) return s;
  if (int s = load_boundary(); s != go_on) return s;
  if (int s = prepare_output_dir(out_dir_, "level-", vm_.count("overwrite") > 0, false, "bound");
      s != go_on)
    return s;
  InterruptGuard guard;
  for (int level = from_; level <= to_; ++level) {
    const Level l = search_level(level);
    report_level(l);
    if (!conclude(l)) break;
  }
  report_summary();
  *human_ << geometry_.summary();
  if (interrupted_) return InterruptGuard::status();
  return geometry_.failed() ? 1 : 0;
}

int BoundCommand::parse(const std::vector<std::string>& args) {
  desc_.add_options()("boundary", po::value(&file_)->required(), "the quad surface")(
      "by", po::value(&by_)->required(), "interior-vertices or hexes: the quantity bounded")(
      "from", po::value<std::string>(), "first level (default 0 interior vertices, 1 hexahedron)")(
      "to", po::value<std::string>()->required(), "last level")(
      "max-hexes,H", po::value<std::string>()->default_value("200"),
      "--by interior-vertices: at most this many hexahedra")(
      "max-interior-vertices,V", po::value<std::string>(),
      "--by hexes: at most this many interior vertices (default 8 per hexahedron: not binding)")(
      "output,o", po::value(&out_dir_), "write a mesh found to DIR/level-K.mesh")(
      "overwrite", "with -o: remove the level-* files already in DIR first (without it, such a "
                   "DIR is refused)")(
      "json", "one JSON object per level on stdout, then a summary object")(
      "quiet,q", "no progress");
  add_engine_options(desc_);
  add_rule_options(desc_, "boundary");
  add_untangle_options(desc_);
  po::positional_options_description pos;
  pos.add("boundary", 1);
  int status = 0;
  if (!app::parse("bound", "BOUNDARY --by interior-vertices|hexes --to B [--from A] [options]",
                  args, desc_, pos, vm_, &status))
    return status;
  return go_on;
}

int BoundCommand::validate() {
  json_ = vm_.count("json") > 0;
  human_ = json_ ? &std::cerr : &std::cout;
  if (by_ != "interior-vertices" && by_ != "hexes") {
    std::cerr << "hexcp bound: --by must be interior-vertices or hexes\n";
    return exit_usage;
  }
  by_interior_ = by_ == "interior-vertices";
  one_ = by_interior_ ? "interior vertex" : "hexahedron";
  what_ = by_interior_ ? "interior vertices" : "hexahedra";
  from_ = by_interior_ ? 0 : 1;
  if ((vm_.count("from") && !integer_in_range(vm_, "from", 0, max_limit, "bound", &from_)) ||
      !integer_in_range(vm_, "to", 0, max_limit, "bound", &to_) ||
      !integer_in_range(vm_, "max-hexes", 0, max_limit, "bound", &max_hexes_) ||
      (vm_.count("max-interior-vertices") &&
       !integer_in_range(vm_, "max-interior-vertices", 0, max_limit, "bound", &max_interior_)))
    return exit_usage;
  if (to_ < from_) {
    std::cerr << "hexcp bound: need --from <= --to (got " << from_ << " and " << to_ << ")\n";
    return exit_usage;
  }
  if (!read_rule_options(vm_, "bound", &mo_) || !read_engine_options(vm_, "bound", &so_) ||
      !geometry_.read(vm_, "bound"))
    return exit_usage;
  return go_on;
}

int BoundCommand::load_boundary() {
  try {
    boundary_ = QuadMesh::from_data(read_mesh(file_));
    const Problem first(boundary_, Limits{0, 0});
    if (resolve_rules(first, mo_).breaks_symmetry()) classes_.emplace(boundary_);
    if (!check_user_constraints(first, mo_, "bound")) return exit_usage;
    warn_unsound_rules(first, mo_, "bound");
  } catch (const InputError& e) {
    std::cerr << "hexcp bound: " << e.what() << "\n";
    return exit_usage;
  }
  return go_on;
}

Level BoundCommand::search_level(int level) {
  const Limits lim = by_interior_ ? Limits{max_hexes_, level}
                                  : Limits{level, vm_.count("max-interior-vertices")
                                                      ? max_interior_
                                                      : 8 * level};
  const Problem pb(boundary_, lim, mo_.label_bound());
  if (level == from_)
    for (auto& o : pb.obstructions())
      std::cerr << "hexcp bound: " << file_ << ": no mesh exists: " << o << "\n";
  BallJudge judge(pb, out_dir_, level, geometry_, classes_ ? &*classes_ : nullptr);
  Level l;
  l.level = level;
  l.st = run_search(pb, mo_, so_, std::ref(judge), print_progress);
  l.verdict = judge.verdict;
  l.found = judge.found;
  l.found_interior = judge.found_interior;
  l.non_ball_classes = judge.non_ball_classes;
  l.non_ball_meshes = judge.non_ball_meshes;
  if (l.verdict != Verdict::None) write_found(&l, pb);
  return l;
}

void BoundCommand::write_found(Level* l, const Problem& pb) {
  if (out_dir_.empty()) return;
  l->written =
      (std::filesystem::path(out_dir_) / ("level-" + std::to_string(l->level) + ".mesh")).string();
  try {
    write_mesh(l->written, geometry_.place(pb.boundary(), l->found, pb.nb() + l->found_interior, &l->quality));
  } catch (const std::exception& e) {
    std::cerr << "hexcp bound: " << e.what() << "\n";
    l->written.clear();
  }
}

void BoundCommand::report_level(const Level& l) {
  std::ostream& human = *human_;
  const SearchStats& st = l.st;
  human << "level " << std::setw(3) << l.level << " (" << what_ << " <= " << l.level << "): "
        << (l.verdict == Verdict::Ball        ? "MESH FOUND"
            : l.verdict == Verdict::Undecided ? "UNDECIDED"
            : st.complete                     ? "none"
                                              : "stopped")
        << "   nodes " << st.nodes << ", failures " << st.failures << ", " << std::fixed
        << std::setprecision(2) << st.time_s << " s"
        << non_balls_text(l)
        << (l.written.empty() ? "" : ", written to " + l.written + " (" + l.quality + ")")
        << (st.rules.breaks_symmetry() ? ", symmetry of the boundary broken (" + std::to_string(st.group_order) +
                                             " automorphisms)"
                                       : "")
        << "\n";
  human.unsetf(std::ios::floatfield);
  if (!json_) return;
  Json j;
  j.num("level", l.level)
      .str("by", by_)
      .boolean("found", l.verdict != Verdict::None)
      .boolean("complete", st.complete || l.verdict != Verdict::None)
      .unum("nodes", st.nodes)
      .unum("failures", st.failures)
      .real("time_s", st.time_s)
      .unum("non_ball_classes", l.non_ball_classes)
      .unum("non_ball_meshes", l.non_ball_meshes)
      .str("symmetry", st.rules.symmetry_name())
      .num("group_order", st.group_order);
  std::cout << j.dump() << std::endl;
}

bool BoundCommand::conclude(const Level& l) {
  std::ostream& human = *human_;
  const std::string mesh = plural(l.found.size(), "hexahedron", "hexahedra") + " and " +
                           plural(l.found_interior, "interior vertex", "interior vertices");
  if (l.verdict == Verdict::Ball) {
    // Every level below this one is proven empty only if the run started
    // at the smallest possible level.
    const int size = by_interior_ ? l.found_interior : static_cast<int>(l.found.size());
    upper_ = size;
    if (from_ == (by_interior_ ? 0 : 1)) {
      minimum_ = l.level;
      human << "the minimum is " << plural(l.level, one_, what_) << ": ";
    } else {
      human << "the minimum is at most " << plural(size, one_, what_) << " (levels below "
            << from_ << " were not searched): ";
    }
    human << "a mesh of the ball with " << mesh << " (shown a ball by shelling or by Regina)\n";
    return false;
  }
  if (l.verdict == Verdict::Undecided) {
    undecided_ = l.level;
    human << "  a combinatorial mesh with " << mesh
          << " exists at this level; it passes the necessary tests for a ball but shelling "
             "does not show it is one, and this build has no 3-manifold recogniser (Regina): "
             "the bound stops here, undecided\n";
    return false;
  }
  if (!l.st.complete) {
    interrupted_ = l.st.interrupted;
    return false;
  }
  proven_ = l.level;
  return true;
}

void BoundCommand::report_summary() {
  if (proven_ >= 0)
    *human_ << "proven: no hexahedral mesh with at most " << plural(proven_, one_, what_) << "\n";
  if (!json_) return;
  Json j;
  j.num_or_null("minimum", minimum_)
      .num_or_null("at_most", upper_)
      .str("by", by_)
      .num_or_null("proven_none_up_to", proven_)
      .num_or_null("undecided_at", undecided_)
      .boolean("interrupted", interrupted_)
      .raw("quality", geometry_.json());
  std::cout << j.dump() << std::endl;
}

}  // namespace

int cmd_bound(const std::vector<std::string>& args) {
  BoundCommand command;
  try {
    return command.run(args);
  } catch (const InputError& e) {
    std::cerr << "hexcp bound: " << e.what() << "\n";
    return exit_usage;
  } catch (const std::invalid_argument& e) {
    std::cerr << "hexcp bound: " << e.what() << "\n";
    return exit_usage;
  }
}

}  // namespace hexcp::app
