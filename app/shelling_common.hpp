// hexcp — the command: what `shell`, `table` and `mesh` (the Chapter 5
// engine, shelling/) share: checking a mesh before it is written.
#pragma once

#include <string>
#include <vector>

#include "mesh/ball_test.hpp"
#include "mesh/quad_mesh.hpp"
#include "mesh/types.hpp"

namespace hexcp::app {

// valid_ball_mesh, which the commands call too: mesh/ball_test.hpp.

/// Writes the mesh (boundary points, interior vertices placed) to path
/// atomically, if valid_ball_mesh; false with *why otherwise.
bool write_checked_mesh(const QuadMesh& boundary, const std::vector<Hex>& hexes, int num_vertices,
                        const std::string& path, std::string* why);

/// The same write, for a mesh the caller has just checked with
/// valid_ball_mesh (the check runs Regina: not twice per mesh).
bool write_mesh_checked_before(const QuadMesh& boundary, const std::vector<Hex>& hexes, int num_vertices,
                               const std::string& path, std::string* why);

}  // namespace hexcp::app
