// hexcp — propagators: DistinctVertices.
//
// Rule (thesis 4.1, the hexahedron's eight vertices are distinct labels):
// once a vertex of the hexahedron under construction is fixed, its label
// is removed from the other seven (value consistency, as Gecode's
// distinct(IPL_VAL)).
//
// Sound for every domain: a hexahedron with a repeated vertex is no
// hexahedron.
//
// Why not Gecode's distinct: its value propagator takes a Gecode Region at
// every propagation, and Regions come from one pool guarded by one global
// mutex, which two search threads in one process contend for (with the
// heap-chunk locks, a third more CPU time per node; docs/model.md). This rule needs no
// scratch memory, follows the slot under construction like the other rules
// (one propagator, not one per slot) and prunes exactly what distinct(IPL_VAL)
// prunes on that slot (the node counts are the same; tested).
//
// State: none beyond the frame; wakes on assignments. Cost: at most 8 x 7
// value removals per propagation.
#pragma once

#include "propagators/slot_propagator.hpp"

namespace hexcp::prop {

class DistinctVertices : public SlotPropagator {
 protected:
  DistinctVertices(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb);
  DistinctVertices(Gecode::Space& home, DistinctVertices& p);
  Gecode::ExecStatus filter(Gecode::Space& home, Gecode::Int::IntView* v) override;
  Gecode::ExecStatus commit_hex(Gecode::Space& home, const Hex& h) override;

 public:
  static Gecode::ExecStatus post(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  std::size_t dispose(Gecode::Space& home) override;
};

/// Posts DistinctVertices on the slot variables x (8 per slot).
void distinct_vertices(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb);

}  // namespace hexcp::prop
