// hexcp — construct: Erickson's construction.
#include "construct/erickson.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "construct/diagonals.hpp"
#include "construct/quad_sides.hpp"
#include "construct/t_join.hpp"
#include "mesh/error.hpp"
#include "mesh/vec3.hpp"

namespace hexcp::construct {

namespace {

/// The global labels of every role of the construction's fixed vertices.
struct Labels {
  int nb = 0, next = 0;
  std::vector<int> inner, vertical, edge_mid, diag_mid, tri_centre, apex_mid, cone_edge, cone_diag,
      tet_centre, wall_centre;
  int apex = -1;
  int take(int k = 1) {
    const int at = next;
    next += k;
    return at;
  }
};

Labels allocate(const QuadMesh& b, const std::vector<char>& odd, CellFamily family) {
  Labels l;
  const int nb = b.num_vertices(), nq = b.num_quads(), ne = b.num_edges();
  l.nb = l.next = nb;
  auto block = [&](std::vector<int>& v, int n, int each) {
    v.resize(n);
    for (int i = 0; i < n; ++i) v[i] = l.take(each);
  };
  block(l.inner, nb, 1);
  l.vertical.resize(nb);
  const CellConfig cells{family, 0, 0, 1};
  for (int v = 0; v < nb; ++v) l.vertical[v] = l.take(cells.inner_verticals(b.colouring()[v]));
  block(l.edge_mid, ne, 1);
  block(l.diag_mid, nq, 1);
  block(l.tri_centre, 2 * nq, 1);
  l.apex = l.take();
  block(l.apex_mid, nb, 1);
  block(l.cone_edge, ne, 1);
  block(l.cone_diag, nq, 1);
  block(l.tet_centre, 2 * nq, 1);
  l.wall_centre.assign(ne, -1);
  for (int e = 0; e < ne; ++e)
    if (odd[e]) l.wall_centre[e] = l.take();
  return l;
}

/// Global label of local role label r of quad q's cell.
int global_of(const Labels& l, const QuadMesh& b, const QuadSides& s, int q, int r) {
  const Quad& c = b.quads()[q];
  if (r < 4) return c[r];
  if (r < 8) return l.inner[c[r - 4]];
  if (r < 12) return l.edge_mid[s.edge[4 * q + r - 8]];
  if (r == role::diag) return l.diag_mid[q];
  if (r < 15) return l.tri_centre[2 * q + r - 13];
  if (r < 23) return l.vertical[c[(r - 15) / 2]] + (r - 15) % 2;
  return l.wall_centre[s.edge[4 * q + r - 23]];
}

/// The 4 hexahedra of the tetrahedron over triangle k of quad q.
void split_tetrahedron(const Labels& l, const QuadMesh& b, const QuadSides& s, int q, int diagonal, int k,
                       std::vector<Hex>* out) {
  const auto [a, bb, c] = triangle_corners(diagonal, k);
  const Quad& qv = b.quads()[q];
  const int x[4] = {-1, qv[a], qv[bb], qv[c]};  // tetrahedron (apex, a', b', c'), positive
  auto vertex = [&](int i) { return i == 0 ? l.apex : l.inner[x[i]]; };
  auto mid = [&](int i, int j) {
    if (i > j) std::swap(i, j);
    if (i == 0) return l.apex_mid[x[j]];
    if (i == 1 && j == 2) return l.edge_mid[s.edge[4 * q + a]];
    if (i == 2 && j == 3) return l.edge_mid[s.edge[4 * q + bb]];
    return l.diag_mid[q];  // (1, 3): the diagonal
  };
  auto face = [&](int i, int j, int m) {  // the face without vertex 6 - i - j - m
    switch (6 - i - j - m) {
      case 0: return l.tri_centre[2 * q + k];
      case 1: return l.cone_edge[s.edge[4 * q + bb]];  // (apex, b', c')
      case 2: return l.cone_diag[q];                    // (apex, c', a')
      default: return l.cone_edge[s.edge[4 * q + a]];   // (apex, a', b')
    }
  };
  const int z = l.tet_centre[2 * q + k];
  for (int p = 0; p < 4; ++p) {
    int o[3], n = 0;
    for (int i = 0; i < 4; ++i)
      if (i != p) o[n++] = i;
    if (p % 2) std::swap(o[0], o[1]);  // (p, o0, o1, o2) an even permutation of (0, 1, 2, 3)
    out->push_back({vertex(p), mid(p, o[0]), face(p, o[0], o[1]), mid(p, o[1]), mid(p, o[2]),
                    face(p, o[0], o[2]), z, face(p, o[1], o[2])});
  }
}

}  // namespace

std::string construct_refusal(const QuadMesh& b) {
  if (b.components().size() != 1)
    return "the surface has " + std::to_string(b.components().size()) +
           " components: the construction meshes one sphere";
  const QuadMesh::Component& c = b.components().front();
  if (c.genus != 0)
    return "the surface is not a sphere but of genus " + std::to_string(c.genus) +
           " (Euler characteristic " + std::to_string(c.euler) +
           "): the construction meshes spheres (the general case needs Erickson's homology conditions)";
  if (b.num_quads() % 2 != 0) return "no mesh exists: an odd number of quads";
  if (const std::string d = repeated_diagonal(b); !d.empty()) return "no mesh exists: " + d;
  return "";
}

Vec3 kernel_point(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& tris, bool* sees) {
  struct Plane {
    Vec3 n;  // unit, outward
    double d;  // n . x = d on the plane
  };
  std::vector<Plane> planes;
  for (auto [a, b, c] : tris) {
    Vec3 n = cross(points[b] - points[a], points[c] - points[a]);
    const double len = std::sqrt(dot(n, n));
    if (len > 0) planes.push_back({(1 / len) * n, dot((1 / len) * n, points[a])});
  }
  Vec3 x{};
  for (const Vec3& p : points) x = x + (1.0 / static_cast<double>(points.size())) * p;
  double size = 0;
  for (const Vec3& p : points) size = std::max(size, std::sqrt(dot(p - x, p - x)));
  // Subgradient ascent on the smallest inward distance to the planes.
  auto worst = [&](const Vec3& y, int* at) {
    double m = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(planes.size()); ++i)
      if (double dist = planes[i].d - dot(planes[i].n, y); dist < m) m = dist, *at = i;
    return m;
  };
  int at = 0;
  double best = worst(x, &at);
  Vec3 best_x = x;
  const int rounds = planes.size() > 20000 ? 50 : 500;
  for (int r = 0; r < rounds && !planes.empty(); ++r) {
    if (best > 1e-9 * size && r > 0) break;
    const Vec3 y = x - (0.1 * size / (1 + r)) * planes[at].n;
    x = y;
    const double m = worst(x, &at);
    if (m > best) best = m, best_x = x;
  }
  *sees = best > 1e-9 * size;
  return best_x;
}

