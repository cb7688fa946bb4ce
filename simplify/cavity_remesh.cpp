// hexcp — simplify: the smallest mesh of a cavity's sphere that fits the
// rest of the mesh (thesis 4.2.2).
#include "simplify/cavity_remesh.hpp"

#include <algorithm>
#include <chrono>

#include "mesh/ball_test.hpp"
#include "mesh/topology.hpp"
#include "mesh/error.hpp"
#include "search/driver.hpp"
#include "shelling/mesh_search.hpp"

namespace hexcp {

namespace {

bool is_ball(const std::vector<Hex>& hexes, int num_vertices) {
  return ball_by_shelling(hexes) || regina_is_ball(hexes, num_vertices) == BallAnswer::Ball;
}

/// The shelling search of the sphere with the context: its first mesh of
/// fewer than cavity_hexes hexahedra.
void remesh_by_shelling(const QuadMesh& sphere, const Problem::OutsidePairs& context, int cavity_hexes,
                        const RemeshOptions& opt, RemeshResult* r) {
  shell::MeshSearchOptions o;
  o.table = opt.table;
  o.max_hexes = cavity_hexes;  // keep only meshes with fewer
  o.give_up_s = opt.shelling_time_s;
  o.max_nodes = 1000000;       // a cavity's search, one of several at once: bounded memory
  o.interrupt = opt.interrupt;
  if (opt.context) o.context = context;
  try {
    const shell::MeshSearchStats st = shell::find_mesh(sphere, o);
    r->nodes += st.nodes;
    for (auto it = st.found.rbegin(); it != st.found.rend() && !r->found; ++it) {
      if (!is_ball(it->hexes, it->num_vertices)) {
        ++r->not_balls;
        continue;
      }
      r->found = r->by_shelling = true;
      r->hexes = it->hexes;
      std::vector<int> labels;  // the interior labels used (the shelling's need not be compact)
      for (const Hex& h : it->hexes)
        for (int v : h)
          if (v >= sphere.num_vertices()) labels.push_back(v);
      std::sort(labels.begin(), labels.end());
      r->interior = static_cast<int>(std::unique(labels.begin(), labels.end()) - labels.begin());
    }
  } catch (const InputError&) {  // a sphere the shelling engine refuses: nothing found
  }
}

}  // namespace

RemeshResult remesh_cavity(const QuadMesh& sphere, const Problem::OutsidePairs& context,
                           int cavity_hexes, int cavity_interior, const RemeshOptions& opt) {
  RemeshResult r;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::vector<int> levels;  // each a limit on the hexahedra, so each finds the smaller counts too
  for (int h = 2 - cavity_hexes % 2; h <= cavity_hexes - 2; h += 2) levels.push_back(h);
  if (opt.parity_change && cavity_hexes >= 2) levels.push_back(cavity_hexes - 1);
  const int interior = std::max(0, cavity_interior + opt.vertex_slack);
  bool complete = true;
  for (const int h : levels) {
    if (r.found) break;
    const double left = opt.time_limit_s - elapsed();
    if (left <= 0 || (opt.interrupt && opt.interrupt->load())) {
      complete = false;
      break;
    }
    const Problem pb(sphere, Limits{h, interior}, opt.context ? context : Problem::OutsidePairs{});
    ++r.levels;
    if (!pb.obstructions().empty()) break;  // the sphere itself has no mesh
    SearchOptions so;
    so.threads = 1;
    so.time_limit_s = left;
    so.interrupt = opt.interrupt;
    const SearchStats st = run_search(pb, ModelOptions{}, so, [&](std::uint64_t, const std::vector<Hex>& m, int in) {
      if (!is_ball(m, pb.nb() + in)) {
        ++r.not_balls;
        return true;
      }
      r.found = true;
      r.hexes = m;
      r.interior = in;
      return false;
    });
    r.nodes += st.nodes;
    if (!st.complete && !r.found) complete = false;
  }
  if (!r.found && opt.table && !(opt.interrupt && opt.interrupt->load()))
    remesh_by_shelling(sphere, context, cavity_hexes, opt, &r);
  r.exhausted = !r.found && complete;
  r.time_s = elapsed();
  return r;
}

}  // namespace hexcp
