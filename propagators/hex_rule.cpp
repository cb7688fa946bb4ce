// hexcp — propagators: the frame of the rules on the hexahedron under
// construction.
#include "propagators/hex_rule.hpp"

using namespace Gecode;

namespace hexcp::prop {

HexRule::HexRule(Home home, const HexVars& x, const MeshStateView& s, int hex, PropCond pc)
    : Propagator(home), state_(s), hex_(hex), pc_(pc) {
  for (int i = 0; i < 8; ++i) {
    x_[i] = Int::IntView(x[i]);
    if (pc_ != PC_GEN_NONE && !x_[i].assigned()) x_[i].subscribe(home, *this, pc_, false);
  }
  // Subscribing does not schedule: run once for what is fixed already.
  Int::IntView::schedule(home, *this, Int::ME_INT_VAL);
}

HexRule::HexRule(Space& home, HexRule& p) : Propagator(home, p), hex_(p.hex_), pc_(p.pc_) {
  for (int i = 0; i < 8; ++i) x_[i].update(home, p.x_[i]);
  state_.update(home, p.state_);
}

ExecStatus HexRule::check_complete(Space&) { return ES_OK; }

bool HexRule::all_fixed() const {
  for (const auto& v : x_)
    if (!v.assigned()) return false;
  return true;
}

unsigned HexRule::fixed_mask() const {
  unsigned m = 0;
  for (int i = 0; i < 8; ++i)
    if (x_[i].assigned()) m |= 1u << i;
  return m;
}

Hex HexRule::labels() const {
  Hex h;
  for (int i = 0; i < 8; ++i) h[i] = x_[i].assigned() ? x_[i].val() : -1;
  return h;
}

ExecStatus HexRule::propagate(Space& home, const ModEventDelta&) {
  if (mesh().num_hexes() > hex_) return home.ES_SUBSUMED(*this);  // folded by a replay
  // To the rule's own fixpoint: when its own pruning fixes the last vertex,
  // the whole hexahedron must still be seen before the rule is subsumed.
  ExecStatus es;
  do {
    es = filter(home);
    if (es == ES_FAILED) return ES_FAILED;
  } while (es == ES_NOFIX);
  if (all_fixed()) {
    GECODE_ES_CHECK(check_complete(home));
    return home.ES_SUBSUMED(*this);
  }
  return ES_FIX;
}

PropCost HexRule::cost(const Space&, const ModEventDelta&) const {
  return PropCost::quadratic(PropCost::LO, 8);
}

void HexRule::reschedule(Space& home) {
  if (pc_ == PC_GEN_NONE)
    Int::IntView::schedule(home, *this, Int::ME_INT_VAL);
  else
    for (auto& v : x_) v.reschedule(home, *this, pc_);
}

std::size_t HexRule::dispose(Space& home) {
  if (pc_ != PC_GEN_NONE)
    for (auto& v : x_) v.cancel(home, *this, pc_);
  (void)Propagator::dispose(home);
  return sizeof(*this);
}

}  // namespace hexcp::prop
