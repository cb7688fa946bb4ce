// hexcp — simplify: a hexahedral mesh made smaller by remeshing cavities,
// its boundary unchanged (thesis 4.2, Algorithm 3; Table 6.1).
//
// Each step selects a cavity (simplify/cavity.hpp: grown from a random
// hexahedron, or from every hexahedron around a random vertex or along a
// random edge), keeps it when its free faces form one sphere with interior
// vertices inside, and searches a smaller mesh of that sphere that fits the
// rest of the mesh (simplify/cavity_remesh.hpp: the context inside the
// search, deepening from below, a time limit per cavity). Cavity sizes go
// from small to large while nothing improves, and back to the smallest
// after each improvement. A step's result is a valid mesh by construction
// (the context) and a ball (the cavity's remeshing is a ball, glued along
// a sphere into the ball that remains); it is checked anyway
// (check_hex_mesh: a failure would be a bug, counted and refused).
//
// With a table, a cavity the exhaustive search does not remesh is tried by
// the shelling search of Chapter 5 with the same context.
//
// Geometry (4.2.3): with Keep, every step is untangled around its new
// vertices (simplify/step_geometry.hpp) and undone if that fails, so that
// every mesh is geometrically valid; with Untangle, the steps are
// combinatorial and the result is untangled once at the end; with None,
// combinatorial only. In every mode the new vertices start at the
// Laplacian placement among the old ones.
//
// Several workers may search cavities at once, each its own (the search
// shares nothing); a result found while another worker changed the mesh is
// dropped. With one worker, a seed fixes the cavities tried (the time
// limits aside).
//
// Random (a seed), so a heuristic: it finds smaller meshes, it proves no
// minimality.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "geometry/quality.hpp"
#include "mesh/quad_mesh.hpp"
#include "mesh/types.hpp"
#include "shelling/table.hpp"

namespace hexcp {

enum class SimplifyGeometry { Keep, Untangle, None };

struct SimplifyOptions {
  int min_cavity = 4, max_cavity = 14;  ///< hexahedra per cavity, from small to large
  int min_interior = 1;                 ///< interior vertices a cavity needs at least
  /// Cavities tried at one size before the next (0: max(10, 2 |mesh| / size)).
  int attempts_per_size = 0;
  double cavity_time_s = 0.5;           ///< the search of one cavity at most
  double time_limit_s = 10;             ///< the whole simplification
  int stop_at = 1;                      ///< stop once the mesh has this many hexahedra or fewer
  int vertex_slack = -1;                ///< remeshing: interior vertices at most the cavity's plus this (the thesis: -1)
  bool parity_change = false;           ///< remeshing: also |C| - 1 hexahedra
  /// A table of shellable boundaries: cavities the exhaustive search does
  /// not remesh are tried by the shelling search too (cavity_remesh.hpp),
  /// for shelling_time_s each. Shared read-only; none: not tried.
  const shell::ShellTable* table = nullptr;
  double shelling_time_s = 0.5;
  /// The context inside the search (off: each remeshing found is checked
  /// once put back and refused if it does not fit, as context_failures).
  bool context = true;
  SimplifyGeometry geometry = SimplifyGeometry::None;
  double step_geometry_s = 5;           ///< Keep: untangling one step at most
  /// Keep: a step is kept only if every hexahedron is valid and the
  /// mesh's minimum scaled Jacobian is at least this (0: valid is enough).
  double min_quality = 0;
  double final_untangle_s = 30;         ///< Untangle: the result's untangling at most
  std::uint64_t seed = 1;
  int threads = 1;                      ///< workers, each searching its own cavity
  /// Not empty: this cavity (0-based hexahedra) alone is tried, once, and
  /// with a time of cavity_time_s (the sizes above are not used).
  std::vector<int> cavity;
  const std::atomic<bool>* interrupt = nullptr;
  double progress_every_s = 0;          ///< 0: no progress calls
};

/// A mesh with its points (labels 0..num_vertices-1, the boundary's first).
struct SimplifyMesh {
  std::vector<Hex> hexes;
  int num_vertices = 0;
  std::vector<Vec3> points;
};

/// One replacement: a row of Table 6.1 (vertices count the boundary's).
struct SimplifyStep {
  int mesh_hexes = 0, mesh_vertices = 0;                    ///< before the step
  int cavity_hexes = 0, cavity_vertices = 0, cavity_quads = 0;
  int remeshed_hexes = 0, remeshed_vertices = 0;
  std::string seed;             ///< "hexahedron", "vertex" or "edge"
  std::string engine;           ///< "search" (Chapter 4) or "shelling" (Chapter 5)
  std::uint64_t nodes = 0;      ///< of the cavity's search
  double search_s = 0, geometry_s = 0;
  double at_s = 0;              ///< since the start
  double min_quality = -2;      ///< Keep: the mesh's minimum scaled Jacobian after (-2: not measured)
};

struct SimplifyStats {
  std::uint64_t cavities = 0;   ///< selected
  std::uint64_t repeated = 0;   ///< selected again since the last change (not searched)
  std::uint64_t spheres = 0;    ///< bounded by one sphere with an interior vertex (searched)
  std::uint64_t exhausted = 0;  ///< searched to the end: no smaller mesh within the limits
  std::uint64_t timed_out = 0;  ///< searched until the cavity's time limit
  std::uint64_t replaced = 0;   ///< remeshed with fewer hexahedra, kept
  std::uint64_t by_shelling = 0;  ///< of those, found by the shelling search
  std::uint64_t undone = 0;     ///< Keep: remeshed, then undone (no valid placement found)
  std::uint64_t stale = 0;      ///< remeshed while another worker changed the mesh: dropped
  std::uint64_t not_balls = 0;  ///< remeshings listed and skipped: no ball
  /// Remeshings that failed check_hex_mesh once put back: 0 with the
  /// context on (else a bug), the ones the context saves with it off.
  std::uint64_t context_failures = 0;
  std::uint64_t nodes = 0;
  double search_s = 0;          ///< in the cavities' searches
  int hexes_before = 0, hexes_after = 0;
  int vertices_after = 0;       ///< labels of the result
  int largest_cavity = 0;       ///< the size reached
  bool interrupted = false;
  double time_s = 0;
  /// Untangle: the final untangling succeeded; Keep: every step valid.
  bool geometry_valid = false;
  QualityReport quality;        ///< of the result (Keep, Untangle)
  std::vector<SimplifyStep> steps;
};

/// Called after each replacement with the mesh so far and the step.
using SimplifyCallback = std::function<void(const SimplifyMesh& mesh, const SimplifyStep& step)>;
/// Called every opt.progress_every_s seconds with the statistics so far.
using SimplifyProgress = std::function<void(const SimplifyStats&)>;

/// Simplifies a valid ball mesh of `boundary` (with Keep: its points valid,
/// every hexahedron positive); the result is valid, a ball, over labels
/// 0..num_vertices-1 (renumbered compactly, the boundary's kept), its
/// boundary points those of the input. An exception of a cavity's search
/// (e.g. a surface beyond the model's labels) ends the run and is thrown
/// here, from the caller's thread.
SimplifyMesh simplify_mesh(const QuadMesh& boundary, SimplifyMesh mesh, const SimplifyOptions& opt,
                           SimplifyStats* stats = nullptr, const SimplifyCallback& on_better = {},
                           const SimplifyProgress& on_progress = {});

}  // namespace hexcp
