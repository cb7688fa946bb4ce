// hexcp — propagators: FrontBound.
#include "propagators/front_bound.hpp"

#include <climits>

#include "mesh/hex_pattern.hpp"
#include "propagators/bit_ranges.hpp"

using namespace Gecode;

namespace hexcp::prop {

FrontBound::FrontBound(Home home, const HexVars& x, const MeshStateView& s, int hex, int slots, bool bound)
    : HexRule(home, x, s, hex), bound_(bound), slots_(slots) {}

FrontBound::FrontBound(Space& home, FrontBound& p) : HexRule(home, p), bound_(p.bound_), slots_(p.slots_) {}

long FrontBound::least_closing(int front, int after, bool bound) {
  // The largest front the hexahedra after this one can still close.
  const long most = bound ? 6L * after : (after == 0 ? 0 : LONG_MAX / 4);
  return (front + 6 - most + 1) / 2;  // F + 6 - 2c <= most
}

ExecStatus FrontBound::post(Home home, const HexVars& x, const MeshStateView& s, int hex, int slots,
                            bool bound) {
  // Face 0 always closes the glued quad: if one closing face is enough, the
  // rule has nothing to do for this hexahedron.
  if (least_closing(s.mesh().front().size(), slots - hex - 1, bound) <= 1) return ES_OK;
  (void)new (home) FrontBound(home, x, s, hex, slots, bound);
  return ES_OK;
}

Propagator* FrontBound::copy(Space& home) { return new (home) FrontBound(home, *this); }

int FrontBound::face_status(int f) const {
  const PartialMesh& m = mesh();
  const auto& c = cube::faces[f];
  for (int d = 0; d < 2; ++d) {
    if (!x_[c[d]].assigned() || !x_[c[d + 2]].assigned()) continue;
    const int a = x_[c[d]].val(), b = x_[c[d + 2]].val();
    if (bits::test(m.front().open_partners(a), b)) return 1;
    if (!m.relations().has(PairRelations::DQ, a, b)) return 0;
  }
  return -1;  // (a diagonal of a closed quad fails in FaceMatch)
}

ExecStatus FrontBound::force_closing(Space& home, const int* status) {
  const PartialMesh& m = mesh();
  bool changed = false;
  for (int f = 0; f < 6; ++f) {
    if (status[f] >= 0) continue;
    const auto& c = cube::faces[f];
    for (int d = 0; d < 4; ++d) {
      const int u = c[d], w = c[(d + 2) & 3];
      if (!x_[u].assigned() || x_[w].assigned()) continue;
      BitRanges it(m.front().open_partners(x_[u].val()), m.label_limit());
      const ModEvent me = x_[w].inter_r(home, it, false);
      if (me_failed(me)) return ES_FAILED;
      changed = changed || me != ME_GEN_NONE;
    }
  }
  return changed ? ES_NOFIX : ES_FIX;
}

ExecStatus FrontBound::filter(Space& home) {
  const long c_min = least_closing(mesh().front().size(), slots_ - hex_ - 1, bound_);
  int status[6], known_new = 0, unknown = 0;
  for (int f = 0; f < 6; ++f) {
    status[f] = face_status(f);
    known_new += status[f] == 0;
    unknown += status[f] < 0;
  }
  if (6 - known_new < c_min) return ES_FAILED;
  if (6 - known_new > c_min || unknown == 0) return ES_FIX;
  return force_closing(home, status);
}

}  // namespace hexcp::prop
