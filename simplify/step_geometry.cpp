// hexcp — simplify: coordinates after a cavity is remeshed (thesis 4.2.3).
#include "simplify/step_geometry.hpp"

#include <algorithm>
#include <chrono>

#include "geometry/placement.hpp"
#include "geometry/untangle.hpp"

namespace hexcp {

namespace {

/// The hexahedra with a vertex in `free`.
std::vector<int> touching(const std::vector<Hex>& mesh, const std::vector<char>& free) {
  std::vector<int> out;
  for (int k = 0; k < static_cast<int>(mesh.size()); ++k)
    if (std::any_of(mesh[k].begin(), mesh[k].end(), [&](int v) { return free[v]; })) out.push_back(k);
  return out;
}

/// The hexahedra with a vertex in `free`, relabelled: the other vertices
/// first (fixed), then the free ones; local label i is vertex global[i].
struct Region {
  std::vector<Hex> hexes;
  std::vector<int> global;
  int fixed = 0;
};

Region region_of(const std::vector<Hex>& mesh, const std::vector<char>& free) {
  Region r;
  const std::vector<int> ks = touching(mesh, free);
  std::vector<int> local(free.size(), -1);
  for (int pass = 0; pass < 2; ++pass) {
    for (int k : ks)
      for (int v : mesh[k])
        if (local[v] < 0 && static_cast<bool>(free[v]) == (pass == 1)) {
          local[v] = static_cast<int>(r.global.size());
          r.global.push_back(v);
        }
    if (pass == 0) r.fixed = static_cast<int>(r.global.size());
  }
  for (int k : ks) {
    Hex h = mesh[k];
    for (int& v : h) v = local[v];
    r.hexes.push_back(h);
  }
  return r;
}

/// The Laplacian placement of the vertices in `free` among the others.
void place_region(const std::vector<Hex>& mesh, const std::vector<char>& free, std::vector<Vec3>* points) {
  const Region r = region_of(mesh, free);
  std::vector<Vec3> fixed(r.fixed);
  for (int i = 0; i < r.fixed; ++i) fixed[i] = (*points)[r.global[i]];
  const std::vector<Vec3> placed = place_interior_vertices(fixed, r.hexes, static_cast<int>(r.global.size()));
  for (std::size_t i = r.fixed; i < r.global.size(); ++i) (*points)[r.global[i]] = placed[i];
}

/// One attempt: the vertices in `free` moved, every other fixed; `points`
/// holds every vertex's start and gets the result.
bool untangle_region(const std::vector<Hex>& mesh, const std::vector<char>& free, std::vector<Vec3>* points,
                     double time_s) {
  const Region r = region_of(mesh, free);
  std::vector<Vec3> start(r.global.size());
  for (std::size_t i = 0; i < r.global.size(); ++i) start[i] = (*points)[r.global[i]];
  UntangleOptions o;
  o.time_limit_s = time_s;
  const std::vector<Vec3> fixed(start.begin(), start.begin() + r.fixed);
  const UntangleResult u = untangle(fixed, r.hexes, static_cast<int>(r.global.size()), o, &start);
  for (std::size_t i = r.fixed; i < r.global.size(); ++i) (*points)[r.global[i]] = u.points[i];
  return u.success;
}

/// The regions of the attempts, each a mask over the labels: the new
/// vertices, with the cavity's surface (off the domain's boundary), one and
/// two rings more, every interior vertex.
std::vector<std::vector<char>> widening_regions(const std::vector<Hex>& mesh, int nb, const std::vector<char>& is_new,
                                                const std::vector<int>& old_label, std::size_t old_count,
                                                const std::vector<int>& surface) {
  const int n = static_cast<int>(is_new.size());
  std::vector<std::vector<char>> regions{is_new};
  std::vector<char> free = is_new;
  std::vector<int> new_of_old(old_count, -1);
  for (int v = 0; v < n; ++v)
    if (old_label[v] >= 0) new_of_old[old_label[v]] = v;
  for (int o : surface)
    if (new_of_old[o] >= nb) free[new_of_old[o]] = 1;
  regions.push_back(free);
  for (int ring = 0; ring < 2; ++ring) {
    for (int k : touching(mesh, regions.back()))
      for (int v : mesh[k])
        if (v >= nb) free[v] = 1;
    regions.push_back(free);
  }
  std::vector<char> all(n, 0);
  for (int v = nb; v < n; ++v) all[v] = 1;
  regions.push_back(all);
  return regions;
}

}  // namespace

std::vector<Vec3> carry_points(const std::vector<Vec3>& old_points, const std::vector<Hex>& mesh,
                               int num_vertices, const std::vector<int>& old_label) {
  std::vector<Vec3> points(num_vertices);
  std::vector<char> is_new(num_vertices, 0);
  for (int v = 0; v < num_vertices; ++v) {
    if (old_label[v] >= 0) points[v] = old_points.at(old_label[v]);
    else is_new[v] = 1;
  }
  if (std::count(is_new.begin(), is_new.end(), 1) > 0) place_region(mesh, is_new, &points);
  return points;
}

StepGeometry place_after_step(const std::vector<Vec3>& old_points, const std::vector<Hex>& mesh,
                              int num_vertices, int nb, const std::vector<int>& old_label,
                              const std::vector<int>& surface, const StepGeometryOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  auto left = [&] {
    return opt.time_limit_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  StepGeometry g;
  std::vector<char> is_new(num_vertices, 0);
  for (int v = 0; v < num_vertices; ++v) is_new[v] = old_label[v] < 0;
  const std::vector<Vec3> fixed_start = carry_points(old_points, mesh, num_vertices, old_label);
  const std::vector<std::vector<char>> regions = widening_regions(mesh, nb, is_new, old_label, old_points.size(), surface);
  for (std::size_t i = 0; i < regions.size(); ++i) {
    if ((i > 0 && regions[i] == regions[i - 1]) || std::count(regions[i].begin(), regions[i].end(), 1) == 0)
      continue;
    const double t = left();
    if (t <= 0) break;
    std::vector<Vec3> pts = fixed_start;
    // Each attempt a share of what is left, the last the rest.
    const bool ok = untangle_region(mesh, regions[i], &pts, i + 1 == regions.size() ? t : t / 3);
    if (ok || i + 1 == regions.size() || g.points.empty()) g.points = pts;
    if (ok) {
      g.free_vertices = static_cast<int>(std::count(regions[i].begin(), regions[i].end(), 1));
      break;
    }
  }
  if (g.points.empty()) g.points = fixed_start;
  g.quality = mesh_quality(g.points, mesh);
  g.valid = g.quality.valid();
  g.time_s = opt.time_limit_s - left();
  return g;
}

}  // namespace hexcp
