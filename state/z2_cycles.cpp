// hexcp — mesh core: the 2-cycles over Z2 of a partial mesh.
#include "state/z2_cycles.hpp"

#include <algorithm>
#include <bit>

namespace hexcp {

namespace {

inline std::uint32_t hash_of(std::uint32_t key) { return key * 2654435761u; }

}  // namespace

bool Z2Cycles::init(Arena& a, const std::vector<std::array<int, 2>>& edges, const std::vector<Quad>& quads) {
  rehash(a, 64);
  for (const auto& e : edges) add_edge(a, e[0], e[1]);
  for (const Quad& q : quads)
    if (!add_quad(a, q)) return false;
  return true;
}

void Z2Cycles::copy_from(Arena& a, const Z2Cycles& o) {
  ne_ = o.ne_;
  rank_ = o.rank_;
  ew_ = o.ew_;
  table_.copy_from(a, o.table_, 0);
  piv_.copy_from(a, o.piv_, 12);
  rows_.copy_from(a, o.rows_, 6 * o.ew_);
  par_.copy_from(a, o.par_, 6);
}

int Z2Cycles::edge(int a, int b) const {
  const std::uint32_t key = key_of(a, b), mask = static_cast<std::uint32_t>(table_.size() - 1);
  for (std::uint32_t i = hash_of(key) & mask;; i = (i + 1) & mask) {
    if (table_[i].key == key) return table_[i].id;
    if (table_[i].key == 0) return -1;
  }
}

void Z2Cycles::rehash(Arena& a, int cap) {
  Store<Slot> old;
  old.copy_from(a, table_, 0);
  table_.resize(a, cap);
  for (int i = 0; i < cap; ++i) table_[i] = Slot{0, 0};
  const std::uint32_t mask = static_cast<std::uint32_t>(cap - 1);
  for (int j = 0; j < old.size(); ++j) {
    if (old[j].key == 0) continue;
    std::uint32_t i = hash_of(old[j].key) & mask;
    while (table_[i].key != 0) i = (i + 1) & mask;
    table_[i] = old[j];
  }
  old.release(a);
}

void Z2Cycles::widen(Arena& a, int words) {
  Store<bits::Word> wide;
  wide.resize(a, rank_ * words);
  for (int r = 0; r < rank_; ++r)
    bits::copy(wide.data() + static_cast<std::size_t>(r) * words, rows_.data() + static_cast<std::size_t>(r) * ew_, ew_);
  rows_.release(a);
  rows_ = wide;
  ew_ = words;
}

int Z2Cycles::add_edge(Arena& a, int u, int v) {
  if (2 * (ne_ + 1) > table_.size()) rehash(a, 2 * table_.size());
  const std::uint32_t key = key_of(u, v), mask = static_cast<std::uint32_t>(table_.size() - 1);
  std::uint32_t i = hash_of(key) & mask;
  while (table_[i].key != 0) i = (i + 1) & mask;
  table_[i] = Slot{key, ne_};
  piv_.push_back(a, -1);
  if (bits::words_for(ne_ + 1) > ew_) widen(a, bits::words_for(ne_ + 1));
  return ne_++;
}

int Z2Cycles::reduce(bits::Word* v, int w, int* parity, const bits::Word* extra, const int* extra_piv,
                     const unsigned char* extra_par, int extras, int extra_w) const {
  for (int k = w - 1; k >= 0;) {
    if (!v[k]) {
      --k;
      continue;
    }
    const int e = 64 * k + 63 - std::countl_zero(v[k]);
    const bits::Word* row = nullptr;
    if (e < ne_ && piv_[e] >= 0) {
      row = rows_.data() + static_cast<std::size_t>(piv_[e]) * ew_;
      *parity ^= par_[piv_[e]];
    } else {
      for (int t = 0; t < extras && !row; ++t)
        if (extra_piv[t] == e) {
          row = extra + static_cast<std::size_t>(t) * extra_w;
          *parity ^= extra_par[t];
        }
    }
    if (!row) return e;
    // The row's bits above its pivot e are zero: words 0..k.
    for (int i = 0; i <= k; ++i) v[i] ^= row[i];
  }
  return -1;
}

bool Z2Cycles::add_quad(Arena& a, const Quad& q) {
  int ids[4];
  for (int i = 0; i < 4; ++i) {
    const int e = edge(q[i], q[(i + 1) & 3]);
    ids[i] = e >= 0 ? e : add_edge(a, q[i], q[(i + 1) & 3]);
  }
  bits::Word* v = static_cast<bits::Word*>(a.allocate(sizeof(bits::Word) * ew_));
  bits::clear(v, ew_);
  for (int e : ids) v[e >> 6] ^= bits::Word(1) << (e & 63);
  int parity = 1;
  const int pivot = reduce(v, ew_, &parity, nullptr, nullptr, nullptr, 0, 0);
  if (pivot >= 0) {
    rows_.resize(a, (rank_ + 1) * ew_);
    bits::copy(rows_.data() + static_cast<std::size_t>(rank_) * ew_, v, ew_);
    par_.push_back(a, static_cast<unsigned char>(parity));
    piv_[pivot] = rank_++;
  }
  a.release(v, sizeof(bits::Word) * ew_);
  return pivot >= 0 || parity == 0;
}

bool Z2Cycles::closes_odd_cycle(const Quad* quads, int count, bits::Word* scratch, Z2Reduction* out) const {
  const int w = bits::words_for(ne_ + 4 * count);
  bits::Word* vec = scratch + static_cast<std::size_t>(count) * w;
  int tpair[24][2], nt = 0, tpiv[6], tk = 0;
  unsigned char tpar[6];
  for (int f = 0; f < count; ++f) {
    bits::clear(vec, w);
    for (int i = 0; i < 4; ++i) {
      const int a = quads[f][i], b = quads[f][(i + 1) & 3];
      int e = edge(a, b);
      for (int t = 0; t < nt && e < 0; ++t)
        if ((tpair[t][0] == a && tpair[t][1] == b) || (tpair[t][0] == b && tpair[t][1] == a)) e = ne_ + t;
      if (e < 0) {
        tpair[nt][0] = a;
        tpair[nt][1] = b;
        e = ne_ + nt++;
      }
      vec[e >> 6] ^= bits::Word(1) << (e & 63);
    }
    int parity = 1;
    const int pivot = reduce(vec, w, &parity, scratch, tpiv, tpar, tk, w);
    if (pivot < 0) {
      if (parity) return true;
      continue;
    }
    bits::copy(scratch + static_cast<std::size_t>(tk) * w, vec, w);
    tpar[tk] = static_cast<unsigned char>(parity);
    tpiv[tk++] = pivot;
  }
  if (out) {
    out->new_edges = nt;
    for (int t = 0; t < nt; ++t) {
      out->pairs[t][0] = tpair[t][0];
      out->pairs[t][1] = tpair[t][1];
    }
    out->rows = tk;
    out->words = w;
    std::copy(tpiv, tpiv + tk, out->piv);
    std::copy(tpar, tpar + tk, out->par);
    out->data = scratch;
  }
  return false;
}

void Z2Cycles::add_reduced(Arena& a, const Z2Reduction& r) {
  for (int t = 0; t < r.new_edges; ++t) add_edge(a, r.pairs[t][0], r.pairs[t][1]);
  // The rows' bits beyond the edges now in the basis are zero.
  const int w = std::min(ew_, r.words);
  for (int t = 0; t < r.rows; ++t) {
    rows_.resize(a, (rank_ + 1) * ew_);
    bits::Word* row = rows_.data() + static_cast<std::size_t>(rank_) * ew_;
    bits::clear(row, ew_);
    bits::copy(row, r.data + static_cast<std::size_t>(t) * r.words, w);
    par_.push_back(a, r.par[t]);
    piv_[r.piv[t]] = rank_++;
  }
}

}  // namespace hexcp
