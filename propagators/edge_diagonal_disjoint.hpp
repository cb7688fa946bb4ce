// hexcp — propagators: EdgeDiagonalDisjoint.
//
// Rule (thesis, 4.1.2, "Filtering out candidate vertices", rules 1 and 2;
// 5.1.3): the sets of edges E, quad diagonals D_Q and interior diagonals D_H
// of the partial mesh (the boundary and the committed hexahedra) are
// pairwise disjoint, and no two hexahedra share an interior diagonal. Each
// pair of vertices of the hexahedron under construction is an edge, a face
// diagonal or an interior diagonal of the cube (mesh/hex_pattern.hpp); as
// soon as one vertex of a pair is fixed, the candidates of the other that
// would put the pair into a second relation (or reuse an interior diagonal)
// are removed (PairRelations::forbidden_into), and two fixed vertices that
// do so fail.
//
// Sound for every domain: these are conditions of a valid combinatorial mesh
// (two cells meet in one common face or not at all), whatever the topology
// of the domain.
//
// State: the relations are the space's partial-mesh state; the rule keeps
// the positions whose pairs it has applied (one byte). Wakes on
// assignments. Cost per newly fixed vertex: 7 row unions of w words and at
// most one domain update per free vertex.
#pragma once

#include "propagators/hex_rule.hpp"

namespace hexcp::prop {

class EdgeDiagonalDisjoint : public HexRule {
 protected:
  unsigned done_ = glued_mask;  ///< positions whose pairs are applied
  using HexRule::HexRule;
  EdgeDiagonalDisjoint(Gecode::Space& home, EdgeDiagonalDisjoint& p);
  Gecode::ExecStatus filter(Gecode::Space& home) override;

 public:
  /// The labels v4..v7 cannot take given v0..v3 = g, ORed into `forb`.
  static void glued(const PartialMesh& m, const Glued& g, GluedRows forb);
  static Gecode::ExecStatus post(Gecode::Home home, const HexVars& x, const MeshStateView& s, int hex);
  Gecode::Propagator* copy(Gecode::Space& home) override;
};

}  // namespace hexcp::prop