namespace {

/// Coordinates of the fixed vertices (all but the templates' interiors).
void place_fixed(const QuadMesh& b, const Labels& l, const QuadSides& s, const std::vector<int>& diag,
                 Vec3 apex, double scale, CellFamily family, std::vector<Vec3>* p) {
  const int nb = b.num_vertices(), nq = b.num_quads();
  p->assign(l.next, Vec3{});
  for (int v = 0; v < nb; ++v) {
    const Vec3 x = b.points()[v], in = apex + scale * (x - apex);
    (*p)[v] = x;
    (*p)[l.inner[v]] = in;
    const int inner = CellConfig{family, 0, 0, 1}.inner_verticals(b.colouring()[v]);
    if (inner == 1) (*p)[l.vertical[v]] = 0.5 * (in + x);
    if (inner == 2) (*p)[l.vertical[v]] = (1.0 / 3) * (in + 2.0 * x), (*p)[l.vertical[v] + 1] = (1.0 / 3) * (2.0 * in + x);
    (*p)[l.apex_mid[v]] = 0.5 * (apex + in);
  }
  (*p)[l.apex] = apex;
  const auto& edges = b.edges();
  for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
    const Vec3 a = (*p)[l.inner[edges[e][0]]], c = (*p)[l.inner[edges[e][1]]];
    (*p)[l.edge_mid[e]] = 0.5 * (a + c);
    (*p)[l.cone_edge[e]] = (1.0 / 3) * (apex + a + c);
  }
  for (int q = 0; q < nq; ++q) {
    const Quad& c = b.quads()[q];
    const Vec3 d0 = (*p)[l.inner[c[diag[q]]]], d1 = (*p)[l.inner[c[diag[q] + 2]]];
    (*p)[l.diag_mid[q]] = 0.5 * (d0 + d1);
    (*p)[l.cone_diag[q]] = (1.0 / 3) * (apex + d0 + d1);
    for (int k = 0; k < 2; ++k) {
      Vec3 t{};
      for (int i : triangle_corners(diag[q], k)) t = t + (1.0 / 3) * (*p)[l.inner[c[i]]];
      (*p)[l.tri_centre[2 * q + k]] = t;
      (*p)[l.tet_centre[2 * q + k]] = 0.75 * t + 0.25 * apex;
    }
    for (int i = 0; i < 4; ++i) {
      const int e = s.edge[4 * q + i];
      if (l.wall_centre[e] < 0) continue;
      const int u = c[i], v = c[(i + 1) & 3];
      (*p)[l.wall_centre[e]] = 0.25 * ((*p)[u] + (*p)[v] + (*p)[l.inner[u]] + (*p)[l.inner[v]]);
    }
  }
}

