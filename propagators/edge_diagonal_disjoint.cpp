// hexcp — propagators: EdgeDiagonalDisjoint.
#include "propagators/edge_diagonal_disjoint.hpp"

#include "mesh/pair_relations.hpp"
#include "propagators/bit_ranges.hpp"

#include "propagators/space_alloc.hpp"

using namespace Gecode;

namespace hexcp::prop {

EdgeDiagonalDisjoint::EdgeDiagonalDisjoint(Home home, const IntVarArgs& x, const Problem& pb)
    : SlotPropagator(home, x, pb) {
  rel_ = raw_alloc<bits::Word>(home, PairRelations::size_words(pb));
  PairRelations(rel_, pb.labels(), pb.words()).init(pb);
}

EdgeDiagonalDisjoint::EdgeDiagonalDisjoint(Space& home, EdgeDiagonalDisjoint& p)
    : SlotPropagator(home, p) {
  const std::size_t n = PairRelations::size_words(*pb_);
  rel_ = raw_alloc<bits::Word>(home, n);
  bits::copy(rel_, p.rel_, static_cast<int>(n));
}

ExecStatus EdgeDiagonalDisjoint::post(Home home, const IntVarArgs& x, const Problem& pb) {
  (void)new (home) EdgeDiagonalDisjoint(home, x, pb);
  return ES_OK;
}

Propagator* EdgeDiagonalDisjoint::copy(Space& home) {
  return new (home) EdgeDiagonalDisjoint(home, *this);
}

std::size_t EdgeDiagonalDisjoint::dispose(Space& home) {
  (void)SlotPropagator::dispose(home);
  return sizeof(*this);
}

ExecStatus EdgeDiagonalDisjoint::filter(Space& home, Int::IntView* v) {
  const int n = pb_->labels(), w = pb_->words();
  const PairRelations rel(rel_, n, w);
  // A stack row, not a Region: a Region takes a lock on Gecode's global
  // pool, which serialises parallel workers.
  bits::Word forb[bits::words_for(Problem::max_labels)];
  bool assigned_one = false;
  for (int j = 0; j < 8; ++j) {
    bits::clear(forb, w);
    bool any = false;
    for (int i = 0; i < 8; ++i)
      if (i != j && v[i].assigned()) {
        rel.forbidden_into(forb, cube::kind[i][j], v[i].val());
        any = true;
      }
    if (!any) continue;
    if (v[j].assigned()) {
      if (bits::test(forb, v[j].val())) return ES_FAILED;
    } else {
      BitRanges it(forb, n);
      ModEvent me = v[j].minus_r(home, it, false);
      if (me_failed(me)) return ES_FAILED;
      if (me == Int::ME_INT_VAL) assigned_one = true;
    }
  }
  return assigned_one ? ES_NOFIX : ES_FIX;
}

ExecStatus EdgeDiagonalDisjoint::commit_hex(Space&, const Hex& h) {
  PairRelations(rel_, pb_->labels(), pb_->words()).add_hex(h);
  return ES_OK;
}

void edge_diagonal_disjoint(Home home, const IntVarArgs& x, const Problem& pb) {
  if (home.failed()) return;
  GECODE_ES_FAIL(EdgeDiagonalDisjoint::post(home, x, pb));
}

}  // namespace hexcp::prop
