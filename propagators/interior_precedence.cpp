// hexcp — propagators: value precedence over the interior labels.
#include "propagators/interior_precedence.hpp"

#include <algorithm>

#include <gecode/minimodel.hh>

using namespace Gecode;

namespace hexcp::prop {

InteriorPrecedence::InteriorPrecedence(Home home, const HexVars& x, const MeshStateView& s, int hex)
    : HexRule(home, x, s, hex, Int::PC_INT_BND), first_fresh_(s.mesh().labels_used()) {}

InteriorPrecedence::InteriorPrecedence(Space& home, InteriorPrecedence& p)
    : HexRule(home, p), first_fresh_(p.first_fresh_) {}

ExecStatus InteriorPrecedence::post(Home home, const HexVars& x, const MeshStateView& s, int hex) {
  (void)new (home) InteriorPrecedence(home, x, s, hex);
  return ES_OK;
}

Propagator* InteriorPrecedence::copy(Space& home) { return new (home) InteriorPrecedence(home, *this); }

ExecStatus InteriorPrecedence::need_earlier(Space& home, int j, int maybe, bool* changed) {
  const int t = x_[j].val() - first_fresh_;
  if (maybe < t) return ES_FAILED;
  if (maybe > t) return ES_OK;
  for (int i = 4; i < j; ++i)
    if (x_[i].max() >= first_fresh_ && !note_event(x_[i].gq(home, first_fresh_), changed)) return ES_FAILED;
  return ES_OK;
}

ExecStatus InteriorPrecedence::filter(Space& home) {
  const int f0 = first_fresh_;
  bool changed = false;
  int maybe = 0, sure = 0;  // earlier positions that can be / must be fresh
  for (int j = 4; j < 8; ++j) {
    Int::IntView& v = x_[j];
    if (v.max() >= f0) {
      // Fresh labels only within [f0 + sure, f0 + maybe].
      if (!note_event(v.lq(home, f0 + maybe), &changed)) return ES_FAILED;
      if (v.min() >= f0 && !note_event(v.gq(home, f0 + sure), &changed)) return ES_FAILED;
      if (v.min() < f0 && sure > 0) {
        Iter::Ranges::Singleton r(f0, f0 + sure - 1);
        if (!note_event(v.minus_r(home, r, false), &changed)) return ES_FAILED;
      }
    }
    if (v.assigned() && v.val() >= f0) GECODE_ES_CHECK(need_earlier(home, j, maybe, &changed));
    if (v.max() >= f0) ++maybe;
    if (v.min() >= f0) ++sure;
  }
  return changed ? ES_NOFIX : ES_FIX;
}

void post_gecode_precedence(Home home, const HexVars& x, const MeshStateView& s) {
  const int f0 = s.mesh().labels_used(), end = std::min(f0 + 4, s.mesh().label_limit());
  if (end - f0 < 2) return;
  IntArgs c(end - f0);
  for (int i = 0; i < end - f0; ++i) c[i] = f0 + i;
  precede(home, IntVarArgs{x[4], x[5], x[6], x[7]}, c);
}

}  // namespace hexcp::prop
