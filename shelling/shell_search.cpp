// hexcp — shelling: the exhaustive shelling search.
#include "shelling/shell_search.hpp"

#include <bit>
#include <chrono>
#include <set>

#include "mesh/error.hpp"
#include "shelling/dominance.hpp"
#include "shelling/state.hpp"
#include "symmetry/mesh_class.hpp"

namespace hexcp::shell {

void require_even_sphere(const QuadMesh& b) {
  const std::string src = where(b.source(), 0);
  if (b.components().size() != 1 || b.components()[0].genus != 0)
    throw InputError(src + "the surface is not a sphere (" +
                     std::to_string(b.components().size()) + " component(s), genus " +
                     std::to_string(b.components()[0].genus) +
                     "): quad flips shell meshes of the ball only");
  if (b.num_quads() % 2)
    throw InputError(src + "the surface has an odd number of quads (" +
                     std::to_string(b.num_quads()) +
                     "): every set of hexahedra is bounded by an even number");
  if (const std::string d = repeated_diagonal(b); !d.empty()) throw InputError(src + "no mesh exists: " + d);
}

namespace {

using Clock = std::chrono::steady_clock;

class Search {
 public:
  Search(const QuadMesh& b, const ShellOptions& o, const ShellCallback& cb,
         const ShellProgressCallback& pcb)
      : boundary_(b.quads()),
        nb_(b.num_vertices()),
        opt_(o),
        on_solution_(cb),
        on_progress_(pcb),
        state_(b.quads(), nb_, capacity(b, o)),
        group_(sym::automorphisms(b)),
        start_(Clock::now()),
        last_progress_(start_) {
    stats_.group_order = static_cast<int>(group_.size());
  }

  ShellStats run() {
    node();
    stats_.complete = !stopped_;
    stats_.time_s = seconds();
    return stats_;
  }

 private:
  std::vector<Quad> boundary_;
  int nb_;
  ShellOptions opt_;
  const ShellCallback& on_solution_;
  const ShellProgressCallback& on_progress_;
  ShellState state_;
  std::vector<sym::SurfaceMap> group_;
  NoGoods nogoods_;
  std::vector<std::vector<Flip>> flips_;  // per depth
  std::set<std::vector<int>> classes_;
  ShellStats stats_;
  Clock::time_point start_, last_progress_;
  bool stopped_ = false;

  static int capacity(const QuadMesh& b, const ShellOptions& o) {
    const int fresh = o.max_interior >= 0 ? o.max_interior : 4 * std::max(0, o.max_hexes - 1);
    return b.num_vertices() + fresh;
  }
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  bool should_stop() {
    if (stopped_) return true;
    if ((stats_.nodes & 255) == 0) {
      if (opt_.interrupt && opt_.interrupt->load()) stats_.interrupted = stopped_ = true;
      const double t = seconds();
      if (opt_.time_limit_s > 0 && t >= opt_.time_limit_s) stopped_ = true;
      if (on_progress_ && opt_.progress_every_s > 0 &&
          std::chrono::duration<double>(Clock::now() - last_progress_).count() >=
              opt_.progress_every_s) {
        last_progress_ = Clock::now();
        on_progress_({stats_.nodes, stats_.solutions, stats_.dominated, state_.depth(), t});
      }
    }
    return stopped_;
  }

  void report(const Flip& close) {
    std::vector<Hex> mesh = state_.hexes();
    mesh.push_back(close.hex);
    if (!classes_.insert(sym::mesh_class_form(mesh, nb_, group_)).second) {
      ++stats_.duplicates;
      return;
    }
    ++stats_.solutions;
    const int h = static_cast<int>(mesh.size());
    if (stats_.min_hexes_found < 0 || h < stats_.min_hexes_found) stats_.min_hexes_found = h;
    if (on_solution_ && !on_solution_(mesh, state_.interior_vertices())) stopped_ = true;
    if (opt_.limit && stats_.solutions >= opt_.limit) stopped_ = true;
  }

  bool admissible(const Flip& f) {
    if (f.pattern == Pattern::Close || !state_.room_for(f)) return false;
    if (opt_.max_interior >= 0 && state_.interior_vertices() + f.fresh > opt_.max_interior)
      return false;
    if (!compatible(f, state_.relations())) {
      ++stats_.incompatible;
      return false;
    }
    return true;
  }

  void node() {
    if (should_stop()) return;
    ++stats_.nodes;
    const int h = static_cast<int>(state_.hexes().size()), d = state_.depth();
    Flip close;
    if (h + 1 <= opt_.max_hexes && find_closing(state_.graph(), &close) &&
        compatible(close, state_.relations()))
      report(close);
    if (h + 2 > opt_.max_hexes || stopped_) return;  // a flip, then at least the closing
    if (static_cast<int>(flips_.size()) <= d) flips_.resize(d + 1);
    find_flips(state_.graph(), state_.next_label(), flips_[d]);
    stats_.flips += flips_[d].size();
    for (std::size_t i = 0; i < flips_[d].size() && !stopped_; ++i) {
      const Flip f = flips_[d][i];
      if (!admissible(f)) continue;
      state_.push(f);
      if (opt_.symmetry &&
          nogoods_.dominated(state_, boundary_, group_, opt_.reverse_shell_budget)) {
        ++stats_.dominated;
      } else {
        nogoods_.enter(f.hex, std::countr_zero(static_cast<unsigned>(f.glued)));
        node();
        nogoods_.leave();
      }
      state_.pop();
    }
  }
};

}  // namespace

ShellStats shell_search(const QuadMesh& boundary, const ShellOptions& opt,
                        const ShellCallback& on_solution, const ShellProgressCallback& on_progress) {
  require_even_sphere(boundary);
  Search s(boundary, opt, on_solution, on_progress);
  return s.run();
}

}  // namespace hexcp::shell
