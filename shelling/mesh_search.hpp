// hexcp — shelling: finding one mesh of a hard boundary with the table
// (thesis, 5.2.2): the shelling search of Algorithm 4, stopped as soon as
// the region left is a boundary of the table, which then finishes it
// (shelling/table_completion.hpp).
//
// Best-first rather than depth-first: the partial meshes met are kept as
// (parent, flip) and the next one expanded is the one whose region has the
// smallest score: by default its number of quads, the fewest flips first
// among equals. The table holds small boundaries, and a buffered completion
// costs flips + quads + table hexahedra, so the regions with the fewest quads
// are both the likeliest hits and the cheapest ones. (Measured with the
// n <= 10 table, 60 s each: 40 hexahedra for the spindle after 0.4 s and 36
// for the pyramid after 0.25 s, against 46 and 46 with the earlier default
// that put 100 per self-crossing quad (shelling/chords.hpp) before the quads;
// docs/benchmarks.md. `hexcp mesh --weights SC,Q,F` sets the weights per
// self-crossing quad, per quad and per flip.) A region met
// before (up to isomorphism: the 64-bit hash of its canonical code) is not
// kept again unless it is met by fewer flips (a buffered completion costs
// flips + quads + table hexahedra): a heuristic (the partial meshes around
// it differ), which can only lose meshes, never make one invalid. At every region kept: closed if it
// is a cube, looked up in the table. Every mesh returned is a valid mesh of
// the 3-ball: flips keep shellings, and a completion is one. With a time
// limit the search keeps the smallest mesh found until then (a region of q
// quads reached by k flips is dropped when k + ceil((q - 2) / 4) reaches
// that size: each hexahedron still to come takes at most 4 quads off the
// region net, the last one 6); without one it stops at the first. Memory:
// about 70 bytes per region kept, at most `max_nodes`.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "mesh/quad_mesh.hpp"
#include "shelling/table.hpp"
#include "shelling/table_completion.hpp"

namespace hexcp::shell {

struct MeshSearchOptions {
  const ShellTable* table = nullptr;  ///< none: only closed cubes end a branch
  int max_flips = 80;                 ///< flips of the search at most
  int max_hexes = 0;                  ///< keep only meshes with fewer (0: no bound)
  std::uint64_t max_nodes = 30000000; ///< regions kept at most
  /// The score of a region: these weights times its self-crossing quads,
  /// its quads and its flips (the self-crossings are counted only when
  /// their weight is not 0).
  int weight_self_crossings = 0, weight_quads = 1, weight_flips = 0;
  CompletionOptions completion;       ///< how a table hit is finished
  double time_limit_s = 0;            ///< 0: stop at the first mesh
  const std::atomic<bool>* interrupt = nullptr;
  double progress_every_s = 0;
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
  double time_s = 0;
  std::vector<MeshFound> found;  ///< each mesh better than the ones before
};

struct MeshProgress {
  std::uint64_t expanded = 0, nodes = 0, hits = 0;
  int self_crossings = 0, quads = 0, flips = 0;  ///< of the region expanded last (self_crossings: 0 unless weighted)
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
