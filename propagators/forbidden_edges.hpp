// hexcp — propagators: ForbiddenEdges, the worked example of
// docs/extending.md.
//
// Rule (a user constraint, not a rule of the thesis): none of the given
// vertex pairs is an edge of the mesh. For each pair (a, b) and each cube
// edge (i, j) of the hexahedron under construction: once v_i = a, b is
// removed from v_j (and the other way round). Pairs that are boundary edges
// make the problem infeasible at once.
//
// Sound for every domain in the sense that matters for a user constraint:
// it removes exactly the meshes that have a forbidden edge (tested against
// filtering the solutions of the unconstrained search).
//
// State: none beyond the frame (the pairs are immutable and shared); it
// reads only fixed vertices, so it wakes on assignments.
#pragma once

#include <utility>
#include <vector>

#include "propagators/hex_rule.hpp"

namespace hexcp::prop {

using LabelPairs = std::vector<std::pair<int, int>>;

class ForbiddenEdges : public HexRule {
 protected:
  const LabelPairs* pairs_;  ///< owned by the caller, outlives the search
  ForbiddenEdges(Gecode::Home home, const HexVars& x, const MeshStateView& s, int hex, const LabelPairs& pairs)
      : HexRule(home, x, s, hex), pairs_(&pairs) {}
  ForbiddenEdges(Gecode::Space& home, ForbiddenEdges& p) : HexRule(home, p), pairs_(p.pairs_) {}
  Gecode::ExecStatus filter(Gecode::Space& home) override;

 public:
  static Gecode::ExecStatus post(Gecode::Home home, const HexVars& x, const MeshStateView& s, int hex,
                                 const LabelPairs& pairs);
  Gecode::Propagator* copy(Gecode::Space& home) override;
};

/// True if one of the pairs is a boundary edge (then no mesh has none).
bool forbids_boundary_edge(const Problem& pb, const LabelPairs& pairs);

}  // namespace hexcp::prop
