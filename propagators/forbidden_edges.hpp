// hexcp — propagators: ForbiddenEdges, the worked example of
// docs/extending.md.
//
// Rule (a user constraint, not a rule of the thesis): none of the given
// vertex pairs is an edge of the mesh. For each pair (a, b) and each cube
// edge (i, j) of the hexahedron under construction: once v_i = a, b is
// removed from v_j (and the other way round). Pairs that are boundary
// edges make the problem infeasible at once.
//
// Sound for every domain in the sense that matters for a user constraint:
// it removes exactly the meshes that have a forbidden edge (tested against
// filtering the solutions of the unconstrained search).
//
// State: none beyond the frame (the pairs are immutable and shared); it
// reads only assigned vertices, so it wakes on assignments.
#pragma once

#include <utility>
#include <vector>

#include "propagators/slot_propagator.hpp"

namespace hexcp::prop {

class ForbiddenEdges : public SlotPropagator {
 protected:
  const std::vector<std::pair<int, int>>* pairs_;  ///< owned by the caller, outlives the search
  ForbiddenEdges(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb,
                 const std::vector<std::pair<int, int>>& pairs);
  ForbiddenEdges(Gecode::Space& home, ForbiddenEdges& p);
  Gecode::ExecStatus filter(Gecode::Space& home, Gecode::Int::IntView* v) override;
  Gecode::ExecStatus commit_hex(Gecode::Space& home, const Hex& h) override;

 public:
  static Gecode::ExecStatus post(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb,
                                 const std::vector<std::pair<int, int>>& pairs);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  std::size_t dispose(Gecode::Space& home) override;
};

/// Posts ForbiddenEdges (0-based labels) on the slot variables x.
void forbidden_edges(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb,
                     const std::vector<std::pair<int, int>>& pairs);

}  // namespace hexcp::prop
