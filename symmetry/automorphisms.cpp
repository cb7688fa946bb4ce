// hexcp — symmetry: automorphisms and isomorphisms of quad surfaces.
#include "symmetry/automorphisms.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace hexcp::sym {

namespace {

/// Scratch of one lockstep traversal.
struct Lockstep {
  std::vector<int> inverse, owner_b, queue_a, queue_b;
  std::vector<char> seen_a;
};

/// Maps corner k of the quads read by darts (da, db); false on a clash.
bool map_corner(const QuadGraph& a, int da, const QuadGraph& b, int db, int k,
                std::vector<int>& fwd, std::vector<int>& inv) {
  const int u = a.corner(da, k), w = b.corner(db, k);
  if (fwd[u] < 0 && inv[w] < 0) {
    if (a.degree(u) != b.degree(w)) return false;
    fwd[u] = w;
    inv[w] = u;
    return true;
  }
  return fwd[u] == w && inv[w] == u;
}

/// The connected components of g by quads: comp[q], and one quad per component.
int quad_components(const QuadGraph& g, std::vector<int>& comp, std::vector<int>& first) {
  comp.assign(g.num_quads(), -1);
  first.clear();
  std::vector<int> stack;
  for (int s = 0; s < g.num_quads(); ++s) {
    if (comp[s] >= 0) continue;
    const int c = static_cast<int>(first.size());
    first.push_back(s);
    comp[s] = c;
    stack.assign(1, s);
    while (!stack.empty()) {
      const int q = stack.back();
      stack.pop_back();
      for (int i = 0; i < 4; ++i) {
        const int o = QuadGraph::quad_of(g.twin(4 * q + i));
        if (comp[o] < 0) comp[o] = c, stack.push_back(o);
      }
    }
  }
  return static_cast<int>(first.size());
}

SurfaceMap to_labels(const QuadGraph& a, const QuadGraph& b, const std::vector<int>& local_map,
                     bool preserves) {
  SurfaceMap m;
  int max_label = -1;
  for (int v = 0; v < a.num_vertices(); ++v) max_label = std::max(max_label, a.label(v));
  m.image.assign(static_cast<std::size_t>(max_label + 1), -1);
  for (int v = 0; v < a.num_vertices(); ++v)
    if (local_map[v] >= 0) m.image[a.label(v)] = b.label(local_map[v]);
  m.preserves_orientation = preserves;
  return m;
}

/// Every map from component ca of a onto component cb of b, as local maps
/// with their orientation flag.
void component_maps(const QuadGraph& a, int qa, const QuadGraph& b, const std::vector<int>& compb,
                    int cb, std::vector<std::pair<std::vector<int>, bool>>& out) {
  std::vector<int> local;
  for (int h = 0; h < b.num_half_edges(); ++h) {
    if (compb[QuadGraph::quad_of(h)] != cb) continue;
    for (int mir = 0; mir < 2; ++mir)
      if (extend_from_darts(a, QuadGraph::dart(4 * qa, false), b, QuadGraph::dart(h, mir), local))
        out.emplace_back(local, mir == 0);
  }
}

}  // namespace

bool extend_from_darts(const QuadGraph& a, int da, const QuadGraph& b, int db,
                       std::vector<int>& fwd) {
  thread_local Lockstep s;
  fwd.assign(a.num_vertices(), -1);
  s.inverse.assign(b.num_vertices(), -1);
  s.owner_b.assign(b.num_quads(), -1);
  s.seen_a.assign(a.num_quads(), 0);
  for (int k = 0; k < 4; ++k)
    if (!map_corner(a, da, b, db, k, fwd, s.inverse)) return false;
  s.queue_a.assign(1, da);
  s.queue_b.assign(1, db);
  s.seen_a[QuadGraph::quad_of(QuadGraph::half_edge_of(da))] = 1;
  s.owner_b[QuadGraph::quad_of(QuadGraph::half_edge_of(db))] =
      QuadGraph::quad_of(QuadGraph::half_edge_of(da));
  for (std::size_t head = 0; head < s.queue_a.size(); ++head) {
    const int ca = s.queue_a[head], cb = s.queue_b[head];
    for (int k = 0; k < 4; ++k) {
      const int na = a.neighbour(ca, k), nb = b.neighbour(cb, k);
      const int qa = QuadGraph::quad_of(QuadGraph::half_edge_of(na));
      const int qb = QuadGraph::quad_of(QuadGraph::half_edge_of(nb));
      if (s.seen_a[qa]) {
        if (s.owner_b[qb] != qa) return false;
        continue;
      }
      if (s.owner_b[qb] >= 0) return false;
      if (!map_corner(a, na, b, nb, 2, fwd, s.inverse) ||
          !map_corner(a, na, b, nb, 3, fwd, s.inverse))
        return false;
      s.seen_a[qa] = 1;
      s.owner_b[qb] = qa;
      s.queue_a.push_back(na);
      s.queue_b.push_back(nb);
    }
  }
  return true;
}

