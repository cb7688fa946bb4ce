// hexcp — construct: the buffer cells of Erickson's construction (thesis
// 5.3; Erickson 2014, after Eppstein 1999), as quad surfaces with roles.
//
// A cell sits between an input quad (its top, corners T0..T3 in the
// quad's outward orientation) and the six quads into which the quad's two
// triangles are cut on the inner surface (its bottom: corners B0..B3, the
// midpoints M0..M3 of the edges i -> i+1, the midpoint D of the diagonal,
// the centres C0, C1 of the triangles). Each corner's vertical edge Ti-Bi
// is cut by the corner's colour (the input is bipartite): colour 0 into 2
// segments (one vertex Ui0 between), colour 1 into 3 (Ui0 above Ui1). So
// the wall over edge i is an octagon (1 + 2 + 2 + 3 segments), meshed by 3
// quads or, where the wall is odd (in the T-join), by 4 with one interior
// vertex Wi (of degree 3). A cell with s odd walls has 19 + s quads and 21 + s vertices; s is
// odd so that the count is even. The wall's meshing depends only on its
// colours, so the two cells on an edge agree on it.
//
// That is the Erickson family of cells (thesis 5.3, Table 5.2: 20 and 22
// quads). The Eppstein family cuts the verticals into 1 and 2 segments
// (Eppstein 1999): hexagonal walls of 2 quads, or 3 around a centre of
// degree 3; 15 + s quads and 17 + s vertices (16 / 18 quads).
//
// A cell's configuration is the family, the colour of corner 0, the
// diagonal (0: from corner 0 to 2, 1: from 1 to 3) and the odd walls:
// 2 x 2 x 2 x 8 = 64 of them, which fall into a few isomorphism classes
// (the cell types).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/types.hpp"

namespace hexcp::construct {

/// Local labels of a cell's boundary vertices (unused ones are absent).
namespace role {
inline constexpr int top(int i) { return i; }
inline constexpr int bottom(int i) { return 4 + i; }
inline constexpr int mid(int i) { return 8 + i; }  ///< bottom midpoint of edge i -> i+1
inline constexpr int diag = 12;                    ///< bottom midpoint of the diagonal
inline constexpr int centre(int k) { return 13 + k; }  ///< triangle k's centre
inline constexpr int vertical(int i, int j) { return 15 + 2 * i + j; }  ///< j = 0 upper, 1 lower
inline constexpr int wall(int i) { return 23 + i; }  ///< centre of odd wall i
inline constexpr int count = 27;
/// "top", "bottom", "vertical", "edge-midpoint", "diagonal-midpoint",
/// "triangle-centre", "wall-centre".
const char* kind(int label);
}  // namespace role

/// How the verticals are cut: 2 and 3 segments, or 1 and 2.
enum class CellFamily { Erickson = 0, Eppstein = 1 };
const char* family_name(CellFamily f);

struct CellConfig {
  CellFamily family = CellFamily::Erickson;
  int colour0 = 0;   ///< colour of corner 0 (corners alternate)
  int diagonal = 0;  ///< 0: corners 0-2, 1: corners 1-3
  unsigned odd_walls = 1;  ///< bit i: wall i (edge i -> i+1) has 4 quads; odd popcount
  /// 0..127, a dense key.
  int key() const {
    return (static_cast<int>(family) << 6) | (colour0 << 5) | (diagonal << 4) | static_cast<int>(odd_walls & 15u);
  }
  static CellConfig from_key(int k) {
    return {static_cast<CellFamily>((k >> 6) & 1), (k >> 5) & 1, (k >> 4) & 1, static_cast<unsigned>(k & 15)};
  }
  int colour(int corner) const { return (colour0 + corner) & 1; }
  /// Vertices inside the vertical of a corner of colour c: 1 or 2 (Erickson), 0 or 1 (Eppstein).
  int inner_verticals(int c) const { return c + (family == CellFamily::Erickson ? 1 : 0); }
  int odd_count() const { return __builtin_popcount(odd_walls & 15u); }
};
inline constexpr int num_config_keys = 128;

/// Triangle k (0, 1) of a quad split by `diagonal`, as corners (a, b, c):
/// b is the corner off the diagonal, a = b - 1, c = b + 1 (mod 4), so the
/// triangle runs the quad's way.
std::array<int, 3> triangle_corners(int diagonal, int k);

struct CellSurface {
  CellConfig config;
  /// Quads over local labels, oriented consistently, the top (T0 T1 T2 T3)
  /// first and as given: outward when the top is the input quad outward.
  std::vector<Quad> quads;
  std::vector<int> labels;  ///< the local labels used, increasing
  /// Position of each local label on the unit cube [0,1]^3 (top z = 1,
  /// corner i at the square's corner i counter-clockwise from (0,0)).
  std::array<Vec3, role::count> cube{};
  std::string wall_name(int i) const;
};

/// The surface of the cell of `config`.
CellSurface cell_surface(const CellConfig& config);

/// The quads of wall i over local labels, unoriented: an octagon in 3
/// quads, or 4 with wall(i) when `odd` (Erickson); a hexagon in 2, or 3
/// around wall(i) (Eppstein). The colours fix which end has more segments.
std::vector<Quad> wall_quads(const CellConfig& c, int i);

/// Every configuration of the family with an odd number of odd walls (32).
std::vector<CellConfig> all_configs(CellFamily family);

}  // namespace hexcp::construct
