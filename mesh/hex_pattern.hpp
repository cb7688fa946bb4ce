// hexcp — mesh core: the combinatorial cube, the pattern every hexahedron
// follows (VTK_HEXAHEDRON order: v0..v3 one face, v4..v7 the opposite one,
// v(i+4) joined to v(i)). These tables are the "pair tables" of the model:
// each of the 28 pairs of cube vertices is exactly one of an edge (12), a
// face diagonal (12) or an interior diagonal (4).
#pragma once

#include <array>
#include <bit>

namespace hexcp::cube {

enum class PairKind : unsigned char { None = 0, Edge = 1, FaceDiagonal = 2, HexDiagonal = 3 };

/// The 12 edges.
inline constexpr std::array<std::array<int, 2>, 12> edges{{
    {0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};

/// The 6 faces, each oriented outward (right-hand rule, positive VTK
/// Jacobian): as a cycle seen from outside the cube it runs counterclockwise.
inline constexpr std::array<std::array<int, 4>, 6> faces{{
    {0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};

/// The 4 interior diagonals.
inline constexpr std::array<std::array<int, 2>, 4> hex_diagonals{{{0, 6}, {1, 7}, {2, 4}, {3, 5}}};

/// Colour pattern of a bipartite cube: v0, v2, v5, v7 against v1, v3, v4, v6.
inline constexpr std::array<int, 8> colour{0, 1, 0, 1, 1, 0, 1, 0};

/// kind[i][j] for i != j.
constexpr std::array<std::array<PairKind, 8>, 8> make_kinds() {
  std::array<std::array<PairKind, 8>, 8> k{};
  for (auto& row : k)
    for (auto& e : row) e = PairKind::None;
  for (auto [a, b] : edges) k[a][b] = k[b][a] = PairKind::Edge;
  for (auto f : faces) {
    k[f[0]][f[2]] = k[f[2]][f[0]] = PairKind::FaceDiagonal;
    k[f[1]][f[3]] = k[f[3]][f[1]] = PairKind::FaceDiagonal;
  }
  for (auto [a, b] : hex_diagonals) k[a][b] = k[b][a] = PairKind::HexDiagonal;
  return k;
}
inline constexpr auto kind = make_kinds();

/// The face opposite face f (in `faces` order: (0,1), (2,4), (3,5)).
inline constexpr std::array<int, 6> opposite_face{1, 0, 4, 5, 2, 3};

/// Whether the set of faces `shared` (bit f = faces[f]) is a disk: 1 to 5
/// faces, connected, and not the 4 faces around an axis. These are the six
/// ways a hexahedron of a shelling meets the ones before it (thesis,
/// Figure 32: 1 face, 2 adjacent faces, 3 around a vertex, 3 in a row, 4,
/// 5), and the six patterns of a quad flip.
constexpr bool faces_form_disk(unsigned shared) {
  const int n = std::popcount(shared);
  if (n == 0 || n == 6) return false;
  if (n == 2) return !(shared & (1u << opposite_face[std::countr_zero(shared)]));
  if (n == 4) {
    // The complement is 2 faces: a disk iff they are adjacent.
    const unsigned c = ~shared & 63u;
    return !(c & (1u << opposite_face[std::countr_zero(c)]));
  }
  return true;  // 1, 3 or 5 faces of a cube are always a disk
}

}  // namespace hexcp::cube
