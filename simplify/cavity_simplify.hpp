// hexcp — simplify: simplifying a hexahedral mesh by remeshing cavities
// (thesis, 4.2, Algorithm 3).
//
// A cavity is a set of hexahedra grown from a random one by random
// face-adjacent ones (Algorithm 3). When the faces it does not share form
// one quad sphere (a closed, oriented 2-manifold with Euler characteristic
// 2: then the cavity is a ball, by Alexander's theorem in the ball the mesh
// fills), the exhaustive search of Chapter 4 lists the meshes of that
// sphere with fewer hexahedra; the first one that, put in place of the
// cavity, leaves a valid mesh of the whole boundary (check_hex_mesh: the
// thesis's compatibility with the hexahedra outside the cavity, Figure 29,
// checked on the result instead of inside the search) and still a ball
// (mesh/ball_test) replaces it. Each step keeps the mesh valid and removes
// at least one hexahedron; the search of each cavity has a time limit.
// Random (a seed), so a heuristic: it finds smaller meshes, it proves no
// minimality.
//
// Cost: per cavity, the faces of its hexahedra (a hash map) and a search
// bounded by the time limit; per replacement, one check of the whole mesh.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "mesh/quad_mesh.hpp"
#include "mesh/types.hpp"

namespace hexcp {

struct SimplifyOptions {
  int min_cavity = 2, max_cavity = 10;  ///< hexahedra per cavity (each size in turn)
  int min_interior = 1;                 ///< interior vertices a cavity needs at least
  double cavity_time_s = 2;             ///< the search of one cavity at most
  double time_limit_s = 10;             ///< the whole simplification
  int stop_at = 1;                      ///< stop once the mesh has this many hexahedra or fewer
  std::uint64_t seed = 1;
  const std::atomic<bool>* interrupt = nullptr;
  double progress_every_s = 0;          ///< 0: no progress calls
};

struct SimplifyStats {
  std::uint64_t cavities = 0;   ///< selected
  std::uint64_t spheres = 0;    ///< bounded by one quad sphere (searched)
  std::uint64_t replaced = 0;   ///< remeshed with fewer hexahedra
  int hexes_before = 0, hexes_after = 0;
  int vertices_after = 0;       ///< labels of the result
  bool interrupted = false;
  double time_s = 0;
};

/// Called after each replacement with the mesh so far.
using SimplifyCallback = std::function<void(const std::vector<Hex>& hexes, int num_vertices)>;
/// Called every opt.progress_every_s seconds with the statistics so far.
using SimplifyProgress = std::function<void(const SimplifyStats&)>;

/// Simplifies a valid ball mesh `hexes` of `boundary` (labels
/// 0..num_vertices-1, the boundary's first); the result is valid, a ball,
/// over labels 0..*num_vertices-1 (renumbered compactly, the boundary's
/// kept).
std::vector<Hex> simplify_mesh(const QuadMesh& boundary, std::vector<Hex> hexes, int* num_vertices,
                               const SimplifyOptions& opt, SimplifyStats* stats = nullptr,
                               const SimplifyCallback& on_better = {},
                               const SimplifyProgress& on_progress = {});

}  // namespace hexcp
