// hexcp — mesh core: topological invariants of complete meshes.
#include "mesh/topology.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <map>
#include <set>

#include "mesh/graph.hpp"
#include "mesh/hex_pattern.hpp"

namespace hexcp {

bool mesh_is_bipartite(const std::vector<Hex>& hexes, int num_vertices) {
  if (num_vertices <= 0) return true;
  std::vector<std::vector<int>> adj(num_vertices);
  for (const Hex& h : hexes)
    for (auto [a, b] : cube::edges) {
      const int u = h[a], v = h[b];
      if (u < 0 || v < 0 || u >= num_vertices || v >= num_vertices) continue;
      adj[u].push_back(v);
      adj[v].push_back(u);
    }
  std::vector<int> col(num_vertices, -1);
  for (int s = 0; s < num_vertices; ++s)
    if (col[s] < 0 && !two_colour(adj, s, col)) return false;
  return true;
}

namespace {

/// Distinct quads: a quad is its two diagonals (a 4-cycle is determined by
/// them, up to rotation and direction).
std::vector<Quad> distinct_quads(const std::vector<Quad>& input) {
  std::set<std::array<int, 4>> seen;
  std::vector<Quad> quads;
  for (const Quad& q : input) {
    std::array<int, 2> d1{std::min(q[0], q[2]), std::max(q[0], q[2])};
    std::array<int, 2> d2{std::min(q[1], q[3]), std::max(q[1], q[3])};
    if (d2 < d1) std::swap(d1, d2);
    if (seen.insert({d1[0], d1[1], d2[0], d2[1]}).second) quads.push_back(q);
  }
  return quads;
}

/// The edges of each quad, numbered; *num_edges gets their number.
std::vector<std::array<int, 4>> quad_edge_ids(const std::vector<Quad>& quads, int* num_edges) {
  std::map<std::pair<int, int>, int> edge_id;
  std::vector<std::array<int, 4>> quad_edges(quads.size());
  for (size_t q = 0; q < quads.size(); ++q)
    for (int i = 0; i < 4; ++i) {
      const int a = quads[q][i], b = quads[q][(i + 1) & 3];
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = edge_id.emplace(key, static_cast<int>(edge_id.size())).first;
      quad_edges[q][i] = it->second;
    }
  *num_edges = static_cast<int>(edge_id.size());
  return quad_edges;
}

}  // namespace

long odd_2cycle(const std::vector<Quad>& input, long* num_quads, long* num_edges,
                long* cycle_rank) {
  using Word = std::uint64_t;
  const std::vector<Quad> quads = distinct_quads(input);
  int ne = 0;
  const std::vector<std::array<int, 4>> quad_edges = quad_edge_ids(quads, &ne);
  const int nq = static_cast<int>(quads.size());
  const int we = (ne + 63) / 64, wq = (nq + 63) / 64;
  // Gaussian elimination over Z2. Each row: edge bits (we words), then the
  // set of quads it sums (wq words); a quad whose boundary reduces to zero
  // closes a 2-cycle made of the quads summed.
  const int w = we + wq;
  std::vector<Word> rows;
  std::vector<int> pivot_row(ne, -1);
  std::vector<Word> v(w);
  long rank_of_cycles = 0, odd = 0;
  for (int q = 0; q < nq; ++q) {
    std::fill(v.begin(), v.end(), 0);
    for (int e : quad_edges[q]) v[e >> 6] ^= Word(1) << (e & 63);
    v[we + (q >> 6)] |= Word(1) << (q & 63);
    int pivot = -1;
    for (int k = 0; k < we;) {
      if (!v[k]) {
        ++k;
        continue;
      }
      const int e = 64 * k + std::countr_zero(v[k]);
      const int r = pivot_row[e];
      if (r < 0) {
        pivot = e;
        break;
      }
      for (int i = 0; i < w; ++i) v[i] ^= rows[static_cast<size_t>(r) * w + i];
    }
    if (pivot >= 0) {
      pivot_row[pivot] = static_cast<int>(rows.size() / w);
      rows.insert(rows.end(), v.begin(), v.end());
      continue;
    }
    ++rank_of_cycles;
    long count = 0;
    for (int i = 0; i < wq; ++i) count += std::popcount(v[we + i]);
    if (count % 2 == 1 && !odd) odd = count;
  }
  if (num_quads) *num_quads = nq;
  if (num_edges) *num_edges = ne;
  if (cycle_rank) *cycle_rank = rank_of_cycles;
  return odd;
}

TopologyReport check_topology(const std::vector<Quad>& boundary_quads,
                              const std::vector<Hex>& hexes, int num_vertices) {
  TopologyReport r;
  r.bipartite = mesh_is_bipartite(hexes, num_vertices);
  std::vector<Quad> quads = boundary_quads;
  for (const Hex& h : hexes)
    for (const auto& f : cube::faces) quads.push_back({h[f[0]], h[f[1]], h[f[2]], h[f[3]]});
  r.odd_cycle_quads = odd_2cycle(quads, &r.quads, &r.edges, &r.cycle_rank);
  r.even_2cycles = r.odd_cycle_quads == 0;
  return r;
}

namespace {

/// The hexahedra left in a shelling, with how many of them contain each
/// vertex, edge and face.
class Shelling {
 public:
  explicit Shelling(const std::vector<Hex>& hexes) : hexes_(hexes), alive_(hexes.size(), 1) {
    for (const Hex& h : hexes_) account(h, +1);
  }