/// The trilinear image of cube point u in the cell with top corners t[i]
/// and bottom corners d[i] (corner i at the square's corner i).
Vec3 trilinear(const Vec3 (&t)[4], const Vec3 (&d)[4], Vec3 u) {
  const double w[4] = {(1 - u.x) * (1 - u.y), u.x * (1 - u.y), u.x * u.y, (1 - u.x) * u.y};
  Vec3 top{}, bottom{};
  for (int i = 0; i < 4; ++i) top = top + w[i] * t[i], bottom = bottom + w[i] * d[i];
  return u.z * top + (1 - u.z) * bottom;
}

CellConfig config_of(const QuadMesh& b, const QuadSides& sides, const std::vector<char>& odd, int q, int diagonal,
                     CellFamily family) {
  CellConfig cfg{family, b.colouring()[b.quads()[q][0]], diagonal, 0};
  for (int i = 0; i < 4; ++i) cfg.odd_walls |= odd[sides.edge[4 * q + i]] ? 1u << i : 0u;
  return cfg;
}

/// The cells as small as the templates allow: any diagonal works, and the
/// complement of a T-join is one too (every quad has 4 edges), so each
/// quad takes the diagonal whose cell is smaller, and the odd walls are J
/// or all the other edges, whichever gives fewer hexahedra (with templates
/// smaller for three odd walls than for one, the complement wins).
void choose_cells(const QuadMesh& b, const QuadSides& sides, const TemplateSet& t, const ConstructOptions& o,
                  OddWalls* walls, std::vector<int>* diagonal) {
  auto size = [&](const std::vector<char>& odd, int q, int d) {
    return t.plan(config_of(b, sides, odd, q, d, o.family), o.pillow).hexes.size();
  };
  auto best = [&](const std::vector<char>& odd, std::vector<int>* diag) {
    long total = 0;
    for (int q = 0; q < b.num_quads(); ++q) {
      const std::size_t keep = size(odd, q, (*diag)[q]), other = size(odd, q, 1 - (*diag)[q]);
      if (other < keep) (*diag)[q] = 1 - (*diag)[q];
      total += static_cast<long>(std::min(keep, other));
    }
    return total;
  };
  std::vector<char> complement(walls->odd.size());
  for (std::size_t e = 0; e < complement.size(); ++e) complement[e] = !walls->odd[e];
  std::vector<int> diag2 = *diagonal;
  if (best(complement, &diag2) < best(walls->odd, diagonal)) {
    walls->odd = std::move(complement);
    walls->three_odd = b.num_quads() - walls->three_odd;
    *diagonal = std::move(diag2);
  }
}

}  // namespace

