// hexcp — shelling: the chords of a quad surface and their self-crossings,
// the guide of the table-assisted search (shelling/mesh_search.hpp).
//
// A chord is a closed path of the dual: it enters a quad through an edge
// and leaves it through the opposite edge (each edge lies on exactly one
// chord). In a hexahedral mesh, the chords of the boundary are where the
// mesh's sheets (its dual surfaces) meet it. A quad where one chord crosses
// itself needs a sheet that crosses itself, the structure that makes the
// octagonal spindle (1 chord, 8 self-crossings) and Schneiders' pyramid (2
// chords, 8 self-crossings) hard; few boundaries of the table have any
// (measured: docs/benchmarks/shelling.md). Counting them is O(|Q|)
// (union-find over the half-edges).
#pragma once

#include "symmetry/quad_graph.hpp"

namespace hexcp::shell {

struct ChordCount {
  int chords = 0;
  int self_crossings = 0;  ///< quads whose two chords are one
};

ChordCount count_chords(const sym::QuadGraph& g);

}  // namespace hexcp::shell
