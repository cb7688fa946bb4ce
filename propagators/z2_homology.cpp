// hexcp — propagators: Z2Homology.
#include "propagators/z2_homology.hpp"

#include <algorithm>
#include <bit>

#include "mesh/hex_pattern.hpp"
#include "propagators/face_match.hpp"
#include "propagators/space_alloc.hpp"

using namespace Gecode;

namespace hexcp::prop {

namespace {

/// Rows in echelon form by lowest bit: reduces v (w words) against `rows`
/// (pivot -> row through `row_of`) and returns its pivot, or -1 if it
/// becomes zero; *parity accumulates the parities of the rows used.
template <class RowOf>
int reduce(bits::Word* v, int w, int* parity, RowOf&& row_of) {
  int k = 0;
  while (k < w) {
    if (!v[k]) {
      ++k;
      continue;
    }
    const int e = 64 * k + std::countr_zero(v[k]);
    int p = 0;
    const bits::Word* row = row_of(e, &p);
    if (!row) return e;
    // The row's bits below e are zero: start at word k.
    for (int i = k; i < w; ++i) v[i] ^= row[i];
    *parity ^= p;
  }
  return -1;
}

}  // namespace

Z2Homology::Z2Homology(Home home, const IntVarArgs& x, const Problem& pb)
    : SlotPropagator(home, x, pb), quads_(boundary_quad_table(home, pb, x.size() / 8)), ne_(0),
      rank_(0), checked_(0) {
  const long n = pb.labels();
  const long eb = pb.boundary().num_edges();
  ecap_ = static_cast<int>(std::max(eb, std::min(eb + 12L * slots_, n * (n - 1) / 2)));
  ew_ = bits::words_for(ecap_);
  ehead_ = raw_alloc<int>(home, n);
  std::fill(ehead_, ehead_ + n, -1);
  enext_ = raw_alloc<int>(home, 2 * static_cast<std::size_t>(ecap_));
  eto_ = raw_alloc<int>(home, 2 * static_cast<std::size_t>(ecap_));
  piv_ = raw_alloc<int>(home, ecap_);
  rcap_ = std::min(ecap_, pb.num_boundary_quads() + 6 * slots_);
  rows_ = raw_alloc<bits::Word>(home, static_cast<std::size_t>(rcap_) * ew_);
  par_ = raw_alloc<unsigned char>(home, rcap_);
  scratch_ = raw_alloc<bits::Word>(home, 7 * static_cast<std::size_t>(ew_));
  for (const auto& e : pb.boundary().edges()) add_edge(e[0], e[1]);
}

Z2Homology::Z2Homology(Space& home, Z2Homology& p)
    : SlotPropagator(home, p),
      quads_(copy_quad_table(home, p.quads_, p.pb_->labels(), p.slots_ - p.cur_)), ne_(p.ne_),
      ecap_(p.ecap_), ew_(p.ew_), rank_(p.rank_), checked_(p.checked_) {
  const int n = pb_->labels();
  ehead_ = raw_alloc<int>(home, n);
  std::copy(p.ehead_, p.ehead_ + n, ehead_);
  enext_ = raw_alloc<int>(home, 2 * static_cast<std::size_t>(ecap_));
  eto_ = raw_alloc<int>(home, 2 * static_cast<std::size_t>(ecap_));
  std::copy(p.enext_, p.enext_ + 2 * ne_, enext_);
  std::copy(p.eto_, p.eto_ + 2 * ne_, eto_);
  piv_ = raw_alloc<int>(home, ecap_);
  std::copy(p.piv_, p.piv_ + ne_, piv_);
  rcap_ = std::min(ecap_, rank_ + 6 * (slots_ - cur_));
  rows_ = raw_alloc<bits::Word>(home, static_cast<std::size_t>(rcap_) * ew_);
  bits::copy(rows_, p.rows_, rank_ * ew_);
  scratch_ = raw_alloc<bits::Word>(home, 7 * static_cast<std::size_t>(ew_));
  par_ = raw_alloc<unsigned char>(home, rcap_);
  std::copy(p.par_, p.par_ + rank_, par_);
}

ExecStatus Z2Homology::post(Home home, const IntVarArgs& x, const Problem& pb) {
  auto* p = new (home) Z2Homology(home, x, pb);
  for (const Quad& q : pb.boundary().quads())
    if (!p->add_quad(q)) return ES_FAILED;
  return ES_OK;
}

Propagator* Z2Homology::copy(Space& home) { return new (home) Z2Homology(home, *this); }

PropCost Z2Homology::cost(const Space&, const ModEventDelta&) const {
  // Runs after the cheaper rules of the slot (Gecode runs lower costs first).
  return PropCost::cubic(PropCost::LO, 8);
}

std::size_t Z2Homology::dispose(Space& home) {
  (void)SlotPropagator::dispose(home);
  return sizeof(*this);
}

int Z2Homology::edge(int a, int b) const {
  for (int k = ehead_[a]; k >= 0; k = enext_[k])
    if (eto_[k] == b) return k >> 1;
  return -1;
}

int Z2Homology::add_edge(int a, int b) {
  const int e = ne_++;
  eto_[2 * e] = b;
  enext_[2 * e] = ehead_[a];
  ehead_[a] = 2 * e;
  eto_[2 * e + 1] = a;
  enext_[2 * e + 1] = ehead_[b];
  ehead_[b] = 2 * e + 1;
  piv_[e] = -1;
  return e;
}

bool Z2Homology::is_quad(int a, int b, int c, int d) const {
  bool found = false;
  quads_.for_each_around(a, [&](int q, int i) {
    const int* y = quads_.cycle(q);
    if (y[(i + 2) & 3] != c) return;
    const int s = y[(i + 1) & 3], t = y[(i + 3) & 3];
    if ((s == b && t == d) || (s == d && t == b)) found = true;
  });
  return found;
}

bool Z2Homology::add_quad(const Quad& q) {
  bits::Word* v = scratch_;
  bits::clear(v, ew_);
  for (int i = 0; i < 4; ++i) {
    const int a = q[i], b = q[(i + 1) & 3];
    int e = edge(a, b);
    if (e < 0) e = add_edge(a, b);
    v[e >> 6] ^= bits::Word(1) << (e & 63);
  }
  int parity = 1;
  const int pivot = reduce(v, ew_, &parity, [&](int e, int* p) -> const bits::Word* {
    const int row = piv_[e];
    if (row < 0) return nullptr;
    *p = par_[row];
    return rows_ + static_cast<std::size_t>(row) * ew_;
  });
  if (pivot < 0) return parity == 0;
  bits::copy(rows_ + static_cast<std::size_t>(rank_) * ew_, v, ew_);
  par_[rank_] = static_cast<unsigned char>(parity);
  piv_[pivot] = rank_++;
  return true;
}

ExecStatus Z2Homology::filter(Space&, Int::IntView* v) {
  int mask = 0, all = 1;
  for (int i = 0; i < 8; ++i) all &= v[i].assigned() ? 1 : 0;
  if (all) return ES_FIX;  // commit_hex checks the complete hexahedron
  for (int f = 0; f < 6; ++f) {
    bool fixed = true;
    for (int i : cube::faces[f]) fixed = fixed && v[i].assigned();
    if (fixed) mask |= 1 << f;
  }
  if ((mask & ~checked_) == 0) return ES_FIX;

  // Tentative rows and edges for the fixed new faces (at most 6 and 12:
  // ids from ne_ on, within ecap_ since each slot adds at most 12 edges and
  // there are at most n(n-1)/2).
  bits::Word* trows = scratch_;
  int tpiv[6], tk = 0;
  unsigned char tpar[6];
  int tpair[12][2], nt = 0;
  bits::Word* vec = scratch_ + 6 * static_cast<std::size_t>(ew_);
  for (int f = 0; f < 6; ++f) {
    if (!(mask & (1 << f))) continue;
    const auto& c = cube::faces[f];
    const Quad q{v[c[0]].val(), v[c[1]].val(), v[c[2]].val(), v[c[3]].val()};
    if (is_quad(q[0], q[1], q[2], q[3])) continue;
    bits::clear(vec, ew_);
    for (int i = 0; i < 4; ++i) {
      const int a = q[i], b = q[(i + 1) & 3];
      int e = edge(a, b);
      if (e < 0) {
        for (int t = 0; t < nt && e < 0; ++t)
          if ((tpair[t][0] == a && tpair[t][1] == b) || (tpair[t][0] == b && tpair[t][1] == a))
            e = ne_ + t;
        if (e < 0) {
          if (nt == 12 || ne_ + nt >= ecap_) return ES_FIX;  // cannot happen; skip the check
          tpair[nt][0] = a;
          tpair[nt][1] = b;
          e = ne_ + nt++;
        }
      }
      vec[e >> 6] ^= bits::Word(1) << (e & 63);
    }
    int parity = 1;
    const int pivot = reduce(vec, ew_, &parity, [&](int e, int* p) -> const bits::Word* {
      if (e < ne_ && piv_[e] >= 0) {
        *p = par_[piv_[e]];
        return rows_ + static_cast<std::size_t>(piv_[e]) * ew_;
      }
      for (int t = 0; t < tk; ++t)
        if (tpiv[t] == e) {
          *p = tpar[t];
          return trows + static_cast<std::size_t>(t) * ew_;
        }
      return nullptr;
    });
    if (pivot < 0) {
      if (parity) return ES_FAILED;
      continue;
    }
    bits::copy(trows + static_cast<std::size_t>(tk) * ew_, vec, ew_);
    tpar[tk] = static_cast<unsigned char>(parity);
    tpiv[tk++] = pivot;
  }
  checked_ = mask;
  return ES_FIX;
}

ExecStatus Z2Homology::commit_hex(Space&, const Hex& h) {
  checked_ = 0;
  for (const auto& f : cube::faces) {
    const Quad q{h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
    if (is_quad(q[0], q[1], q[2], q[3])) continue;
    quads_.add(q);
    if (!add_quad(q)) return ES_FAILED;
  }
  return ES_OK;
}

void z2_homology(Home home, const IntVarArgs& x, const Problem& pb) {
  if (home.failed()) return;
  GECODE_ES_FAIL(Z2Homology::post(home, x, pb));
}

}  // namespace hexcp::prop
