// hexcp — propagators: the common frame of the slot rules.
#include "propagators/slot_propagator.hpp"

#include "propagators/space_alloc.hpp"

using namespace Gecode;

namespace hexcp::prop {

SlotPropagator::SlotPropagator(Home home, const IntVarArgs& x, const Problem& pb, PropCond pc)
    : Propagator(home), pb_(&pb), cur_(0), slots_(x.size() / 8), pc_(pc) {
  x_ = raw_alloc<Int::IntView>(home, x.size());
  for (int i = 0; i < x.size(); ++i) x_[i] = Int::IntView(x[i]);
  if (slots_ > 0) {
    for (int i = 0; i < 8; ++i) x_[i].subscribe(home, *this, pc_);
    // Subscribing does not schedule: run once in case the slot is already
    // (partly) assigned.
    Int::IntView::schedule(home, *this, Int::ME_INT_VAL);
  }
}

SlotPropagator::SlotPropagator(Space& home, SlotPropagator& p)
    : Propagator(home, p), pb_(p.pb_), cur_(p.cur_), slots_(p.slots_), pc_(p.pc_) {
  const int n = 8 * (slots_ - cur_);
  x_ = raw_alloc<Int::IntView>(home, n);
  for (int i = 0; i < n; ++i) x_[i].update(home, p.x_[i]);
}

ExecStatus SlotPropagator::propagate(Space& home, const ModEventDelta&) {
  while (cur_ < slots_) {
    ExecStatus es;
    do {
      es = filter(home, x_);
      if (es == ES_FAILED) return ES_FAILED;
    } while (es == ES_NOFIX);
    Hex h;
    for (int i = 0; i < 8; ++i) {
      if (!x_[i].assigned()) return ES_FIX;
      h[i] = x_[i].val();
    }
    GECODE_ES_CHECK(commit_hex(home, h));
    ++cur_;
    x_ += 8;
    if (cur_ < slots_)
      for (int i = 0; i < 8; ++i) x_[i].subscribe(home, *this, pc_);
  }
  return home.ES_SUBSUMED(*this);
}

PropCost SlotPropagator::cost(const Space&, const ModEventDelta&) const {
  return PropCost::quadratic(PropCost::LO, 8);
}

void SlotPropagator::reschedule(Space& home) {
  if (cur_ < slots_) Int::IntView::schedule(home, *this, Int::ME_INT_VAL);
}

std::size_t SlotPropagator::dispose(Space& home) {
  if (cur_ < slots_)
    for (int i = 0; i < 8; ++i) x_[i].cancel(home, *this, pc_);
  (void)Propagator::dispose(home);
  return sizeof(*this);
}

}  // namespace hexcp::prop
