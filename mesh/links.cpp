// hexcp — mesh core: pinched vertices and edges.
#include "mesh/links.hpp"

#include <algorithm>
#include <numeric>

#include "mesh/hex_pattern.hpp"

namespace hexcp {

namespace {

using Face = std::array<int, 4>;  // sorted labels

int find_root(std::vector<int>& up, int i) {
  while (up[i] != i) i = up[i] = up[up[i]];
  return i;
}

bool has(const Hex& h, int v) { return std::find(h.begin(), h.end(), v) != h.end(); }

bool has_edge(const Hex& h, int a, int b) {
  for (auto [i, j] : cube::edges)
    if ((h[i] == a && h[j] == b) || (h[i] == b && h[j] == a)) return true;
  return false;
}

/// The faces of h (sorted label sets) that contain a and b (a == b: one label).
int faces_at(const Hex& h, int a, int b, Face* out) {
  int n = 0;
  for (const auto& f : cube::faces) {
    Face q{h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
    if (std::find(q.begin(), q.end(), a) == q.end() || std::find(q.begin(), q.end(), b) == q.end()) continue;
    std::sort(q.begin(), q.end());
    out[n++] = q;
  }
  return n;
}

/// The hexahedra `at`, joined through their faces containing a and b: the
/// number of groups, and the number of distinct such faces.
std::pair<int, int> groups(const std::vector<const Hex*>& at, int a, int b) {
  const int n = static_cast<int>(at.size());
  // Scratch kept per thread: the manifold rule asks at many nodes.
  thread_local std::vector<Face> faces;
  thread_local std::vector<int> owner, up;
  faces.clear();
  owner.clear();
  for (int i = 0; i < n; ++i) {
    Face f[3];
    const int k = faces_at(*at[i], a, b, f);
    for (int j = 0; j < k; ++j) {
      faces.push_back(f[j]);
      owner.push_back(i);
    }
  }
  up.resize(n);
  std::iota(up.begin(), up.end(), 0);
  int count = n, distinct = 0;
  auto join = [&](int i, int j) {
    const int x = find_root(up, owner[i]), y = find_root(up, owner[j]);
    if (x != y) up[x] = y, --count;
  };
  if (faces.size() > 32) {  // many hexahedra (a whole mesh's vertex): sorted, O(n log n)
    thread_local std::vector<int> order;
    order.resize(faces.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [](int i, int j) { return faces[i] < faces[j]; });
    for (std::size_t k = 0; k < order.size(); ++k) {
      if (k == 0 || faces[order[k]] != faces[order[k - 1]]) ++distinct;
      else join(order[k], order[k - 1]);
    }
    return {count, distinct};
  }
  for (std::size_t i = 0; i < faces.size(); ++i) {  // the search's few: a scan
    std::size_t j = 0;
    while (j < i && faces[j] != faces[i]) ++j;
    if (j == i) ++distinct;
    else join(static_cast<int>(i), static_cast<int>(j));
  }
  return {count, distinct};
}

}  // namespace

VertexLink vertex_link(std::span<const Hex> hexes, int v) {
  thread_local std::vector<const Hex*> at;
  thread_local std::vector<int> neighbours;
  at.clear();
  neighbours.clear();
  for (const Hex& h : hexes) {
    if (!has(h, v)) continue;
    at.push_back(&h);
    for (auto [a, b] : cube::edges)
      if (h[a] == v || h[b] == v) neighbours.push_back(h[a] == v ? h[b] : h[a]);
  }
  std::sort(neighbours.begin(), neighbours.end());
  const auto edges = std::unique(neighbours.begin(), neighbours.end()) - neighbours.begin();
  const auto [components, quads] = groups(at, v, v);
  return {components, static_cast<int>(edges) - quads + static_cast<int>(at.size())};
}

int edge_fan_components(std::span<const Hex> hexes, int a, int b) {
  thread_local std::vector<const Hex*> at;
  at.clear();
  for (const Hex& h : hexes)
    if (has_edge(h, a, b)) at.push_back(&h);
  return groups(at, a, b).first;
}

bool vertex_pinched(std::span<const Hex> hexes, int v, int nb) {
  const VertexLink l = vertex_link(hexes, v);
  return l.components != 1 || l.euler != (v < nb ? 1 : 2);
}

namespace {

/// The pinched edges (v, w), w > v, of the hexahedra at v: each edge's fan
/// from the hexahedra at that edge only (bucketed by w), so a vertex in
/// many hexahedra (the construction's apex) costs O(d log d), not O(d^2).
void find_pinched_edges(const std::vector<Hex>& local, int v, PinchReport* r) {
  std::vector<std::pair<int, int>> ends;  // (w, index in local)
  for (int k = 0; k < static_cast<int>(local.size()); ++k)
    for (auto [i, j] : cube::edges)
      if (local[k][i] == v || local[k][j] == v) {
        const int w = local[k][i] == v ? local[k][j] : local[k][i];
        if (w > v) ends.push_back({w, k});
      }
  std::sort(ends.begin(), ends.end());
  std::vector<Hex> fan;
  for (std::size_t a = 0; a < ends.size();) {
    std::size_t b = a;
    fan.clear();
    for (; b < ends.size() && ends[b].first == ends[a].first; ++b) fan.push_back(local[ends[b].second]);
    if (edge_fan_components(fan, v, ends[a].first) != 1) r->edges.push_back({v, ends[a].first});
    a = b;
  }
}

}  // namespace

PinchReport find_pinches(std::span<const Hex> hexes, int nb) {
  // The hexahedra at each vertex (offsets + one flat array): each vertex's
  // link and each edge's fan from its own hexahedra, O(H) in all but for
  // the sort of a busy vertex's faces.
  int nv = 0;
  for (const Hex& h : hexes)
    for (int v : h) nv = std::max(nv, v + 1);
  std::vector<int> start(nv + 1, 0), at;
  for (const Hex& h : hexes)
    for (int v : h) ++start[v + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  at.resize(start[nv]);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int i = 0; i < static_cast<int>(hexes.size()); ++i)
    for (int v : hexes[i]) at[fill[v]++] = i;
  PinchReport r;
  std::vector<Hex> local, fan;
  for (int v = 0; v < nv; ++v) {
    if (start[v] == start[v + 1]) continue;
    local.clear();
    for (int k = start[v]; k < start[v + 1]; ++k) local.push_back(hexes[at[k]]);
    if (vertex_pinched(local, v, nb)) r.vertices.push_back(v);
    find_pinched_edges(local, v, &r);
  }
  return r;
}

}  // namespace hexcp
