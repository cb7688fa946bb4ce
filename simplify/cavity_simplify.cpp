// hexcp — simplify: simplifying a mesh by remeshing cavities (thesis 4.2).
#include "simplify/cavity_simplify.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <optional>
#include <random>
#include <unordered_map>

#include "mesh/ball_test.hpp"
#include "mesh/error.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/hex_pattern.hpp"
#include "mesh/problem.hpp"
#include "search/driver.hpp"

namespace hexcp {

namespace {

using Clock = std::chrono::steady_clock;

/// The hexahedra on each face (by quad_key).
using FaceHexes = std::unordered_map<std::uint64_t, std::vector<int>>;

FaceHexes face_hexes(const std::vector<Hex>& hexes) {
  FaceHexes f;
  for (int k = 0; k < static_cast<int>(hexes.size()); ++k)
    for (const Quad& q : hex_faces(hexes[k])) f[quad_key(q)].push_back(k);
  return f;
}

/// Algorithm 3: n hexahedra grown from a random one by random ones sharing
/// a face with those taken (fewer if none is left).
std::vector<int> select_cavity(const std::vector<Hex>& hexes, const FaceHexes& faces, int n,
                               std::mt19937_64& rng) {
  std::vector<int> cavity{static_cast<int>(rng() % hexes.size())};
  std::vector<char> in(hexes.size(), 0);
  in[cavity[0]] = 1;
  while (static_cast<int>(cavity.size()) < n) {
    std::vector<int> next;
    for (int k : cavity)
      for (const Quad& q : hex_faces(hexes[k]))
        for (int o : faces.at(quad_key(q)))
          if (!in[o]) next.push_back(o);
    if (next.empty()) break;
    const int o = next[rng() % next.size()];
    in[o] = 1;
    cavity.push_back(o);
  }
  return cavity;
}

/// A cavity's surface, relabelled: local label i is vertex global[i].
struct CavitySurface {
  std::vector<Quad> quads;  ///< its faces that no other hexahedron of the cavity has
  std::vector<int> global;
  int interior = 0;         ///< vertices of the cavity off its surface
};

CavitySurface surface_of(const std::vector<Hex>& hexes, const std::vector<int>& cavity) {
  std::map<std::uint64_t, std::pair<int, Quad>> count;
  for (int k : cavity)
    for (const Quad& q : hex_faces(hexes[k])) {
      auto& [n, quad] = count[quad_key(q)];
      ++n;
      quad = q;
    }
  CavitySurface s;
  std::map<int, int> local;
  for (const auto& [key, nq] : count) {
    if (nq.first != 1) continue;
    Quad q = nq.second;
    for (int& v : q) {
      const auto [at, fresh] = local.try_emplace(v, static_cast<int>(s.global.size()));
      if (fresh) s.global.push_back(v);
      v = at->second;
    }
    s.quads.push_back(q);
  }
  std::vector<int> all;
  for (int k : cavity) all.insert(all.end(), hexes[k].begin(), hexes[k].end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  s.interior = static_cast<int>(all.size()) - static_cast<int>(s.global.size());
  return s;
}

/// The surface as a QuadMesh if it is one sphere (a closed oriented
/// 2-manifold, one component, Euler characteristic 2).
std::optional<QuadMesh> as_sphere(const CavitySurface& s) {
  MeshData d;
  d.source = "cavity";
  d.points.assign(s.global.size(), Vec3{});
  d.quads = s.quads;
  try {
    QuadMesh m = QuadMesh::from_data(d);
    if (m.components().size() == 1 && m.components()[0].euler == 2) return m;
  } catch (const InputError&) {
  }
  return std::nullopt;
}

/// The mesh with labels renumbered compactly: the boundary's 0..nb-1 kept,
/// the others in order of first use.
std::vector<Hex> compacted(std::vector<Hex> hexes, int nb, int* num_vertices) {
  std::unordered_map<int, int> to;
  int next = nb;
  for (Hex& h : hexes)
    for (int& v : h) {
      if (v < nb) continue;
      const auto [at, fresh] = to.try_emplace(v, next);
      if (fresh) ++next;
      v = at->second;
    }
  *num_vertices = next;
  return hexes;
}

/// The pairs of surface vertices (local labels) that an outside hexahedron
/// relates, as (u, w, kind): 0 an edge, 1 a face diagonal, 2 an interior
/// diagonal (cube::kind less one).
std::vector<std::array<int, 3>> outside_pairs(const std::vector<Hex>& outside, const CavitySurface& s) {
  std::unordered_map<int, int> local;
  for (int i = 0; i < static_cast<int>(s.global.size()); ++i) local[s.global[i]] = i;
  std::vector<std::array<int, 3>> pairs;
  for (const Hex& h : outside)
    for (int i = 0; i < 8; ++i)
      for (int j = i + 1; j < 8; ++j) {
        const auto a = local.find(h[i]), b = local.find(h[j]);
        if (a != local.end() && b != local.end())
          pairs.push_back({a->second, b->second, static_cast<int>(cube::kind[i][j]) - 1});
      }
  return pairs;
}

/// The mesh with the cavity remeshed by fewer hexahedra: the first mesh of
/// its surface the exhaustive search finds that leaves a valid ball mesh;
/// empty if none within the cavity's time.
std::vector<Hex> remeshed(const QuadMesh& boundary, const std::vector<Hex>& hexes, int nv,
                          const std::vector<int>& cavity, const CavitySurface& s, const QuadMesh& sphere,
                          const SimplifyOptions& opt, int* out_nv) {
  const int fewer = static_cast<int>(cavity.size()) - 1;
  std::vector<char> in(hexes.size(), 0);
  for (int k : cavity) in[k] = 1;
  std::vector<Hex> outside;
  for (std::size_t k = 0; k < hexes.size(); ++k)
    if (!in[k]) outside.push_back(hexes[k]);
  const int nloc = sphere.num_vertices();
  const Problem pb(sphere, Limits{fewer, 4 * fewer}, outside_pairs(outside, s));
  const ModelOptions mo;
  SearchOptions so;
  so.threads = 1;
  so.time_limit_s = opt.cavity_time_s;
  so.interrupt = opt.interrupt;
  std::vector<Hex> result;
  run_search(pb, mo, so, [&](std::uint64_t, const std::vector<Hex>& inside, int) {
    std::vector<Hex> mesh = outside;
    for (Hex h : inside) {
      for (int& v : h) v = v < nloc ? s.global[v] : nv + (v - nloc);
      mesh.push_back(h);
    }
    int n = 0;
    mesh = compacted(std::move(mesh), boundary.num_vertices(), &n);
    std::string why;
    if (!valid_ball_mesh(boundary, mesh, n, &why)) return true;  // try the next one
    result = std::move(mesh);
    *out_nv = n;
    return false;
  });
  return result;
}

}  // namespace

std::vector<Hex> simplify_mesh(const QuadMesh& boundary, std::vector<Hex> hexes, int* num_vertices,
                               const SimplifyOptions& opt, SimplifyStats* stats,
                               const SimplifyCallback& on_better, const SimplifyProgress& on_progress) {
  SimplifyStats st;
  st.hexes_before = static_cast<int>(hexes.size());
  const Clock::time_point start = Clock::now();
  auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  std::mt19937_64 rng(opt.seed);
  FaceHexes faces = face_hexes(hexes);
  int size = std::max(2, opt.min_cavity);
  auto go_on = [&] {
    return static_cast<int>(hexes.size()) > std::max(1, opt.stop_at) && seconds() < opt.time_limit_s &&
           !(opt.interrupt && opt.interrupt->load());
  };
  double last_progress = 0;
  while (go_on()) {
    if (on_progress && opt.progress_every_s > 0 && seconds() - last_progress >= opt.progress_every_s) {
      last_progress = seconds();
      st.hexes_after = static_cast<int>(hexes.size());
      st.time_s = last_progress;
      on_progress(st);
    }
    const std::vector<int> cavity = select_cavity(hexes, faces, size, rng);
    size = size >= opt.max_cavity ? std::max(2, opt.min_cavity) : size + 1;
    ++st.cavities;
    const CavitySurface s = surface_of(hexes, cavity);
    if (cavity.size() < 2 || s.interior < opt.min_interior) continue;
    const std::optional<QuadMesh> sphere = as_sphere(s);
    if (!sphere) continue;
    ++st.spheres;
    int n = 0;
    std::vector<Hex> better = remeshed(boundary, hexes, *num_vertices, cavity, s, *sphere, opt, &n);
    if (better.empty()) continue;
    hexes = std::move(better);
    *num_vertices = n;
    faces = face_hexes(hexes);
    ++st.replaced;
    if (on_better) on_better(hexes, *num_vertices);
  }
  st.hexes_after = static_cast<int>(hexes.size());
  st.vertices_after = *num_vertices;
  st.interrupted = opt.interrupt && opt.interrupt->load();
  st.time_s = seconds();
  if (stats) *stats = st;
  return hexes;
}

}  // namespace hexcp
