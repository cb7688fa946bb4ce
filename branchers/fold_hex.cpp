// hexcp — branchers: FoldHex.
#include "branchers/fold_hex.hpp"

using namespace Gecode;

namespace hexcp::branch {

FoldHex::FoldHex(Home home, const prop::HexVars& x, const prop::MeshStateHandle& s, int hex)
    : Propagator(home), state_(s), hex_(hex) {
  for (int i = 0; i < 8; ++i) {
    x_[i] = Int::IntView(x[i]);
    if (!x_[i].assigned()) x_[i].subscribe(home, *this, Int::PC_INT_VAL, false);
  }
  Int::IntView::schedule(home, *this, Int::ME_INT_VAL);
}

FoldHex::FoldHex(Space& home, FoldHex& p) : Propagator(home, p), hex_(p.hex_) {
  for (int i = 0; i < 8; ++i) x_[i].update(home, p.x_[i]);
  state_.update(home, p.state_);
}

ExecStatus FoldHex::post(Home home, const prop::HexVars& x, const prop::MeshStateHandle& s, int hex) {
  (void)new (home) FoldHex(home, x, s, hex);
  return ES_OK;
}

Propagator* FoldHex::copy(Space& home) { return new (home) FoldHex(home, *this); }

ExecStatus FoldHex::propagate(Space& home, const ModEventDelta&) {
  Hex h;
  for (int i = 0; i < 8; ++i) {
    if (!x_[i].assigned()) return ES_FIX;
    h[i] = x_[i].val();
  }
  if (!state_.ensure_folded(home, hex_, h)) return ES_FAILED;
  return home.ES_SUBSUMED(*this);
}

PropCost FoldHex::cost(const Space&, const ModEventDelta&) const { return PropCost::record(); }

void FoldHex::reschedule(Space& home) {
  for (auto& v : x_)
    if (!v.assigned()) v.reschedule(home, *this, Int::PC_INT_VAL);
}

std::size_t FoldHex::dispose(Space& home) {
  for (auto& v : x_)
    if (!v.assigned()) v.cancel(home, *this, Int::PC_INT_VAL);
  (void)Propagator::dispose(home);
  return sizeof(*this);
}

}  // namespace hexcp::branch
