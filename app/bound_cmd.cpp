// hexcp — the command: bound. Exhaustive searches level by level (thesis
// 4.1.4): "no mesh with at most k interior vertices (or hexahedra)".
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "app/commands.hpp"
#include "app/geometry.hpp"
#include "app/json.hpp"
#include "app/search_options.hpp"
#include "mesh/error.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/io.hpp"
#include "mesh/placement.hpp"
#include "mesh/ball_test.hpp"
#include "mesh/topology.hpp"

namespace hexcp::app {

int cmd_bound(const std::vector<std::string>& args) {
  po::options_description desc("options");
  std::string file, by, out_dir;
  int from = -1, to = -1, max_hexes = 200, max_interior = -1;
  desc.add_options()("boundary", po::value(&file)->required(), "the quad surface")(
      "by", po::value(&by)->required(), "interior-vertices or hexes: the quantity bounded")(
      "from", po::value(&from), "first level (default 0 interior vertices, 1 hexahedron)")(
      "to", po::value(&to)->required(), "last level")(
      "max-hexes,H", po::value(&max_hexes)->default_value(200),
      "--by interior-vertices: at most this many hexahedra")(
      "max-interior-vertices,V", po::value(&max_interior),
      "--by hexes: at most this many interior vertices (default 8 per hexahedron: not binding)")(
      "output,o", po::value(&out_dir), "write a mesh found to DIR/level-K.mesh")(
      "json", "one JSON object per level on stdout, then a summary object")(
      "quiet,q", "no progress");
  add_engine_options(desc);
  add_rule_options(desc);
  add_untangle_options(desc);
  po::positional_options_description pos;
  pos.add("boundary", 1);
  po::variables_map vm;
  int status;
  if (!parse("bound", "BOUNDARY --by interior-vertices|hexes --to B [--from A] [options]", args,
             desc, pos, vm, &status))
    return status;
  const bool json = vm.count("json") > 0;
  std::ostream& human = json ? std::cerr : std::cout;
  if (by != "interior-vertices" && by != "hexes") {
    std::cerr << "hexcp bound: --by must be interior-vertices or hexes\n";
    return exit_usage;
  }
  const bool by_interior = by == "interior-vertices";
  if (from < 0) from = by_interior ? 0 : 1;
  if (to < from || max_hexes < 0 || (vm.count("max-interior-vertices") && max_interior < 0)) {
    std::cerr << "hexcp bound: need 0 <= --from <= --to and non-negative limits\n";
    return exit_usage;
  }
  ModelOptions mo;
  SearchOptions so;
  SolutionGeometry geometry;
  if (!read_rule_options(vm, "bound", &mo) || !read_engine_options(vm, "bound", &so) ||
      !geometry.read(vm, "bound"))
    return exit_usage;
  // Each mesh found is tested for being a ball (the invariants are
  // necessary, not sufficient: thesis 4.1.4). Shown a ball (by shelling,
  // or by Regina): the level is the minimum. Shown not a ball (by Regina,
  // or: not bipartite, an odd 2-cycle, Euler characteristic not 1):
  // counted, kept on disk with -o, and the search goes on. Neither (a
  // build without Regina): the bound stops and says it cannot decide.

  QuadMesh boundary;
  try {
    boundary = QuadMesh::from_data(read_mesh(file));
    (void)resolve_rules(Problem(boundary, Limits{0, 0}), mo);
  } catch (const InputError& e) {
    std::cerr << "hexcp bound: " << e.what() << "\n";
    return exit_usage;
  }
  if (!make_output_dir(out_dir, "bound")) return 1;

  const char* one = by_interior ? "interior vertex" : "hexahedron";
  const char* what = by_interior ? "interior vertices" : "hexahedra";
  int proven = -1, undecided = -1, minimum = -1, upper = -1;
  bool interrupted = false;
  InterruptGuard guard;
  for (int level = from; level <= to; ++level) {
    const Limits lim = by_interior ? Limits{max_hexes, level}
                                   : Limits{level, vm.count("max-interior-vertices")
                                                       ? max_interior
                                                       : 8 * level};
    std::unique_ptr<Problem> pb;
    try {
      pb = std::make_unique<Problem>(boundary, lim, mo.label_bound);
    } catch (const InputError& e) {
      std::cerr << "hexcp bound: " << e.what() << "\n";
      return exit_usage;
    }
    if (level == from) {
      if (!check_user_constraints(*pb, mo, "bound")) return exit_usage;
      warn_unsound_rules(*pb, mo, "bound");
      for (auto& o : pb->obstructions())
        std::cerr << "hexcp bound: " << file << ": no mesh exists: " << o << "\n";
    }
    std::vector<Hex> found;
    int found_interior = 0;
    std::uint64_t non_balls = 0;
    enum { None, Ball, Undecided } verdict = None;
    // A mesh shown not to be a ball is kept on disk (with -o) for study.
    auto keep_non_ball = [&](const std::vector<Hex>& h, int nv) {
      if (out_dir.empty()) return;
      const std::string path = (std::filesystem::path(out_dir) /
                                ("level-" + std::to_string(level) + "-non-ball-" +
                                 std::to_string(non_balls) + ".mesh"))
                                   .string();
      try {
        write_mesh(path, geometry.place(pb->boundary(), h, nv));
      } catch (const std::exception& e) {
        std::cerr << "hexcp bound: " << e.what() << "\n";
      }
    };
    SearchStats st = run_search(
        *pb, mo, so,
        [&](std::uint64_t, const std::vector<Hex>& h, int interior) {
          const int nv = pb->nb() + interior;
          found = h;
          found_interior = interior;
          if (ball_by_shelling(h)) {
            verdict = Ball;
            return false;
          }
          switch (regina_is_ball(h, nv)) {
            case BallAnswer::Ball:
              verdict = Ball;
              return false;
            case BallAnswer::NotBall:
              ++non_balls;
              keep_non_ball(h, nv);
              return true;
            case BallAnswer::Unknown:
              break;
          }
          const TopologyReport t = check_topology(pb->boundary().quads(), h, nv);
          if (!t.bipartite || !t.even_2cycles || check_hex_mesh(pb->boundary(), h, nv).euler != 1) {
            ++non_balls;
            keep_non_ball(h, nv);
            return true;
          }
          verdict = Undecided;
          return false;
        },
        print_progress);
    const bool any = verdict != None;
    std::string written, quality;
    if (any && !out_dir.empty()) {
      written = (std::filesystem::path(out_dir) / ("level-" + std::to_string(level) + ".mesh")).string();
      try {
        write_mesh(written, geometry.place(pb->boundary(), found, pb->nb() + found_interior, &quality));
      } catch (const std::exception& e) {
        std::cerr << "hexcp bound: " << e.what() << "\n";
        written.clear();
      }
    }
    human << "level " << std::setw(3) << level << " (" << what << " <= " << level << "): "
          << (verdict == Ball ? "MESH FOUND" : verdict == Undecided ? "UNDECIDED" : st.complete ? "none" : "stopped")
          << "   nodes " << st.nodes
          << ", failures " << st.failures << ", " << std::fixed << std::setprecision(2)
          << st.time_s << " s"
          << (non_balls ? ", " + plural(non_balls, "non-ball mesh", "non-ball meshes") : "")
          << (written.empty() ? "" : ", written to " + written + " (" + quality + ")") << "\n";
    human.unsetf(std::ios::floatfield);
    if (json) {
      Json j;
      j.num("level", level)
          .str("by", by)
          .boolean("found", any)
          .boolean("complete", st.complete || any)
          .unum("nodes", st.nodes)
          .unum("failures", st.failures)
          .real("time_s", st.time_s)
          .unum("non_ball_meshes", non_balls);
      std::cout << j.dump() << std::endl;
    }
    if (verdict == Ball) {
      // Every level below this one is proven empty only if the run started
      // at the smallest possible level.
      const int size = by_interior ? found_interior : static_cast<int>(found.size());
      upper = size;
      if (from == (by_interior ? 0 : 1)) {
        minimum = level;
        human << "the minimum is " << plural(level, one, what) << ": ";
      } else {
        human << "the minimum is at most " << plural(size, one, what)
              << " (levels below " << from << " were not searched): ";
      }
      human << "a mesh of the ball with " << plural(found.size(), "hexahedron", "hexahedra")
            << " and " << plural(found_interior, "interior vertex", "interior vertices")
            << " (shown a ball by shelling or by Regina)\n";
      break;
    }
    if (verdict == Undecided) {
      undecided = level;
      human << "  a combinatorial mesh with " << plural(found.size(), "hexahedron", "hexahedra")
            << " and " << plural(found_interior, "interior vertex", "interior vertices")
            << " exists at this level; it passes the necessary tests for a ball but shelling "
               "does not show it is one, and this build has no 3-manifold recogniser (Regina): "
               "the bound stops here, undecided\n";
      break;
    }
    if (!st.complete) {
      interrupted = st.interrupted;
      break;
    }
    proven = level;
  }
  if (proven >= 0)
    human << "proven: no hexahedral mesh with at most " << plural(proven, one, what) << "\n";
  if (json) {
    Json j;
    j.num_or_null("minimum", minimum).num_or_null("at_most", upper).str("by", by);
    if (proven >= 0) j.num("proven_none_up_to", proven);
    else j.null("proven_none_up_to");
    if (undecided >= 0) j.num("undecided_at", undecided);
    else j.null("undecided_at");
    j.boolean("interrupted", interrupted).raw("quality", geometry.json());
    std::cout << j.dump() << std::endl;
  }
  human << geometry.summary();
  if (interrupted) return InterruptGuard::status();
  return geometry.failed() ? 1 : 0;
}

}  // namespace hexcp::app
