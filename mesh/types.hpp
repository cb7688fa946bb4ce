// hexcp — mesh core: plain value types shared by every layer.
//
// Vertex indices are 0-based in memory and 1-based in files. A quad is an
// oriented 4-cycle (a, b, c, d); a hexahedron follows VTK_HEXAHEDRON / MEDIT
// order: v0..v3 one face, v4..v7 the opposite face, v(i+4) joined to v(i).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace hexcp {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

using Quad = std::array<int, 4>;
using Hex = std::array<int, 8>;

/// A quad as a vertex set: its 4 labels sorted, 16 bits each (labels below
/// 65536), so that the same 4 vertices in any order give the same key.
inline std::uint64_t quad_key(int a, int b, int c, int d) {
  int v[4] = {a, b, c, d};
  for (int i = 1; i < 4; ++i)  // insertion sort of 4
    for (int j = i; j > 0 && v[j - 1] > v[j]; --j) std::swap(v[j - 1], v[j]);
  std::uint64_t k = 0;
  for (int x : v) k = k << 16 | static_cast<std::uint16_t>(x);
  return k;
}
inline std::uint64_t quad_key(const Quad& q) { return quad_key(q[0], q[1], q[2], q[3]); }

/// Raw mesh data as read from a file, before any validation. The *_line
/// vectors hold the 1-based source line of each element (0 if unknown), so
/// that validation errors can name "file:line".
struct MeshData {
  std::string source;  ///< file name used in messages
  std::vector<Vec3> points;
  std::vector<Quad> quads;
  std::vector<Hex> hexes;
  std::vector<int> point_line;
  std::vector<int> quad_line;
  std::vector<int> hex_line;
};

}  // namespace hexcp
