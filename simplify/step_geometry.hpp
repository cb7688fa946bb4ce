// hexcp — simplify: coordinates after a cavity is remeshed (thesis 4.2.3).
//
// The old vertices keep their points, the new ones start at the Laplacian
// placement among them; then the region around the new vertices is
// untangled (geometry/untangle.hpp) with everything else fixed, the
// region widened until it succeeds: the new vertices alone, then with the
// cavity's surface vertices, then one and two rings of hexahedra more, then
// every interior vertex of the mesh. The domain's boundary never moves.
// Success: every hexahedron of the mesh has a positive scaled Jacobian
// (the hexahedra outside the region are unchanged, and were valid).
//
// Cost: per attempt, an untangling of the hexahedra around the free
// vertices (Newton on their frames), bounded by the time limit.
#pragma once

#include <vector>

#include "geometry/quality.hpp"
#include "mesh/types.hpp"

namespace hexcp {

struct StepGeometryOptions {
  double time_limit_s = 5;  ///< all attempts together
};

struct StepGeometry {
  bool valid = false;        ///< every hexahedron's scaled Jacobian positive
  std::vector<Vec3> points;  ///< of every vertex (the best attempt's if none is valid)
  QualityReport quality;     ///< of the whole mesh with those points
  int free_vertices = 0;     ///< moved in the attempt kept
  double time_s = 0;
};

/// The points of `mesh` after a step without untangling: the old vertices
/// keep theirs, the new ones (old_label -1) are placed at the Laplacian
/// placement among them.
std::vector<Vec3> carry_points(const std::vector<Vec3>& old_points, const std::vector<Hex>& mesh,
                               int num_vertices, const std::vector<int>& old_label);

/// Points for `mesh` (num_vertices labels, the first nb the domain's
/// boundary): label v was old_label[v] (-1 for a new vertex) of the mesh
/// whose points are `old_points`; `surface` the old labels of the cavity's
/// surface vertices.
StepGeometry place_after_step(const std::vector<Vec3>& old_points, const std::vector<Hex>& mesh,
                              int num_vertices, int nb, const std::vector<int>& old_label,
                              const std::vector<int>& surface, const StepGeometryOptions& opt);

}  // namespace hexcp
