// hexcp tests — polycube surfaces with their lattice points as vertex
// labels, for crafted surfaces (the shelling tests: a flip's hexahedron is
// a cell, the surface after it the polycube without that cell). The quads
// are those of polycube_surface (polycube.hpp); only the labels differ.
#pragma once

#include <map>
#include <set>
#include <utility>
#include <vector>

#include "mesh/quad_mesh.hpp"
#include "polycube.hpp"

namespace hexcp::test {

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

/// The boundary of a union of cells; the lattice points `ids` already holds
/// keep their numbers (so that two surfaces can be compared), the others
/// are numbered after them. Every point of `ids` must be on the surface.
inline Polycube polycube(const std::set<Cell>& cells, std::map<Cell, int> ids = {}) {
  const MeshData d = polycube_surface({cells.begin(), cells.end()}, "lattice polycube");
  Polycube p;
  p.point_id = std::move(ids);
  p.data.source = d.source;
  p.data.points.resize(p.point_id.size());
  for (auto& [pt, id] : p.point_id) p.data.points[id] = {double(pt[0]), double(pt[1]), double(pt[2])};
  std::vector<int> label(d.points.size());
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    const Cell pt{int(d.points[i].x), int(d.points[i].y), int(d.points[i].z)};
    auto [it, fresh] = p.point_id.emplace(pt, static_cast<int>(p.data.points.size()));
    if (fresh) p.data.points.push_back(d.points[i]);
    label[i] = it->second;
  }
  for (const Quad& q : d.quads) p.data.quads.push_back({label[q[0]], label[q[1]], label[q[2]], label[q[3]]});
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
