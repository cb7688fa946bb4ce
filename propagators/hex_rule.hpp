// hexcp — propagators: HexRule, the frame of the rules on the hexahedron
// under construction.
//
// Only the hexahedron being built is variables: 8 labels v0..v7 in VTK
// order, created by the front brancher when it glues the hexahedron to a
// front quad (v0..v3 are then fixed to the quad's labels) and given to each
// rule the model posts for it (model/hex_space.hpp). Committed hexahedra are
// data in the space's partial-mesh state (state/mesh_state.hpp), which
// every rule reads through its handle. A HexRule holds the 8 views, the
// handle and the hexahedron's index k; `filter` prunes the views from the
// state and the fixed views. When all 8 are fixed, `check_complete` may test
// the whole hexahedron, and the rule is subsumed: the brancher then folds
// the hexahedron into the state.
//
// A rule whose pruning from v0..v3 alone is a function of their labels
// states it as a static `glued` function (labels the free vertices v4..v7
// cannot take, given v0..v3 = g): the model creates the free vertices
// without them (model/hex_space.cpp), once for all rules, and such a rule
// then starts with v0..v3 handled.
//
// Recomputation (Gecode replays the commits of a path in one batch) may
// fold hexahedron k into the state before k's rules run; they are then
// subsumed at once: the path was consistent when it was explored.
//
// Costs: a rule lives for one hexahedron; a clone copies its 8 views and the
// handle, and the state once for all rules.
#pragma once

#include <string>

#include <gecode/int.hh>

#include "state/mesh_state.hpp"

namespace hexcp::prop {

/// The 8 variables of the hexahedron under construction.
using HexVars = Gecode::IntVarArgs;

/// Records a modification event of a rule's pruning: false if it failed.
inline bool note_event(Gecode::ModEvent me, bool* changed) {
  if (me != Gecode::ME_GEN_NONE) *changed = true;
  return !Gecode::me_failed(me);
}

/// Whether a rule is sound for a boundary: 1 yes, 0 no, -1 not known; and
/// the reason, a clause ("every mesh of a ball has ...").
struct Soundness {
  int sound = 1;
  std::string why;
};

class HexRule : public Gecode::Propagator {
 protected:
  Gecode::Int::IntView x_[8];
  MeshStateView state_;
  int hex_;  ///< the index of this hexahedron: the state holds hexahedra 0..hex_-1
  Gecode::PropCond pc_;

  /// pc: PC_INT_VAL for rules that read only fixed vertices, PC_INT_DOM
  /// for rules that read domains (they must then run to their own
  /// fixpoint or return ES_NOFIX, so that propagation reaches the same
  /// fixpoint whatever the order of events).
  /// pc = PC_GEN_NONE: no subscription (a rule that runs once).
  HexRule(Gecode::Home home, const HexVars& x, const MeshStateView& s, int hex,
          Gecode::PropCond pc = Gecode::Int::PC_INT_VAL);
  HexRule(Gecode::Space& home, HexRule& p);

  /// Prunes x_ from the state: ES_FAILED, ES_NOFIX (changed a view in a way
  /// that can change its own result: the frame calls it again), or ES_FIX
  /// (at its own fixpoint).
  virtual Gecode::ExecStatus filter(Gecode::Space& home) = 0;
  /// All 8 vertices are fixed: a last test of the whole hexahedron
  /// (ES_FAILED or ES_OK). By default none.
  virtual Gecode::ExecStatus check_complete(Gecode::Space& home);

  const PartialMesh& mesh() const { return state_.mesh(); }
  bool all_fixed() const;
  /// Positions whose view is fixed, as a bit mask.
  unsigned fixed_mask() const;
  /// v0..v3: the glued positions, handled by the `glued` functions.
  static constexpr unsigned glued_mask = 0x0F;
  Hex labels() const;

 public:
  Gecode::ExecStatus propagate(Gecode::Space& home, const Gecode::ModEventDelta& med) override;
  Gecode::PropCost cost(const Gecode::Space& home, const Gecode::ModEventDelta& med) const override;
  void reschedule(Gecode::Space& home) override;
  std::size_t dispose(Gecode::Space& home) override;
};

}  // namespace hexcp::prop
