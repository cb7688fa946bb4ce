// hexcp — shelling: tables derived from the combinatorial cube
// (mesh/hex_pattern.hpp) that walking a pattern or a hexahedron needs.
#pragma once

#include <array>
#include <utility>

#include "mesh/hex_pattern.hpp"
#include "mesh/pair_relations.hpp"

namespace hexcp::shell {

struct CubeTables {
  /// across[f][j] = (g, m): face g meets face f along the edge from corner j
  /// to corner j + 1 of f, which is the edge from corner m + 1 to corner m
  /// of g (the two faces run along it in opposite directions).
  std::array<std::array<std::pair<int, int>, 4>, 6> across{};
  /// Bit f: face f holds vertex i / edge e (cube::edges order).
  std::array<unsigned, 8> vertex_faces{};
  std::array<unsigned, 12> edge_faces{};
  /// The neighbour of corner t of face f that is not in f.
  std::array<std::array<int, 4>, 6> off_face{};
};

constexpr CubeTables make_cube_tables() {
  CubeTables t{};
  const auto& F = cube::faces;
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < 4; ++j) {
      const int a = F[f][j], b = F[f][(j + 1) & 3];
      for (int g = 0; g < 6; ++g)
        for (int m = 0; m < 4; ++m)
          if (F[g][m] == b && F[g][(m + 1) & 3] == a) t.across[f][j] = {g, m};
      t.vertex_faces[a] |= 1u << f;
      for (int e = 0; e < 12; ++e) {
        const auto [u, w] = cube::edges[e];
        if ((u == a && w == b) || (u == b && w == a)) t.edge_faces[e] |= 1u << f;
      }
      for (int v = 0; v < 8; ++v) {
        bool in_face = false;
        for (int k = 0; k < 4; ++k) in_face = in_face || F[f][k] == v;
        if (!in_face && cube::kind[a][v] == cube::PairKind::Edge) t.off_face[f][j] = v;
      }
    }
  return t;
}

inline constexpr CubeTables tables = make_cube_tables();

/// The relation (mesh/pair_relations.hpp) a pair of kind k of a hexahedron
/// is in: an edge in E, a face diagonal in D_Q, an interior diagonal in D_H.
constexpr PairRelations::Rel relation_of(cube::PairKind k) {
  return k == cube::PairKind::Edge           ? PairRelations::E
         : k == cube::PairKind::FaceDiagonal ? PairRelations::DQ
                                             : PairRelations::DH;
}

}  // namespace hexcp::shell
