// hexcp — propagators: Bipartite.
#include "propagators/bipartite.hpp"

#include "mesh/hex_pattern.hpp"
#include "propagators/bit_ranges.hpp"
#include "propagators/space_alloc.hpp"

using namespace Gecode;

namespace hexcp::prop {

Bipartite::Bipartite(Home home, const IntVarArgs& x, const Problem& pb) : SlotPropagator(home, x, pb) {
  const int n = pb.labels(), w = pb.words();
  cls_ = raw_alloc<int>(home, n);
  col_ = raw_alloc<int>(home, n);
  side_ = raw_alloc<bits::Word>(home, 2 * static_cast<std::size_t>(n) * w);
  bits::clear(side_, 2 * n * w);
  const auto& comp = pb.boundary().vertex_component();
  const auto& components = pb.boundary().components();
  const auto& colouring = pb.boundary().colouring();
  for (int v = 0; v < n; ++v) {
    if (v < pb.nb()) {
      cls_[v] = components[comp[v]].vertices.front();
      col_[v] = colouring[v];  // >= 0: post checked that the boundary is bipartite
    } else {
      cls_[v] = v;
      col_[v] = 0;
    }
    bits::set(side(cls_[v], col_[v]), v);
  }
}

Bipartite::Bipartite(Space& home, Bipartite& p) : SlotPropagator(home, p) {
  const int n = pb_->labels(), w = pb_->words();
  cls_ = raw_alloc<int>(home, n);
  col_ = raw_alloc<int>(home, n);
  side_ = raw_alloc<bits::Word>(home, 2 * static_cast<std::size_t>(n) * w);
  std::copy(p.cls_, p.cls_ + n, cls_);
  std::copy(p.col_, p.col_ + n, col_);
  bits::copy(side_, p.side_, 2 * n * w);
}

ExecStatus Bipartite::post(Home home, const IntVarArgs& x, const Problem& pb) {
  if (!pb.boundary().bipartite()) return ES_FAILED;
  (void)new (home) Bipartite(home, x, pb);
  return ES_OK;
}

Propagator* Bipartite::copy(Space& home) { return new (home) Bipartite(home, *this); }

std::size_t Bipartite::dispose(Space& home) {
  (void)SlotPropagator::dispose(home);
  return sizeof(*this);
}

ExecStatus Bipartite::filter(Space& home, Int::IntView* v) {
  // The classes met by the fixed vertices, each with the colour that
  // position 0 would have: a label b of class c fits position j iff
  // col_[b] ^ cube::colour[j] == offset.
  int cls[8], off[8], k = 0;
  for (int i = 0; i < 8; ++i) {
    if (!v[i].assigned()) continue;
    const int a = v[i].val();
    const int c = cls_[a], o = col_[a] ^ cube::colour[i];
    bool known = false;
    for (int t = 0; t < k; ++t)
      if (cls[t] == c) {
        if (off[t] != o) return ES_FAILED;
        known = true;
      }
    if (!known) {
      cls[k] = c;
      off[k] = o;
      ++k;
    }
  }
  if (k == 0) return ES_FIX;
  const int n = pb_->labels(), w = pb_->words();
  // A stack row, not a Region: a Region takes a lock on Gecode's global
  // pool, which serialises parallel workers.
  bits::Word forb[bits::words_for(Problem::max_labels)];
  bool assigned_one = false;
  for (int j = 0; j < 8; ++j) {
    if (v[j].assigned()) continue;  // checked above
    bits::clear(forb, w);
    for (int t = 0; t < k; ++t) bits::or_into(forb, side(cls[t], off[t] ^ cube::colour[j] ^ 1), w);
    BitRanges it(forb, n);
    const ModEvent me = v[j].minus_r(home, it, false);
    if (me_failed(me)) return ES_FAILED;
    if (me == Int::ME_INT_VAL) assigned_one = true;
  }
  return assigned_one ? ES_NOFIX : ES_FIX;
}

ExecStatus Bipartite::commit_hex(Space&, const Hex& h) {
  const int w = pb_->words();
  const int a = cls_[h[0]], oa = col_[h[0]] ^ cube::colour[0];
  for (int i = 1; i < 8; ++i) {
    const int b = cls_[h[i]], ob = col_[h[i]] ^ cube::colour[i];
    if (b == a) {
      if (ob != oa) return ES_FAILED;
      continue;
    }
    // Class b joins class a, its colours swapped if the offsets differ.
    const int flip = ob ^ oa;
    for (int c = 0; c < 2; ++c) {
      bits::Word* src = side(b, c);
      for (int wi = 0; wi < w; ++wi)
        for (bits::Word bitsw = src[wi]; bitsw; bitsw &= bitsw - 1) {
          const int u = 64 * wi + std::countr_zero(bitsw);
          cls_[u] = a;
          col_[u] = c ^ flip;
        }
      bits::or_into(side(a, c ^ flip), src, w);
    }
    bits::clear(side(b, 0), w);
    bits::clear(side(b, 1), w);
  }
  return ES_OK;
}

void bipartite(Home home, const IntVarArgs& x, const Problem& pb) {
  if (home.failed()) return;
  GECODE_ES_FAIL(Bipartite::post(home, x, pb));
}

}  // namespace hexcp::prop
