// hexcp — construct: the odd walls of Erickson's construction, a T-join of
// the dual graph with T = every quad: a set J of edges such that every quad
// has an odd number of its four edges in J (thesis 5.3). A buffer cell with
// s walls in J has 19 + s quads, so J makes every cell even; one exists iff
// the number of quads is even (a connected graph has a T-join iff |T| is
// even).
//
// J is built from a matching, so that most quads have one odd wall (its
// complement, also a T-join, gives them three: erickson.cpp takes the
// smaller of the two constructions): a greedy maximal matching (each quad, in breadth-first
// order, matched to its unmatched neighbour with the fewest unmatched
// neighbours), then the unmatched quads joined in pairs by shortest dual
// paths (each path's edges toggled in J: the ends change parity, the inner
// quads do not), the last ones over a breadth-first spanning tree. O(Q) but
// for the pairing searches, which stop at the nearest unmatched quad.
#pragma once

#include <vector>

#include "construct/quad_sides.hpp"
#include "mesh/quad_mesh.hpp"

namespace hexcp::construct {

struct OddWalls {
  std::vector<char> odd;   ///< per edge of QuadMesh::edges()
  long matched_quads = 0;  ///< quads of the greedy matching
  long three_odd = 0;      ///< quads with three edges in J
};

/// How J is built (the defaults are the construction's; the tests switch
/// steps off to reach the others).
struct TJoinOptions {
  bool match = true;        ///< the greedy matching first
  int pair_search = 4096;   ///< quads a pairing search may visit (0: straight to the tree)
};

/// J for a connected surface with an even number of quads; throws
/// std::invalid_argument otherwise.
OddWalls odd_walls(const QuadMesh& m, const QuadSides& sides, const TJoinOptions& options = {});

}  // namespace hexcp::construct
