// hexcp — propagators: DistinctVertices.
#include "propagators/distinct_vertices.hpp"

using namespace Gecode;

namespace hexcp::prop {

DistinctVertices::DistinctVertices(Home home, const IntVarArgs& x, const Problem& pb)
    : SlotPropagator(home, x, pb) {}

DistinctVertices::DistinctVertices(Space& home, DistinctVertices& p) : SlotPropagator(home, p) {}

ExecStatus DistinctVertices::post(Home home, const IntVarArgs& x, const Problem& pb) {
  (void)new (home) DistinctVertices(home, x, pb);
  return ES_OK;
}

Propagator* DistinctVertices::copy(Space& home) { return new (home) DistinctVertices(home, *this); }

std::size_t DistinctVertices::dispose(Space& home) {
  (void)SlotPropagator::dispose(home);
  return sizeof(*this);
}

ExecStatus DistinctVertices::filter(Space& home, Int::IntView* v) {
  // Every fixed label leaves the others; a view fixed by that is handled in
  // the same pass or the next, so the result is the fixpoint.
  bool done[8] = {};
  for (bool again = true; again;) {
    again = false;
    for (int i = 0; i < 8; ++i) {
      if (done[i] || !v[i].assigned()) continue;
      done[i] = true;
      const int label = v[i].val();
      for (int j = 0; j < 8; ++j) {
        if (j == i) continue;
        const ModEvent me = v[j].nq(home, label);
        if (me_failed(me)) return ES_FAILED;
        if (me == Int::ME_INT_VAL) again = true;
      }
    }
  }
  return ES_FIX;
}

ExecStatus DistinctVertices::commit_hex(Space&, const Hex&) { return ES_OK; }

void distinct_vertices(Home home, const IntVarArgs& x, const Problem& pb) {
  if (home.failed()) return;
  GECODE_ES_FAIL(DistinctVertices::post(home, x, pb));
}

}  // namespace hexcp::prop