  /// Whether the hexahedra left can be peeled down to one (depth-first over
  /// peeling orders, remembering sets already shown stuck), within `budget`
  /// steps.
  bool peel(int left, long budget) {
    if (left == 1) return true;
    if (stuck_.count(alive_) || ++steps_ > budget) return false;
    for (int k = 0; k < static_cast<int>(hexes_.size()); ++k) {
      if (!alive_[k] || !peelable(k)) continue;
      account(hexes_[k], -1);
      alive_[k] = 0;
      const bool ok = peel(left - 1, budget);
      alive_[k] = 1;
      account(hexes_[k], +1);
      if (ok) return true;
      if (steps_ > budget) return false;
    }
    stuck_.insert(alive_);
    return false;
  }

 private:
  static std::array<int, 2> edge_key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }
  static std::array<int, 4> face_key(const Hex& h, int f) {
    std::array<int, 4> k;
    for (int i = 0; i < 4; ++i) k[i] = h[cube::faces[f][i]];
    std::sort(k.begin(), k.end());
    return k;
  }
  void account(const Hex& h, int d) {
    for (int v : h) vcount_[v] += d;
    for (auto [a, b] : cube::edges) ecount_[edge_key(h[a], h[b])] += d;
    for (int f = 0; f < 6; ++f) fcount_[face_key(h, f)] += d;
  }
  /// Whether edge (a, b) of the cube lies in one of the faces `shared`.
  static bool edge_in_faces(int a, int b, unsigned shared) {
    for (int f = 0; f < 6; ++f) {
      if (!(shared & (1u << f))) continue;
      const auto& c = cube::faces[f];
      for (int i = 0; i < 4; ++i)
        if ((c[i] == a && c[(i + 1) & 3] == b) || (c[i] == b && c[(i + 1) & 3] == a)) return true;
    }
    return false;
  }
  /// Whether hexahedron k meets the others left in a disk of its faces.
  bool peelable(int k) {
    const Hex& h = hexes_[k];
    unsigned shared = 0;
    for (int f = 0; f < 6; ++f)
      if (fcount_[face_key(h, f)] > 1) shared |= 1u << f;
    if (!cube::faces_form_disk(shared)) return false;
    unsigned vin = 0;
    for (int f = 0; f < 6; ++f)
      if (shared & (1u << f))
        for (int i : cube::faces[f]) vin |= 1u << i;
    for (int i = 0; i < 8; ++i)
      if (vcount_[h[i]] > 1 && !(vin & (1u << i))) return false;
    for (auto [a, b] : cube::edges)
      if (ecount_[edge_key(h[a], h[b])] > 1 && !edge_in_faces(a, b, shared)) return false;
    return true;
  }

  const std::vector<Hex>& hexes_;
  std::map<int, int> vcount_;                 // vertex -> hexahedra left containing it
  std::map<std::array<int, 2>, int> ecount_;  // edge -> hexahedra left
  std::map<std::array<int, 4>, int> fcount_;  // face (sorted) -> hexahedra left
  std::vector<char> alive_;
  std::set<std::vector<char>> stuck_;
  long steps_ = 0;
};

}  // namespace

bool ball_by_shelling(const std::vector<Hex>& hexes, long budget) {
  if (hexes.empty()) return false;
  Shelling s(hexes);
  return s.peel(static_cast<int>(hexes.size()), budget);
}

}  // namespace hexcp