std::vector<SurfaceMap> automorphisms(const QuadGraph& g, std::size_t max_elements) {
  std::vector<int> comp, first;
  const int nc = quad_components(g, comp, first);
  // maps[c][c2]: the maps of component c onto component c2.
  std::vector<std::vector<std::vector<std::pair<std::vector<int>, bool>>>> maps(
      nc, std::vector<std::vector<std::pair<std::vector<int>, bool>>>(nc));
  for (int c = 0; c < nc; ++c)
    for (int c2 = 0; c2 < nc; ++c2) component_maps(g, first[c], g, comp, c2, maps[c][c2]);
  // Depth-first over the components' images; the identity comes first
  // because each component's own identity is its first map onto itself
  // (the fixed dart maps onto itself before any other dart of its quad).
  std::vector<SurfaceMap> group;
  std::vector<int> local(g.num_vertices(), -1);
  std::vector<char> used(nc, 0);
  std::vector<int> order(nc);
  std::iota(order.begin(), order.end(), 0);
  auto rec = [&](auto&& self, int c, bool preserves) -> void {
    if (c == nc) {
      if (group.size() == max_elements)
        throw std::length_error("the surface has more than " + std::to_string(max_elements) +
                                " automorphisms");
      group.push_back(to_labels(g, g, local, preserves));
      return;
    }
    for (int k = 0; k < nc; ++k) {
      const int c2 = (c + k) % nc;  // c onto itself first
      if (used[c2]) continue;
      used[c2] = 1;
      for (const auto& [m, pres] : maps[c][c2]) {
        for (int v = 0; v < g.num_vertices(); ++v)
          if (m[v] >= 0) local[v] = m[v];
        self(self, c + 1, preserves && pres);
      }
      used[c2] = 0;
    }
  };
  rec(rec, 0, true);
  return group;
}

std::vector<SurfaceMap> automorphisms(const QuadMesh& m, std::size_t max_elements) {
  QuadGraph g;
  g.build(m.quads());
  return automorphisms(g, max_elements);
}

std::optional<SurfaceMap> isomorphism(const QuadGraph& a, const QuadGraph& b) {
  if (a.num_quads() != b.num_quads() || a.num_vertices() != b.num_vertices()) return std::nullopt;
  std::vector<int> ca, fa, cb, fb;
  const int na = quad_components(a, ca, fa), nb = quad_components(b, cb, fb);
  if (na != nb) return std::nullopt;
  std::vector<int> local(a.num_vertices(), -1), part;
  std::vector<char> used(nb, 0);
  bool preserves = true;
  // Components of a in turn onto an unused component of b; the first
  // success for each is kept (isomorphic components are interchangeable).
  for (int c = 0; c < na; ++c) {
    bool found = false;
    for (int c2 = 0; c2 < nb && !found; ++c2) {
      if (used[c2]) continue;
      for (int h = 0; h < b.num_half_edges() && !found; ++h) {
        if (cb[QuadGraph::quad_of(h)] != c2) continue;
        for (int mir = 0; mir < 2 && !found; ++mir)
          if (extend_from_darts(a, QuadGraph::dart(4 * fa[c], false), b, QuadGraph::dart(h, mir),
                                part)) {
            found = true;
            used[c2] = 1;
            preserves = preserves && mir == 0;
            for (int v = 0; v < a.num_vertices(); ++v)
              if (part[v] >= 0) local[v] = part[v];
          }
      }
    }
    if (!found) return std::nullopt;
  }
  return to_labels(a, b, local, preserves);
}

std::optional<SurfaceMap> isomorphism(const QuadMesh& a, const QuadMesh& b) {
  QuadGraph ga, gb;
  ga.build(a.quads());
  gb.build(b.quads());
  return isomorphism(ga, gb);
}

int image_quad(const QuadGraph& g, const SurfaceMap& map, int q) {
  const Quad c = g.quad_labels(q);
  const int a = g.local(map.image[c[0]]), b = g.local(map.image[c[1]]);
  const int h = map.preserves_orientation ? g.half_edge(a, b) : g.half_edge(b, a);
  return h < 0 ? -1 : QuadGraph::quad_of(h);
}

Orbits orbits(const QuadGraph& g, const std::vector<SurfaceMap>& group) {
  const int nv = g.num_vertices(), nq = g.num_quads();
  std::vector<int> vroot(nv), qroot(nq);
  std::iota(vroot.begin(), vroot.end(), 0);
  std::iota(qroot.begin(), qroot.end(), 0);
  auto find = [](std::vector<int>& p, int x) {
    while (p[x] != x) x = p[x] = p[p[x]];
    return x;
  };
  auto unite = [&](std::vector<int>& p, int x, int y) {
    x = find(p, x), y = find(p, y);
    if (x != y) p[std::max(x, y)] = std::min(x, y);
  };
  for (const SurfaceMap& m : group) {
    for (int v = 0; v < nv; ++v) unite(vroot, v, g.local(m.image[g.label(v)]));
    for (int q = 0; q < nq; ++q) unite(qroot, q, image_quad(g, m, q));
  }
  Orbits o;
  int max_label = -1;
  for (int v = 0; v < nv; ++v) max_label = std::max(max_label, g.label(v));
  o.vertex.assign(static_cast<std::size_t>(max_label + 1), -1);
  // Number orbits by their smallest label / quad.
  std::vector<int> by_label(nv);
  std::iota(by_label.begin(), by_label.end(), 0);
  std::sort(by_label.begin(), by_label.end(),
            [&](int x, int y) { return g.label(x) < g.label(y); });
  std::vector<int> number(nv, -1);
  for (int v : by_label) {
    int& n = number[find(vroot, v)];
    if (n < 0) n = o.num_vertex_orbits++;
    o.vertex[g.label(v)] = n;
  }
  std::vector<int> qnumber(nq, -1);
  o.quad.assign(nq, -1);
  for (int q = 0; q < nq; ++q) {
    int& n = qnumber[find(qroot, q)];
    if (n < 0) n = o.num_quad_orbits++;
    o.quad[q] = n;
  }
  return o;
}

}  // namespace hexcp::sym
