// hexcp — propagators: FrontLookahead.
//
// Rule (ours): every quad of the front must be covered by a hexahedron of
// any completion; if one free vertex of a hexahedron glued to some front
// quad has no candidate left by the pair relations (state/glue_candidates.hpp:
// the labels used so far and the next fresh one, minus those the relations
// rule out), the partial mesh cannot be completed. Checked once per
// hexahedron, when it is posted, on the front quads other than the one it is
// glued to; the counts are computed once per state and shared with the
// front heuristics (MeshState::front_scores).
//
// Sound for every domain: the relations only grow, and a label created later
// has no relation now, so the next fresh label stands for it.
//
// State: none. Runs once (it subscribes to nothing), then is subsumed. Cost:
// 4 row unions per front quad, unless the front heuristic has computed the
// counts for this state.
#pragma once

#include "propagators/hex_rule.hpp"

namespace hexcp::prop {

class FrontLookahead : public HexRule {
 protected:
  FrontLookahead(Gecode::Home home, const HexVars& x, const MeshStateView& s, int hex)
      : HexRule(home, x, s, hex, Gecode::PC_GEN_NONE) {}
  FrontLookahead(Gecode::Space& home, FrontLookahead& p) : HexRule(home, p) {}
  Gecode::ExecStatus filter(Gecode::Space& home) override;

 public:
  static Gecode::ExecStatus post(Gecode::Home home, const HexVars& x, const MeshStateView& s, int hex);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  Gecode::ExecStatus propagate(Gecode::Space& home, const Gecode::ModEventDelta& med) override;
};

}  // namespace hexcp::prop
