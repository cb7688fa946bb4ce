// hexcp — geometry: element quality of trilinear hexahedra, the scaled
// Jacobian as VTK's vtkMeshQuality (HexScaledJacobian) and the Verdict
// library (v_hex_scaled_jacobian; Knupp 2000, "Achieving finite element
// mesh quality via optimization of the Jacobian matrix norm") compute it.
//
// Definition (Verdict, as in VTK 9.1). A hexahedron in VTK order has 9
// Jacobian frames, each three vectors (a, b, c):
//   - at corner k, the three edges leaving it, in the order of
//     `hex_frames` (corner 0: v1-v0, v3-v0, v4-v0), right-handed for a
//     positively oriented hexahedron;
//   - at the centre, the three principal axes (the sum of the four edges
//     parallel to each axis of the reference cube).
// The scaled Jacobian of a frame is det(a, b, c) / (|a| |b| |c|), in
// [-1, 1]; the hexahedron's is the minimum over its 9 frames (1 for a
// cube, 0 for a flat corner, < 0 for an inverted one). Verdict's quirks
// are kept so that the numbers are VTK's: if any frame vector has squared
// length <= 1e-30 (a collapsed edge) the value is 1e30 (VERDICT_DBL_MAX),
// and results are clamped to [-1e30, 1e30].
//
// Positive scaled Jacobians at the 9 points are what VTK checks; they are
// necessary, not sufficient, for the trilinear map to be invertible
// everywhere in the cell (Johnen et al. 2017 give the exact test).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "mesh/types.hpp"

namespace hexcp {

/// One Jacobian frame: vector j is sum_i coeff[j][i] * p[i] over the 8
/// vertices of the hexahedron.
using HexFrame = std::array<std::array<int, 8>, 3>;

/// The 9 frames in Verdict's order: the centre first, then corners 0..7.
extern const std::array<HexFrame, 9> hex_frames;

/// Verdict's value for a collapsed edge (VERDICT_DBL_MAX).
inline constexpr double verdict_dbl_max = 1e30;

/// Scaled Jacobian of the hexahedron with these 8 points (VTK order).
double hex_scaled_jacobian(const std::array<Vec3, 8>& p);

/// The 8 points of hexahedron h.
std::array<Vec3, 8> hex_points(const std::vector<Vec3>& points, const Hex& h);

/// A cell is degenerate when its scaled Jacobian is within this distance
/// of 0 (or it has a collapsed edge), inverted when below -tolerance, and
/// valid when above it: far from rounding noise, so that VTK, computing
/// the same formula, agrees on the sign.
inline constexpr double quality_tolerance = 1e-9;

struct CellQuality {
  int hex = 0;  ///< 0-based
  double scaled_jacobian = 0;
};

struct QualityReport {
  long hexes = 0;
  /// Over all hexahedra; a collapsed cell counts as 0 here (its Verdict
  /// value 1e30 is in `worst`).
  double min = 0, max = 0, median = 0;
  long inverted = 0;    ///< scaled Jacobian < -quality_tolerance
  long degenerate = 0;  ///< |scaled Jacobian| <= quality_tolerance, or a collapsed edge
  std::vector<CellQuality> worst;  ///< the lowest cells, lowest first
  /// Every hexahedron has a scaled Jacobian > quality_tolerance.
  bool valid() const { return hexes > 0 && inverted == 0 && degenerate == 0; }
};

/// Scaled Jacobians of all hexahedra, in order (Verdict's values).
std::vector<double> scaled_jacobians(const std::vector<Vec3>& points,
                                     const std::vector<Hex>& hexes);

/// Minimum, maximum, median (the mean of the two middle values for an even
/// count), the inverted and degenerate counts and the `num_worst` lowest
/// cells. Every vertex index of `hexes` must be < points.size().
QualityReport mesh_quality(const std::vector<Vec3>& points, const std::vector<Hex>& hexes,
                           std::size_t num_worst = 5);

}  // namespace hexcp
