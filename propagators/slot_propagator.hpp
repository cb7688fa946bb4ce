// hexcp — propagators: the common frame of the rules that follow the
// hexahedron under construction.
//
// The model fills hexahedron slots in order, 8 vertex variables each; only
// the slot under construction (the first one not yet complete) ever
// changes. A SlotPropagator subscribes to the 8 variables of that slot
// only; `filter` prunes them from the rule's incremental state, and when the
// slot is complete `commit_hex` folds the new hexahedron into that state and
// the propagator moves on to the next slot. The views of completed slots are
// dropped, so copying a space copies only what can still change.
#pragma once

#include <gecode/int.hh>

#include "mesh/problem.hpp"
#include "mesh/types.hpp"

namespace hexcp::prop {

class SlotPropagator : public Gecode::Propagator {
 protected:
  const Problem* pb_;
  Gecode::Int::IntView* x_;  ///< views of slots cur_.. slots_-1
  int cur_;                  ///< the slot under construction
  int slots_;
  /// What wakes the rule: PC_INT_VAL (an assignment) for rules whose
  /// filtering reads only assigned vertices, PC_INT_DOM for rules that read
  /// domains. A rule must be at its fixpoint when it returns ES_FIX, so
  /// that propagation reaches the same fixpoint whatever the order of
  /// events (recomputation replays commits in one batch).
  Gecode::PropCond pc_;

  SlotPropagator(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb,
                 Gecode::PropCond pc = Gecode::Int::PC_INT_VAL);
  SlotPropagator(Gecode::Space& home, SlotPropagator& p);

  /// Prunes the slot under construction (views v[0..7]). Returns ES_FAILED,
  /// ES_NOFIX if it changed a view in a way that can change its own result
  /// (the frame calls it again), or ES_FIX.
  virtual Gecode::ExecStatus filter(Gecode::Space& home, Gecode::Int::IntView* v) = 0;
  /// The slot under construction is complete and consistent: hexahedron h
  /// joins the partial mesh. May fail (ES_FAILED), otherwise ES_OK.
  virtual Gecode::ExecStatus commit_hex(Gecode::Space& home, const Hex& h) = 0;

 public:
  Gecode::ExecStatus propagate(Gecode::Space& home, const Gecode::ModEventDelta& med) override;
  Gecode::PropCost cost(const Gecode::Space& home, const Gecode::ModEventDelta& med) const override;
  void reschedule(Gecode::Space& home) override;
  std::size_t dispose(Gecode::Space& home) override;
};

}  // namespace hexcp::prop
