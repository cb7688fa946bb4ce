// hexcp — propagators: ForbiddenEdges.
#include "propagators/forbidden_edges.hpp"

#include "mesh/hex_pattern.hpp"

using namespace Gecode;

namespace hexcp::prop {

ForbiddenEdges::ForbiddenEdges(Home home, const IntVarArgs& x, const Problem& pb,
                               const std::vector<std::pair<int, int>>& pairs)
    : SlotPropagator(home, x, pb), pairs_(&pairs) {}

ForbiddenEdges::ForbiddenEdges(Space& home, ForbiddenEdges& p)
    : SlotPropagator(home, p), pairs_(p.pairs_) {}

ExecStatus ForbiddenEdges::post(Home home, const IntVarArgs& x, const Problem& pb,
                                const std::vector<std::pair<int, int>>& pairs) {
  for (auto [a, b] : pairs)
    for (auto& e : pb.boundary().edges())
      if ((e[0] == a && e[1] == b) || (e[0] == b && e[1] == a)) return ES_FAILED;
  (void)new (home) ForbiddenEdges(home, x, pb, pairs);
  return ES_OK;
}

Propagator* ForbiddenEdges::copy(Space& home) { return new (home) ForbiddenEdges(home, *this); }

std::size_t ForbiddenEdges::dispose(Space& home) {
  (void)SlotPropagator::dispose(home);
  return sizeof(*this);
}

ExecStatus ForbiddenEdges::filter(Space& home, Int::IntView* v) {
  bool assigned_one = false;
  for (auto [i, j] : cube::edges)
    for (int side = 0; side < 2; ++side) {
      const int from = side ? j : i, to = side ? i : j;
      if (!v[from].assigned()) continue;
      for (auto [a, b] : *pairs_) {
        const int other = v[from].val() == a ? b : v[from].val() == b ? a : -1;
        if (other < 0) continue;
        const ModEvent me = v[to].nq(home, other);
        if (me_failed(me)) return ES_FAILED;
        if (me == Int::ME_INT_VAL) assigned_one = true;
      }
    }
  return assigned_one ? ES_NOFIX : ES_FIX;
}

ExecStatus ForbiddenEdges::commit_hex(Space&, const Hex&) { return ES_OK; }

void forbidden_edges(Home home, const IntVarArgs& x, const Problem& pb,
                     const std::vector<std::pair<int, int>>& pairs) {
  if (home.failed() || pairs.empty()) return;
  GECODE_ES_FAIL(ForbiddenEdges::post(home, x, pb, pairs));
}

}  // namespace hexcp::prop
