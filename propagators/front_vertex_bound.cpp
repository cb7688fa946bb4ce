// hexcp — propagators: FrontVertexBound.
#include "propagators/front_vertex_bound.hpp"

#include "state/front_corners.hpp"

using namespace Gecode;

namespace hexcp::prop {

long FrontVertexBound::least_hexes(const Front& front, int labels) {
  long need = 0;
  for (int a = 0; a < labels; ++a) need += corner_need(front, a);
  return (need + 7) / 8;
}

ExecStatus FrontVertexBound::post(Home home, const MeshStateView& s, int hex, int slots) {
  const long left = slots - hex;
  // need(a) <= d(a) and the d(a) sum to 4 F: nothing to count while 4 F <= 8 left.
  if (s.mesh().front().size() <= 2 * left) return ES_OK;
  return (s.state().front_need(home) + 7) / 8 > left ? ES_FAILED : ES_OK;
}

}  // namespace hexcp::prop
