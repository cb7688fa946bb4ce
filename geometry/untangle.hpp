// hexcp — geometry: untangling, coordinates for the interior vertices of a
// combinatorial mesh that make every hexahedron valid (a positive scaled
// Jacobian at the 9 points where VTK measures it: geometry/quality.hpp), the
// boundary vertices fixed bit for bit.
//
// Method: the regularised barrier of Garanzha, Kaporin, Kudryavtseva,
// Protais, Ray and Sokolov, "Foldover-free maps in 50 lines of code"
// (ACM Trans. Graph. 40(4), 2021), applied to the 9 Jacobian frames of
// every hexahedron. A frame J (its three vectors over a reference length:
// h for the corners, 4h for the centre, h^3 the boundary's bounding box's
// volume per hexahedron) costs
//     f(J) = (1 - theta) tr(J^T J) / (3 chi(det J)^(2/3))
//          +      theta  (det^2 J + 1) / (2 chi(det J)),
// chi(D) = (D + sqrt(eps^2 + D^2)) / 2 (Escobar et al. 2003), which is
// positive for every D: the energy is finite on tangled meshes, and as eps
// shrinks it becomes the barrier (shape: the conformal distortion; size:
// det J near 1) that keeps every frame positive. eps follows the paper's
// rule: after each minimisation, with D_min the smallest det J and sigma =
// max(1 - E/E_prev, 0.1), mu = (1 - sigma) chi(D_min); eps = 2 sqrt(mu (mu -
// D_min)) if D_min < mu, else 1e-10 (the barrier alone, which then smooths).
// Each minimisation is Newton's method with analytic gradient and Hessian,
// each frame's 9x9 Hessian projected onto the positive semi-definite cone
// (Teran et al. 2005), the sparse system solved with Eigen's SimplicialLDLT,
// and a backtracking (Armijo) line search. The paper uses L-BFGS; Newton is
// cheap at the sizes hexcp enumerates (tens of interior vertices).
//
// Then the minimum is raised: from the best valid placement, the same
// barrier with each frame's term to the power p = 2, 4, 8, 16, 32 (an L^p
// norm that weighs the worst frames more as p grows). A frame whose four
// vertices (eight for the centre) are all on the boundary cannot move: the
// lowest of them bounds the minimum any placement can reach
// (`boundary_bound`), and if it is not positive the mesh has no valid
// placement with this boundary, which is said at once.
//
// Start: the Laplacian placement (geometry/placement.hpp) unless given. The
// result is the valid placement with the highest minimum scaled Jacobian
// seen (checked with mesh_quality after every step), or, if none was
// valid, the last one.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "geometry/quality.hpp"
#include "mesh/types.hpp"

namespace hexcp {

struct UntangleOptions {
  double time_limit_s = 10;  ///< wall-clock limit (0: only check the start)
  int max_iterations = 500;  ///< Newton steps in all
  /// Success: every hexahedron's scaled Jacobian above this (and above
  /// quality_tolerance).
  double min_quality = 1e-6;
  double volume_weight = 0.1;  ///< theta above
};

struct UntangleResult {
  std::vector<Vec3> points;  ///< the first nb are the boundary's, unchanged
  QualityReport before, after;
  bool success = false;  ///< `after` is valid and its minimum > min_quality
  std::string reason;    ///< why not, when not
  /// The lowest scaled Jacobian of a frame of boundary vertices only: no
  /// placement can raise the minimum above it (1 if there is no such frame).
  double boundary_bound = 1;
  std::string boundary_bound_at;  ///< that frame, e.g. "hexahedron 2's corner at vertex 5 (...)"
  int iterations = 0;    ///< Newton steps taken
  double time_s = 0;
};

/// Places vertices nb..num_vertices-1 (nb = boundary.size()) of `hexes`.
/// `start`, if not null, gives the starting points of all vertices (its
/// first nb are ignored: the boundary's are used).
UntangleResult untangle(const std::vector<Vec3>& boundary, const std::vector<Hex>& hexes,
                        int num_vertices, const UntangleOptions& options = {},
                        const std::vector<Vec3>* start = nullptr);

namespace untangle_detail {

/// chi(D, eps) without cancellation for D << 0.
double chi(double d, double eps);

/// f(J) above, J's entries column by column (j[k] = J(k % 3, k / 3)); with
/// `gradient` and `hessian` (not projected, column-major) with respect to
/// those entries. For the unit test of the Newton steps.
double frame_energy(const std::array<double, 9>& j, double eps, double theta,
                    std::array<double, 9>* gradient = nullptr, std::array<double, 81>* hessian = nullptr);

}  // namespace untangle_detail

}  // namespace hexcp
