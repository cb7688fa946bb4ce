// hexcp — propagators: Z2Homology.
#include "propagators/z2_homology.hpp"

#include "mesh/hex_pattern.hpp"

using namespace Gecode;

namespace hexcp::prop {

Z2Homology::Z2Homology(Space& home, Z2Homology& p) : HexRule(home, p), checked_(p.checked_) {}

ExecStatus Z2Homology::post(Home home, const HexVars& x, const MeshStateView& s, int hex) {
  (void)new (home) Z2Homology(home, x, s, hex);
  return ES_OK;
}

Propagator* Z2Homology::copy(Space& home) { return new (home) Z2Homology(home, *this); }

PropCost Z2Homology::cost(const Space&, const ModEventDelta&) const {
  // Runs after the cheaper rules of the hexahedron (Gecode runs lower costs first).
  return PropCost::cubic(PropCost::LO, 8);
}

ExecStatus Z2Homology::filter(Space& home) {
  const PartialMesh& m = mesh();
  Quad fresh[6];
  int count = 0;
  unsigned mask = 0;
  for (int f = 0; f < 6; ++f) {
    const auto& c = cube::faces[f];
    if (!(x_[c[0]].assigned() && x_[c[1]].assigned() && x_[c[2]].assigned() && x_[c[3]].assigned())) continue;
    const Quad q{x_[c[0]].val(), x_[c[1]].val(), x_[c[2]].val(), x_[c[3]].val()};
    if (bits::test(m.front().open_partners(q[0]), q[2])) continue;  // an existing quad
    mask |= 1u << f;
    fresh[count++] = q;
  }
  const bool complete = all_fixed();
  if ((mask & ~checked_) == 0 && !complete) return ES_FIX;
  checked_ = mask;
  const MeshState& st = state_.state();
  bits::Word* scratch = st.scratch(home, m.cycles().scratch_words(count));
  Z2Reduction r;
  if (m.cycles().closes_odd_cycle(fresh, count, scratch, complete ? &r : nullptr)) return ES_FAILED;
  // The whole hexahedron: its reduction is what the fold will add.
  if (complete) st.keep_reduction(home, hex_, labels(), r);
  return ES_FIX;
}

Soundness Z2Homology::soundness(const QuadMesh& m) {
  bool nested = false, unknown = false;
  for (const auto& c : m.components()) {
    if (c.nesting < 0) unknown = true;
    if (c.nesting > 0) nested = true;
  }
  if (m.bounds_balls())
    return {1, "in a mesh of a ball every 2-cycle of quads bounds a set of hexahedra, so it has an even "
               "number of quads"};
  if (nested)
    return {0, "a component encloses another, so H2(domain; Z2) != 0 (in a hollow ball the outer sphere is a "
               "2-cycle that bounds no hexahedra) and --homology could reject valid meshes"};
  if (unknown)
    return {-1, "the coordinates do not tell whether a component encloses another; --homology is sound only "
                "if none does (then H2(domain; Z2) = 0)"};
  return {1, "no component encloses another, so H2(domain; Z2) = 0 (as for handlebodies) and every 2-cycle "
             "bounds"};
}

}  // namespace hexcp::prop
