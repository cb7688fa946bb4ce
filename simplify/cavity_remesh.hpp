// hexcp — simplify: the smallest mesh of a cavity's sphere that fits the
// rest of the mesh (thesis 4.2.2).
//
// The exhaustive search of Chapter 4 on the cavity's surface, its context
// (simplify/cavity.hpp) given to the model as pairs no new hexahedron may
// relate (Problem's context constructor), so that every mesh it lists fits
// the hexahedra outside: none is checked and thrown away afterwards.
// Deepening from below: the limit on hexahedra goes up by two from the
// cavity's parity to |C| - 2 (the thesis's H_max: a mesh of the other
// parity is possible but rare, Schwartz and Ziegler 2004), so that the
// first mesh found is a smallest one within the limits; the interior
// vertices are limited to the cavity's own plus `vertex_slack` (the thesis
// takes one fewer, slack -1, to search faster). A mesh listed that is not a
// ball (the search lists valid meshes; a fake ball is possible) is skipped.
// The boundary's symmetry is never broken here: the context has none.
//
// When that finds nothing and a table of shellable boundaries is given,
// the shelling search of Chapter 5 (shelling/mesh_search.hpp: quad flips
// finished from the table) tries the same sphere with the same context
// (every flip and every table hexahedron checked against it, as the model
// checks its own): a heuristic without the vertex limit, which reaches
// remeshings of larger cavities than the exhaustive search can, and proves
// nothing when it fails. Its meshes are shellable, hence balls.
//
// Cost: the searches' (exponential in the limit), bounded by the time
// limits; a ball test per mesh listed.
#pragma once

#include <atomic>
#include <cstdint>
#include <vector>

#include "mesh/problem.hpp"
#include "mesh/quad_mesh.hpp"
#include "mesh/types.hpp"
#include "shelling/table.hpp"

namespace hexcp {

struct RemeshOptions {
  double time_limit_s = 2;  ///< all levels together
  int vertex_slack = -1;    ///< interior vertices at most: the cavity's plus this (the thesis's)
  bool parity_change = false;  ///< also try |C| - 1 hexahedra
  /// The context given to the model (off: the search lists remeshings
  /// that may not fit, for measuring what the context saves).
  bool context = true;
  /// The shelling search after the exhaustive one (none: not run), for at
  /// most shelling_time_s seconds; shared read-only by every thread.
  const shell::ShellTable* table = nullptr;
  double shelling_time_s = 0.5;
  const std::atomic<bool>* interrupt = nullptr;
};

struct RemeshResult {
  bool found = false;
  /// The mesh found, over the sphere's labels (0..nb-1) and new ones (nb..).
  std::vector<Hex> hexes;
  int interior = 0;
  /// Every level searched to the end without a mesh: none exists with at
  /// most |C| - 2 hexahedra and the vertex limit (not said when found; the
  /// shelling search, if run, found none either).
  bool exhausted = false;
  int levels = 0;            ///< limits on hexahedra searched
  std::uint64_t nodes = 0;
  std::uint64_t not_balls = 0;  ///< meshes listed and skipped as no ball
  bool by_shelling = false;     ///< found by the shelling search
  double time_s = 0;
};

/// The search for a mesh of `sphere` with fewer than `cavity_hexes`
/// hexahedra, fitting `context`; `cavity_interior` the cavity's interior
/// vertices.
RemeshResult remesh_cavity(const QuadMesh& sphere, const Problem::OutsidePairs& context,
                           int cavity_hexes, int cavity_interior, const RemeshOptions& opt);

}  // namespace hexcp