Construction erickson_construct(const QuadMesh& b, const TemplateSet& templates, const ConstructOptions& options) {
  if (const std::string why = construct_refusal(b); !why.empty()) throw InputError(b.source() + ": " + why);
  std::vector<int> diagonal = choose_diagonals(b);
  const QuadSides sides(b);
  OddWalls walls = odd_walls(b, sides);
  choose_cells(b, sides, templates, options, &walls, &diagonal);
  Labels l = allocate(b, walls.odd, options.family);
  Construction out;
  ConstructStats& st = out.stats;
  st.quads = b.num_quads();
  st.input_vertices = b.num_vertices();
  st.cells_by_type.assign(cell_types().size(), 0);
  st.three_odd_cells = walls.three_odd;
  std::vector<std::array<int, 3>> tris;
  for (int q = 0; q < b.num_quads(); ++q)
    for (int k = 0; k < 2; ++k) {
      const auto t = triangle_corners(diagonal[q], k);
      tris.push_back({b.quads()[q][t[0]], b.quads()[q][t[1]], b.quads()[q][t[2]]});
    }
  st.apex = kernel_point(b.points(), tris, &st.apex_sees_every_face);
  place_fixed(b, l, sides, diagonal, st.apex, options.inner_scale, options.family, &out.points);
  std::size_t total = 8 * static_cast<std::size_t>(b.num_quads());
  for (int q = 0; q < b.num_quads(); ++q)
    total += templates.plan(config_of(b, sides, walls.odd, q, diagonal[q], options.family), options.pillow).hexes.size();
  out.hexes.reserve(total);
  for (int q = 0; q < b.num_quads(); ++q)
    for (int k = 0; k < 2; ++k) split_tetrahedron(l, b, sides, q, diagonal[q], k, &out.hexes);
  st.tet_hexes = static_cast<long>(out.hexes.size());
  for (int q = 0; q < b.num_quads(); ++q) {
    const Quad& c = b.quads()[q];
    const CellConfig cfg = config_of(b, sides, walls.odd, q, diagonal[q], options.family);
    const CellPlan& plan = templates.plan(cfg, options.pillow);
    st.cells_by_type[type_of(cfg.key()).index]++;
    int local[role::count];
    for (int r = 0; r < role::count; ++r) local[r] = -1;
    for (int r = 0; r < role::count; ++r)
      if (r < 15 || (r < 23 && (r - 15) % 2 < cfg.inner_verticals(cfg.colour((r - 15) / 2))) ||
          (r >= 23 && (cfg.odd_walls >> (r - 23)) & 1))
        local[r] = global_of(l, b, sides, q, r);
    const int base = l.take(plan.interior);
    out.points.resize(l.next);
    Vec3 top[4], bottom[4];
    for (int i = 0; i < 4; ++i) top[i] = out.points[c[i]], bottom[i] = out.points[l.inner[c[i]]];
    for (int k = 0; k < plan.interior; ++k) out.points[base + k] = trilinear(top, bottom, plan.interior_cube[k]);
    for (Hex h : plan.hexes) {
      for (int& v : h) v = v < role::count ? local[v] : base + (v - role::count);
      out.hexes.push_back(h);
    }
  }
  st.cell_hexes = static_cast<long>(out.hexes.size()) - st.tet_hexes;
  st.hexes = static_cast<long>(out.hexes.size());
  out.num_vertices = l.next;
  st.vertices = l.next;
  return out;
}

}  // namespace hexcp::construct
