// hexcp — construct: the buffer cells' surfaces.
#include "construct/buffer_cell.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace hexcp::construct {

const char* role::kind(int label) {
  if (label < 4) return "top";
  if (label < 8) return "bottom";
  if (label < 12) return "edge-midpoint";
  if (label == diag) return "diagonal-midpoint";
  if (label < 15) return "triangle-centre";
  if (label < 23) return "vertical";
  return "wall-centre";
}

std::array<int, 3> triangle_corners(int diagonal, int k) {
  const int b = (diagonal + 1 + 2 * k) & 3;
  return {(b + 3) & 3, b, (b + 1) & 3};
}

const char* family_name(CellFamily f) { return f == CellFamily::Erickson ? "erickson" : "eppstein"; }

std::vector<Quad> wall_quads(const CellConfig& c, int i) {
  const int j = (i + 1) & 3;
  const bool odd = (c.odd_walls >> i) & 1;
  // u: the end of colour 0 (fewer segments), v: of colour 1.
  const bool i_is_u = c.colour(i) == 0;
  const int u = i_is_u ? i : j, v = i_is_u ? j : i;
  const int tu = role::top(u), tv = role::top(v), u1 = role::vertical(u, 0), v1 = role::vertical(v, 0),
            v2 = role::vertical(v, 1), bu = role::bottom(u), bv = role::bottom(v), m = role::mid(i);
  // Every vertex inside a vertical (u1, v1, v2) has an edge into the wall
  // in both tilings: otherwise the two walls on a vertical would give two
  // quads with the same diagonal (its neighbours on the vertical), and the
  // cell would have no mesh (two hexahedra meeting in a face diagonal).
  if (c.family == CellFamily::Eppstein) {  // u - bu is one segment, v - v1 - bv two
    if (!odd) return {{tu, tv, v1, bu}, {v1, bv, m, bu}};
    const int w = role::wall(i);
    return {{w, tu, tv, v1}, {w, v1, bv, m}, {w, m, bu, tu}};
  }
  if (!odd) return {{tu, tv, v1, u1}, {u1, v1, v2, bu}, {v2, bv, m, bu}};
  const int w = role::wall(i);
  return {{u1, tu, tv, v1}, {w, u1, v1, v2}, {w, v2, bv, m}, {w, m, bu, u1}};
}

namespace {

/// The six bottom quads (two triangles, each cut into three).
void add_bottom(int diagonal, std::vector<Quad>* quads) {
  for (int k = 0; k < 2; ++k) {
    const auto [a, b, c] = triangle_corners(diagonal, k);
    const int cen = role::centre(k), mab = role::mid(a), mbc = role::mid(b);
    quads->push_back({role::bottom(b), mbc, cen, mab});
    quads->push_back({role::bottom(a), mab, cen, role::diag});
    quads->push_back({role::bottom(c), role::diag, cen, mbc});
  }
}

/// Orients every quad like quads[0] (breadth-first across edges); throws
/// std::logic_error if the quads are not a closed orientable surface.
void orient_like_first(std::vector<Quad>* quads) {
  std::map<std::pair<int, int>, std::vector<int>> by_edge;
  for (int q = 0; q < static_cast<int>(quads->size()); ++q)
    for (int k = 0; k < 4; ++k) {
      const int a = (*quads)[q][k], b = (*quads)[q][(k + 1) & 3];
      by_edge[{std::min(a, b), std::max(a, b)}].push_back(q);
    }
  std::vector<char> done(quads->size(), 0);
  std::vector<int> queue{0};
  done[0] = 1;
  for (std::size_t at = 0; at < queue.size(); ++at) {
    const Quad q = (*quads)[queue[at]];
    for (int k = 0; k < 4; ++k) {
      const int a = q[k], b = q[(k + 1) & 3];
      const auto& two = by_edge[{std::min(a, b), std::max(a, b)}];
      if (two.size() != 2) throw std::logic_error("buffer cell: an edge not in two quads");
      const int r = two[0] == queue[at] ? two[1] : two[0];
      Quad& rq = (*quads)[r];
      bool same = false;  // r runs a -> b as q does: reverse it
      for (int t = 0; t < 4; ++t) same |= rq[t] == a && rq[(t + 1) & 3] == b;
      if (done[r]) {
        if (same) throw std::logic_error("buffer cell: not orientable");
        continue;
      }
      if (same) std::reverse(rq.begin(), rq.end());
      done[r] = 1;
      queue.push_back(r);
    }
  }
  if (queue.size() != quads->size()) throw std::logic_error("buffer cell: not connected");
}

void place_on_cube(CellSurface* c) {
  static constexpr double sx[4] = {0, 1, 1, 0}, sy[4] = {0, 0, 1, 1};
  auto at = [](int i) { return Vec3{sx[i & 3], sy[i & 3], 0}; };
  auto mix = [](Vec3 a, Vec3 b, double t) {
    return Vec3{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
  };
  for (int i = 0; i < 4; ++i) {
    Vec3 t = at(i);
    t.z = 1;
    c->cube[role::top(i)] = t;
    c->cube[role::bottom(i)] = at(i);
    // The bottom edge's midpoint a little up and in: on the straight edge
    // every hexahedron at it would have a flat corner (the wall's angle
    // there is 180 degrees), and no placement in the cube would be valid.
    Vec3 m = mix(mix(at(i), at(i + 1), 0.5), Vec3{0.5, 0.5, 0}, 0.15);
    m.z = 0.1;
    c->cube[role::mid(i)] = m;
    const int inner = c->config.inner_verticals(c->config.colour(i));
    c->cube[role::vertical(i, 0)] = mix(at(i), t, inner == 2 ? 2.0 / 3 : 0.5);
    c->cube[role::vertical(i, 1)] = mix(at(i), t, 1.0 / 3);
    Vec3 w = mix(at(i), at(i + 1), 0.5);
    w.z = 0.5;
    c->cube[role::wall(i)] = w;
  }
  c->cube[role::diag] = {0.5, 0.5, 0};
  for (int k = 0; k < 2; ++k) {
    const auto tri = triangle_corners(c->config.diagonal, k);
    Vec3 s{};
    for (int x : tri) s = {s.x + sx[x] / 3, s.y + sy[x] / 3, 0};
    c->cube[role::centre(k)] = s;
  }
}

}  // namespace

std::string CellSurface::wall_name(int i) const {
  return "wall " + std::to_string(i) + " (" + std::to_string(wall_quads(config, i).size()) + " quads)";
}

CellSurface cell_surface(const CellConfig& config) {
  CellSurface c;
  c.config = config;
  c.quads.push_back({role::top(0), role::top(1), role::top(2), role::top(3)});
  for (int i = 0; i < 4; ++i)
    for (const Quad& q : wall_quads(config, i)) c.quads.push_back(q);
  add_bottom(config.diagonal, &c.quads);
  orient_like_first(&c.quads);
  std::vector<char> used(role::count, 0);
  for (const Quad& q : c.quads)
    for (int v : q) used[v] = 1;
  for (int v = 0; v < role::count; ++v)
    if (used[v]) c.labels.push_back(v);
  place_on_cube(&c);
  return c;
}

std::vector<CellConfig> all_configs(CellFamily family) {
  std::vector<CellConfig> out;
  for (int k = 0; k < num_config_keys; ++k) {
    const CellConfig c = CellConfig::from_key(k);
    if (c.family == family && c.odd_count() % 2 == 1) out.push_back(c);
  }
  return out;
}

}  // namespace hexcp::construct
