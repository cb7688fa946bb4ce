// hexcp — shelling: the exhaustive search for shellable meshes (thesis,
// 5.1, Algorithm 4), with symmetry breaking by dominance detection
// (Algorithms 6 and 7, shelling/dominance.hpp).
//
// Depth-first over sequences of quad flips from the target boundary
// inwards (a reverse shelling): at each node, if the region left is a cube
// whose hexahedron is compatible, the mesh is a solution; then every
// compatible flip is tried, within the limits (H hexahedra, V interior
// vertices). Every mesh it finds is a valid combinatorial mesh of the
// 3-ball (a shelling: each region left stays a ball), and, with symmetry
// breaking, every class of shellable meshes (up to the boundary's
// automorphisms and the renaming of interior vertices) within the limits
// is found; classes the dominance test lets through twice are removed by
// their canonical form (symmetry/mesh_class.hpp), so each is reported
// once. Without symmetry breaking, each class is reported once all the
// same (by the same form), after a larger search.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "mesh/quad_mesh.hpp"
#include "mesh/types.hpp"

namespace hexcp::shell {

struct ShellOptions {
  int max_hexes = 0;              ///< H
  int max_interior = -1;          ///< V (-1: no limit)
  /// SBDD over the boundary's automorphisms (off: every flip order and
  /// image is explored; each class is still reported once).
  bool symmetry = true;
  int reverse_shell_budget = 10;  ///< Algorithm 7's M (orders tried)
  std::uint64_t limit = 0;        ///< stop after this many classes (0: all)
  double time_limit_s = 0;        ///< 0: none
  const std::atomic<bool>* interrupt = nullptr;
  double progress_every_s = 0;    ///< 0: no progress calls
};

struct ShellStats {
  std::uint64_t nodes = 0;            ///< partial meshes visited
  std::uint64_t flips = 0;            ///< pattern occurrences found
  std::uint64_t incompatible = 0;     ///< of which rejected by the pair rules
  std::uint64_t dominated = 0;        ///< nodes pruned by dominance detection
  std::uint64_t solutions = 0;        ///< classes reported
  std::uint64_t duplicates = 0;       ///< meshes of a class already reported
  int group_order = 1;                ///< automorphisms of the boundary used
  int min_hexes_found = -1;
  bool complete = false, interrupted = false;
  double time_s = 0;
};

struct ShellProgress {
  std::uint64_t nodes = 0, solutions = 0, dominated = 0;
  int depth = 0;
  double time_s = 0;
};

/// Called for each class found (its first mesh); return false to stop.
using ShellCallback = std::function<bool(const std::vector<Hex>& hexes, int interior)>;
using ShellProgressCallback = std::function<void(const ShellProgress&)>;

/// Runs the search on a sphere `boundary` (QuadMesh orientation: away from
/// the domain). Throws InputError if it is not one sphere.
ShellStats shell_search(const QuadMesh& boundary, const ShellOptions& opt,
                        const ShellCallback& on_solution = {},
                        const ShellProgressCallback& on_progress = {});

/// Throws InputError (naming the file) unless the surface is one sphere
/// with an even number of quads and no diagonal in two quads (then no mesh
/// exists: repeated_diagonal in mesh/quad_mesh.hpp).
void require_even_sphere(const QuadMesh& boundary);

}  // namespace hexcp::shell
