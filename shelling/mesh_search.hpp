// hexcp — shelling: finding one mesh of a hard boundary with the table
// (thesis, 5.2.2): the shelling search of Algorithm 4, stopped as soon as
// the region left is a boundary of the table, which then finishes it
// (shelling/table_completion.hpp).
//
// Best-first rather than depth-first: the partial meshes met are kept as
// (parent, flip) and expanded in the order of a score of their region
// (smaller first, the fewest flips first among equals): by default its
// number of quads. The table holds small boundaries, and a buffered
// completion costs flips + quads + table hexahedra, so the regions with the
// fewest quads are both the likeliest hits and the cheapest ones (measured:
// docs/benchmarks/shelling.md). Several scores keep one queue each over the
// same regions (e.g. the self-crossing quads of shelling/chords.hpp first,
// `hexcp mesh --weights 0,1,0/100,1,0`); the next region comes from the
// queue that has used the least time so far, and each region is expanded
// once. If no mesh is found within a number of expansions, the search can
// start again from the boundary with more scores
// (MeshSearchOptions::later_scores; `hexcp mesh` adds the self-crossings
// first after 20,000 expansions; measured: docs/benchmarks/shelling.md).
// A region met before (up to isomorphism: the 64-bit hash of its canonical code) is not
// kept again unless it is met by fewer flips (a buffered completion costs
// flips + quads + table hexahedra): a heuristic (the partial meshes around
// it differ), which can only lose meshes, never make one invalid. At every region kept: closed if it
// is a cube, looked up in the table. Every mesh returned is a valid mesh of
// the 3-ball: flips keep shellings, and a completion is one. With a time
// limit the search keeps the smallest mesh found until then (a region of q
// quads reached by k flips is dropped when k + ceil((q - 2) / 4) reaches
// that size: each hexahedron still to come takes at most 4 quads off the
// region net, the last one 6); without one it stops at the first. Memory:
// about 70 bytes per region kept, and 16 more per further score, at most `max_nodes` regions.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "mesh/quad_mesh.hpp"
#include "shelling/table.hpp"
#include "shelling/table_completion.hpp"

namespace hexcp::shell {

/// The score of a region: these weights times its self-crossing quads, its
/// quads and its flips; smaller first.
struct RegionScore {
  int self_crossings = 0, quads = 1, flips = 0;
};

/// Whether some of these scores weighs self-crossings (only then are they
/// counted).
inline bool weighs_self_crossings(const std::vector<RegionScore>& scores) {
  for (const RegionScore& w : scores)
    if (w.self_crossings != 0) return true;
  return false;
}

struct MeshSearchOptions {
  const ShellTable* table = nullptr;  ///< none: only closed cubes end a branch
  int max_flips = 80;                 ///< flips of the search at most
  int max_hexes = 0;                  ///< keep only meshes with fewer (0: no bound)
  std::uint64_t max_nodes = 30000000; ///< regions kept at most
  /// The scores: one queue each, sharing the time (the self-crossings are
  /// counted only when some score weighs them: weighs_self_crossings). At
  /// least one.
  std::vector<RegionScore> scores{{0, 1, 0}};
  /// If no mesh is found by the time `later_after` regions have been
  /// expanded, the search starts again from the boundary with these scores
  /// added to `scores` (one queue each, sharing the time). None: never.
  std::vector<RegionScore> later_scores;
  std::uint64_t later_after = 0;
  CompletionOptions completion;       ///< how a table hit is finished
  double time_limit_s = 0;            ///< 0: stop at the first mesh
  /// Stop without a mesh after this many seconds if none was found (0:
  /// never): `hexcp mesh` then falls back to the construction.
  double give_up_s = 0;
  const std::atomic<bool>* interrupt = nullptr;
  double progress_every_s = 0;
  /// Pairs of boundary labels (u, w, kind) that no hexahedron may relate
  /// unless they are the boundary's own (a cavity's context:
  /// ShellState::add_context).
  std::vector<std::array<int, 3>> context;
};

struct MeshFound {
  std::vector<Hex> hexes;
  int num_vertices = 0;  ///< labels 0..num_vertices-1, the boundary's first
  int search_hexes = 0, buffer_hexes = 0, table_hexes = 0;
  double time_s = 0;     ///< when it was found
};

struct MeshSearchStats {
  std::uint64_t expanded = 0;  ///< regions whose flips were tried
  std::uint64_t nodes = 0;     ///< regions kept
  std::uint64_t lookups = 0, hits = 0, direct = 0, buffered = 0, repeats = 0;
  bool exhausted = false;   ///< no region left to expand
  bool interrupted = false;
  /// Regions expanded when the search started again with the later scores
  /// (-1: it did not).
  std::int64_t restarted_after = -1;
  double time_s = 0;
  std::vector<MeshFound> found;  ///< each mesh better than the ones before
};

struct MeshProgress {
  std::uint64_t expanded = 0, nodes = 0, hits = 0;
  /// Of the next region of the first queue; self_crossings -1 where no
  /// score of the search weighs them (they are not counted then).
  int self_crossings = -1, quads = 0, flips = 0;
  int best_hexes = -1;
  double time_s = 0;
};

using MeshCallback = std::function<void(const MeshFound&)>;
using MeshProgressCallback = std::function<void(const MeshProgress&)>;

/// Throws InputError unless `boundary` is one sphere with an even number of quads.
MeshSearchStats find_mesh(const QuadMesh& boundary, const MeshSearchOptions& opt,
                          const MeshCallback& on_found = {},
                          const MeshProgressCallback& on_progress = {});

}  // namespace hexcp::shell
