// hexcp tests — polycube surfaces: the boundary of a face-connected set of
// unit cubes, written like the bundled examples/data blocks (vertices are
// the grid points in (z, y, x) order, coordinates in units of a cube, each
// cube's uncovered faces as quads in the order of the cube's faces), grown
// by a deterministic pseudo-random walk.
#pragma once

#include <algorithm>
#include <array>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "mesh/types.hpp"
#include "oracle.hpp"

namespace hexcp::test {

using Cell = std::array<int, 3>;  ///< a unit cube by its lowest corner

/// The (z, y, x) order of the bundled blocks.
inline bool zyx_less(const Cell& a, const Cell& b) {
  return std::tie(a[2], a[1], a[0]) < std::tie(b[2], b[1], b[0]);
}

/// `count` face-connected cubes grown from the origin: a cube picked at
/// random gets a neighbour in a random direction, until there are `count`.
/// std::mt19937's sequence is fixed by the standard, so a seed is the same
/// polycube everywhere. Shifted so that the smallest coordinates are 0,
/// sorted in (z, y, x) order.
inline std::vector<Cell> random_polycube(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Cell> cells{{0, 0, 0}};
  while (static_cast<int>(cells.size()) < count) {
    Cell c = cells[rng() % cells.size()];
    const unsigned dir = rng() % 6;
    c[dir / 2] += dir % 2 ? 1 : -1;
    if (std::find(cells.begin(), cells.end(), c) == cells.end()) cells.push_back(c);
  }
  for (int axis = 0; axis < 3; ++axis) {
    int low = cells[0][axis];
    for (const Cell& c : cells) low = std::min(low, c[axis]);
    for (Cell& c : cells) c[axis] -= low;
  }
  std::sort(cells.begin(), cells.end(), zyx_less);
  return cells;
}

/// The boundary of the cubes as raw mesh data (0-based).
inline MeshData polycube_surface(const std::vector<Cell>& cells, const std::string& name) {
  const auto& cube = oracle::cube();
  const std::set<Cell> filled(cells.begin(), cells.end());
  std::vector<std::array<Cell, 4>> quads;  // corners as grid points
  for (const Cell& c : cells)
    for (const auto& face : cube.faces) {
      // The face's axis is the coordinate its corners share; its side, that value.
      int axis = 0;
      for (int a = 0; a < 3; ++a)
        if (cube.corner[face[0]][a] == cube.corner[face[1]][a] &&
            cube.corner[face[0]][a] == cube.corner[face[2]][a])
          axis = a;
      Cell across = c;
      across[axis] += cube.corner[face[0]][axis] ? 1 : -1;
      if (filled.count(across)) continue;
      std::array<Cell, 4> q{};
      for (int i = 0; i < 4; ++i)
        for (int a = 0; a < 3; ++a) q[i][a] = c[a] + cube.corner[face[i]][a];
      quads.push_back(q);
    }
  std::vector<Cell> points;
  for (const auto& q : quads) points.insert(points.end(), q.begin(), q.end());
  std::sort(points.begin(), points.end(), zyx_less);
  points.erase(std::unique(points.begin(), points.end()), points.end());
  MeshData d;
  d.source = name;
  std::map<Cell, int> index;
  for (const Cell& p : points) {
    index[p] = static_cast<int>(d.points.size());
    d.points.push_back({1.0 * p[0], 1.0 * p[1], 1.0 * p[2]});
  }
  for (const auto& q : quads)
    d.quads.push_back({index[q[0]], index[q[1]], index[q[2]], index[q[3]]});
  return d;
}

inline std::string polycube_name(const std::vector<Cell>& cells) {
  std::string s = "polycube";
  for (const Cell& c : cells)
    s +=
        " (" + std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]) + ")";
  return s;
}

}  // namespace hexcp::test
