// hexcp — propagators: EdgeDiagonalDisjoint.
#include "propagators/edge_diagonal_disjoint.hpp"

#include "state/glue_candidates.hpp"
#include "propagators/bit_ranges.hpp"

using namespace Gecode;

namespace hexcp::prop {

EdgeDiagonalDisjoint::EdgeDiagonalDisjoint(Space& home, EdgeDiagonalDisjoint& p)
    : HexRule(home, p), done_(p.done_) {}

void EdgeDiagonalDisjoint::glued(const PartialMesh& m, const Glued& g, GluedRows forb) {
  for (int j = 4; j < 8; ++j) glued_relation_forbidden(m, g, j, forb + static_cast<std::size_t>(j - 4) * m.words());
}

ExecStatus EdgeDiagonalDisjoint::post(Home home, const HexVars& x, const MeshStateView& s, int hex) {
  (void)new (home) EdgeDiagonalDisjoint(home, x, s, hex);
  return ES_OK;
}

Propagator* EdgeDiagonalDisjoint::copy(Space& home) { return new (home) EdgeDiagonalDisjoint(home, *this); }

ExecStatus EdgeDiagonalDisjoint::filter(Space& home) {
  const PartialMesh& m = mesh();
  const PairRelationsView rel = m.relations();
  const int w = m.words(), n = m.label_limit();
  // Stack rows, not a Region: a Region takes a lock on Gecode's global
  // pool, which serialises parallel workers. kinds[k]: the labels that
  // cannot be at pair kind k + 1 (edge, face diagonal, interior diagonal).
  bits::Word kinds[3][bits::words_for(Problem::max_labels)];
  bits::Word forb[8][bits::words_for(Problem::max_labels)];
  for (unsigned fresh = fixed_mask() & ~done_; fresh; fresh = fixed_mask() & ~done_) {
    done_ |= fresh;
    unsigned touched = 0;
    for (int i = 0; i < 8; ++i) {
      if (!(fresh >> i & 1u)) continue;
      const int a = x_[i].val();
      for (int k = 0; k < 3; ++k) {
        bits::clear(kinds[k], w);
        rel.forbidden_into(kinds[k], static_cast<cube::PairKind>(k + 1), a);
      }
      for (int j = 0; j < 8; ++j) {
        if (j == i) continue;
        const bits::Word* f = kinds[static_cast<int>(cube::kind[i][j]) - 1];
        if (x_[j].assigned()) {
          if (bits::test(f, x_[j].val())) return ES_FAILED;
          continue;
        }
        if (!(touched >> j & 1u)) bits::clear(forb[j], w);
        bits::or_into(forb[j], f, w);
        touched |= 1u << j;
      }
    }
    for (int j = 0; j < 8; ++j) {
      if (!(touched >> j & 1u) || x_[j].assigned()) continue;
      BitRanges it(forb[j], n);
      if (me_failed(x_[j].minus_r(home, it, false))) return ES_FAILED;
    }
  }
  return ES_FIX;
}

}  // namespace hexcp::prop
