// hexcp — propagators: EdgeDiagonalDisjoint.
//
// Rule (thesis, 4.1.2, "Filtering out candidate vertices", rule 1 and 2):
// the sets of edges E, quad diagonals D_Q and interior diagonals D_H of the
// partial mesh (the boundary and the committed hexahedra) are pairwise
// disjoint, and no two hexahedra share an interior diagonal. Each pair of
// vertices of the hexahedron under construction is an edge, a face
// diagonal or an interior diagonal of the cube (mesh/hex_pattern.hpp); as
// soon as one vertex of a pair is fixed, the candidates of the other that
// would put the pair into a second relation (or reuse an interior
// diagonal) are removed.
//
// Sound for every domain: these are conditions of a valid combinatorial
// mesh (two cells meet in one common face or not at all), whatever the
// topology of the domain.
//
// State: the three relations as rows of bits (mesh/pair_relations.hpp),
// 3 * n rows of ceil(n/64) words, copied with the space. Cost per
// propagation: 8 * 7 row unions and up to 8 domain updates.
#pragma once

#include "propagators/slot_propagator.hpp"

namespace hexcp::prop {

class EdgeDiagonalDisjoint : public SlotPropagator {
 protected:
  bits::Word* rel_;
  EdgeDiagonalDisjoint(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb);
  EdgeDiagonalDisjoint(Gecode::Space& home, EdgeDiagonalDisjoint& p);
  Gecode::ExecStatus filter(Gecode::Space& home, Gecode::Int::IntView* v) override;
  Gecode::ExecStatus commit_hex(Gecode::Space& home, const Hex& h) override;

 public:
  static Gecode::ExecStatus post(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  std::size_t dispose(Gecode::Space& home) override;
};

/// Posts EdgeDiagonalDisjoint on the slot variables x (8 per slot).
void edge_diagonal_disjoint(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb);

}  // namespace hexcp::prop
