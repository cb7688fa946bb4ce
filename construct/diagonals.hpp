// hexcp — construct: step 1 of Erickson's construction (thesis 5.3): split
// every quad by one of its diagonals into two triangles, so that the
// triangles form a simplicial sphere (every edge and every triangle once).
//
// The thesis poses it as a 2-SAT over the quads (no two quads may pick
// diagonals joining the same pair of vertices). Its clauses come only from
// two quads that have a diagonal pair in common, and such a boundary has
// no hexahedral mesh at all (the two hexahedra on those quads would meet
// in two opposite vertices of a face of each: repeated_diagonal() of
// mesh/quad_mesh.hpp names the pair, and construct refuses the input as
// `hexcp search` does). On every
// other quadrangulated sphere any choice works: its edges join the two
// colours (it is bipartite), the diagonals join one colour each, each pair
// once. choose_diagonals() takes each quad's geometrically shorter one; the
// construction then switches a quad's diagonal where the other gives a
// smaller cell (construct/erickson.cpp), length breaking ties. O(Q).
#pragma once

#include <vector>

#include "mesh/quad_mesh.hpp"

namespace hexcp::construct {

/// Per quad: 0 (corners 0-2) or 1 (corners 1-3), the shorter one (the
/// starting choice).
std::vector<int> choose_diagonals(const QuadMesh& m);

}  // namespace hexcp::construct
