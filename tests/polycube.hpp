// hexcp tests: boundaries of polycubes (unions of unit cells), with the
// lattice points as vertex labels, for crafted surfaces.
#pragma once

#include <array>
#include <map>
#include <set>
#include <vector>

#include "mesh/hex_pattern.hpp"
#include "mesh/quad_mesh.hpp"

namespace hexcp::test {

using Cell = std::array<int, 3>;

struct Polycube {
  MeshData data;                 ///< points and outward quads
  std::map<Cell, int> point_id;  ///< lattice point -> vertex
  /// The 8 vertices of a cell in VTK order (-1 where a point is not a vertex).
  Hex cell_hex(const Cell& c) const {
    Hex h;
    for (int i = 0; i < 8; ++i) {
      const Cell p{c[0] + corner[i][0], c[1] + corner[i][1], c[2] + corner[i][2]};
      auto it = point_id.find(p);
      h[i] = it == point_id.end() ? -1 : it->second;
    }
    return h;
  }
  static constexpr int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                       {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
};

/// The boundary of a union of cells, with the given lattice points numbered
/// first (in order) when `ids` already holds them.
inline Polycube polycube(const std::set<Cell>& cells, std::map<Cell, int> ids = {}) {
  // Outward neighbour of each cube face (cube::faces order).
  static constexpr int dir[6][3] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
  Polycube p;
  p.point_id = std::move(ids);
  p.data.points.resize(p.point_id.size());
  for (auto& [pt, id] : p.point_id) p.data.points[id] = {double(pt[0]), double(pt[1]), double(pt[2])};
  auto id_of = [&](const Cell& pt) {
    auto [it, fresh] = p.point_id.emplace(pt, static_cast<int>(p.data.points.size()));
    if (fresh) p.data.points.push_back({double(pt[0]), double(pt[1]), double(pt[2])});
    return it->second;
  };
  for (const Cell& c : cells)
    for (int f = 0; f < 6; ++f) {
      if (cells.count({c[0] + dir[f][0], c[1] + dir[f][1], c[2] + dir[f][2]})) continue;
      Quad q;
      for (int t = 0; t < 4; ++t) {
        const int i = cube::faces[f][t];
        q[t] = id_of({c[0] + Polycube::corner[i][0], c[1] + Polycube::corner[i][1],
                      c[2] + Polycube::corner[i][2]});
      }
      p.data.quads.push_back(q);
    }
  // Drop points no quad uses (kept from `ids`) by requiring callers to pass
  // only points of the surface.
  return p;
}

/// An axis-aligned block of a x b x c cells.
inline std::set<Cell> block(int a, int b, int c) {
  std::set<Cell> s;
  for (int x = 0; x < a; ++x)
    for (int y = 0; y < b; ++y)
      for (int z = 0; z < c; ++z) s.insert({x, y, z});
  return s;
}

}  // namespace hexcp::test
