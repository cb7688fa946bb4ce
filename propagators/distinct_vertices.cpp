// hexcp — propagators: DistinctVertices.
#include "propagators/distinct_vertices.hpp"

using namespace Gecode;

namespace hexcp::prop {

DistinctVertices::DistinctVertices(Space& home, DistinctVertices& p) : HexRule(home, p), done_(p.done_) {}

void DistinctVertices::glued(const PartialMesh& m, const Glued& g, GluedRows forb) {
  for (int j = 0; j < 4; ++j)
    for (int v : g) bits::set(forb + static_cast<std::size_t>(j) * m.words(), v);
}

ExecStatus DistinctVertices::post(Home home, const HexVars& x, const MeshStateView& s, int hex) {
  (void)new (home) DistinctVertices(home, x, s, hex);
  return ES_OK;
}

Propagator* DistinctVertices::copy(Space& home) { return new (home) DistinctVertices(home, *this); }

ExecStatus DistinctVertices::filter(Space& home) {
  // A view fixed by a removal is handled in the next round.
  for (unsigned fresh = fixed_mask() & ~done_; fresh; fresh = fixed_mask() & ~done_) {
    done_ |= fresh;
    for (int i = 0; i < 8; ++i) {
      if (!(fresh >> i & 1u)) continue;
      const int label = x_[i].val();
      for (int j = 0; j < 8; ++j)
        if (j != i && me_failed(x_[j].nq(home, label))) return ES_FAILED;
    }
  }
  return ES_FIX;
}

}  // namespace hexcp::prop
