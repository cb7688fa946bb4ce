// hexcp — propagators: FrontLookahead.
#include "propagators/front_lookahead.hpp"

using namespace Gecode;

namespace hexcp::prop {

ExecStatus FrontLookahead::post(Home home, const HexVars& x, const MeshStateView& s, int hex) {
  (void)new (home) FrontLookahead(home, x, s, hex);
  return ES_OK;
}

Propagator* FrontLookahead::copy(Space& home) { return new (home) FrontLookahead(home, *this); }

ExecStatus FrontLookahead::filter(Space& home) {
  const PartialMesh& m = mesh();
  // The glued quad: face (v0, v3, v2, v1) of this hexahedron.
  const int glued = m.front().find(x_[0].val(), x_[2].val());
  const GlueScore* scores = state_.state().front_scores(home);
  for (int r = 0; r < m.front().records(); ++r)
    if (r != glued && m.front().is_open(r) && scores[r].fewest == 0) return ES_FAILED;
  return ES_FIX;
}

ExecStatus FrontLookahead::propagate(Space& home, const ModEventDelta& med) {
  if (mesh().num_hexes() > hex_) return home.ES_SUBSUMED(*this);
  if (filter(home) == ES_FAILED) return ES_FAILED;
  (void)med;
  return home.ES_SUBSUMED(*this);
}

}  // namespace hexcp::prop
