// hexcp — propagators: ForbiddenEdges.
#include "propagators/forbidden_edges.hpp"

#include "mesh/hex_pattern.hpp"

using namespace Gecode;

namespace hexcp::prop {

ExecStatus ForbiddenEdges::post(Home home, const HexVars& x, const MeshStateView& s, int hex,
                                const LabelPairs& pairs) {
  (void)new (home) ForbiddenEdges(home, x, s, hex, pairs);
  return ES_OK;
}

Propagator* ForbiddenEdges::copy(Space& home) { return new (home) ForbiddenEdges(home, *this); }

ExecStatus ForbiddenEdges::filter(Space& home) {
  bool assigned_one = false;
  for (auto [i, j] : cube::edges)
    for (int side = 0; side < 2; ++side) {
      const int from = side ? j : i, to = side ? i : j;
      if (!x_[from].assigned()) continue;
      for (auto [a, b] : *pairs_) {
        const int other = x_[from].val() == a ? b : x_[from].val() == b ? a : -1;
        if (other < 0) continue;
        const ModEvent me = x_[to].nq(home, other);
        if (me_failed(me)) return ES_FAILED;
        if (me == Int::ME_INT_VAL) assigned_one = true;
      }
    }
  return assigned_one ? ES_NOFIX : ES_FIX;
}

bool forbids_boundary_edge(const Problem& pb, const LabelPairs& pairs) {
  for (auto [a, b] : pairs)
    for (auto& e : pb.boundary().edges())
      if ((e[0] == a && e[1] == b) || (e[0] == b && e[1] == a)) return true;
  return false;
}

}  // namespace hexcp::prop
