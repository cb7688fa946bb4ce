// hexcp — the command: what `shell`, `table` and `mesh` (the Chapter 5
// engine, shelling/) share: checking a mesh before it is written.
#pragma once

#include <string>
#include <vector>

#include "mesh/quad_mesh.hpp"
#include "mesh/types.hpp"

namespace hexcp::app {

/// Whether hexes (over labels 0..num_vertices-1, the boundary's first) are
/// a valid combinatorial mesh of `boundary` (check_hex_mesh) and a ball:
/// Regina's answer in a build with it, else a shelling order (every mesh
/// of the shelling engine has one). *why gets the reason if not.
bool valid_ball_mesh(const QuadMesh& boundary, const std::vector<Hex>& hexes, int num_vertices,
                     std::string* why);

/// Writes the mesh (boundary points, interior vertices placed) to path
/// atomically, if valid_ball_mesh; false with *why otherwise.
bool write_checked_mesh(const QuadMesh& boundary, const std::vector<Hex>& hexes, int num_vertices,
                        const std::string& path, std::string* why);

}  // namespace hexcp::app
