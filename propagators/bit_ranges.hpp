// hexcp — propagators: a Gecode range iterator over the set bits of a row
// (mesh/pair_bits.hpp), so that a domain can lose a set of labels in one
// minus_r / inter_r.
#pragma once

#include <algorithm>
#include <stdexcept>

#include <gecode/int.hh>

#include "mesh/pair_bits.hpp"

namespace hexcp::prop {

class BitRanges {
 public:
  BitRanges(const bits::Word* row, int n) : row_(row), n_(n) { find(0); }
  bool operator()() const { return lo_ < n_; }
  void operator++() { find(hi_ + 1); }
  int min() const { return lo_; }
  int max() const { return hi_; }

 private:
  int next_set(int b) const {
    while (b < n_) {
      bits::Word w = row_[b >> 6] >> (b & 63);
      if (w) return b + std::countr_zero(w);
      b = (b | 63) + 1;
    }
    return n_;
  }
  int next_clear(int b) const {
    while (b < n_) {
      bits::Word w = ~row_[b >> 6] >> (b & 63);
      if (w) return std::min(n_, b + static_cast<int>(std::countr_zero(w)));
      b = (b | 63) + 1;
    }
    return n_;
  }
  void find(int from) {
    lo_ = next_set(from);
    if (lo_ < n_) hi_ = next_clear(lo_) - 1;
  }
  const bits::Word* row_;
  int n_;
  int lo_ = 0, hi_ = -1;
};

/// Removes the labels whose bit is set in `forbidden` (a row of n bits) from
/// x. x must have a subscriber: in Gecode 6.2 pruning a variable that no
/// propagator subscribes to yet decrements a null pointer in
/// VarImp::schedule (undefined behaviour, reported by UBSan), so a new
/// hexahedron's variables are pruned after its rules are posted.
inline Gecode::ModEvent prune_row(Gecode::Space& home, Gecode::Int::IntView x, const bits::Word* forbidden, int n) {
  BitRanges it(forbidden, n);
  if (!it()) return Gecode::Int::ME_INT_NONE;
  if (x.degree() == 0) throw std::logic_error("hexcp: pruning a variable no propagator subscribes to");
  return x.minus_r(home, it, false);
}

}  // namespace hexcp::prop
