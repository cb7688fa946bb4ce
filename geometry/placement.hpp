// hexcp — geometry: coordinates for the interior vertices of a solution.
//
// Each interior vertex is placed at the average of its neighbours (the
// vertices it shares an edge with), the boundary fixed: a sparse Laplace
// system solved with Eigen. A combinatorial mesh has no geometry; this
// only makes it open well in a viewer.
#pragma once

#include <vector>

#include "mesh/types.hpp"

namespace hexcp {

/// Points for vertices 0..num_vertices-1: the first boundary.size() are
/// copied, the others solved for. An interior vertex with no path to the
/// boundary gets the boundary's centroid.
std::vector<Vec3> place_interior_vertices(const std::vector<Vec3>& boundary,
                                          const std::vector<Hex>& hexes, int num_vertices);

/// A solution as MeshData: the boundary's points and quads, the interior
/// points placed, the hexahedra.
MeshData solution_mesh(const std::vector<Vec3>& boundary_points,
                       const std::vector<Quad>& boundary_quads, const std::vector<Hex>& hexes,
                       int num_vertices);

}  // namespace hexcp
