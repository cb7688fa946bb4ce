// hexcp — mesh core: the 2-cycles over Z2 of a partial mesh's quad complex,
// as the rule Z2Homology reads them (propagators/z2_homology.hpp; thesis
// 4.1.2, "we compute a basis for the space of 2-cycles using Gaussian
// elimination, and verify that every element of the basis contains an even
// number of quadrangles").
//
// Each quad is a row of bits over edge ids (vertex pairs numbered in order
// of appearance, the boundary's edges first). The reduced rows are kept in
// echelon form, each with its pivot (its highest bit: the newest edge, so
// that a quad with an edge no other quad has is a new pivot at once) and the
// parity of the set of quads it is the sum of. A new quad is reduced against them: if it
// becomes zero it closes a 2-cycle (itself plus the quads of the rows used)
// of parity 1 + the parities carried; otherwise it joins the rows. Every
// 2-cycle of the complex is a sum of the cycles so closed, so checking each
// one as it closes checks them all.
//
// Everything here only grows along a path of the search (rows are never
// changed once added), and a copy takes the used part: edge ids (an
// open-addressing table), pivots, rows of words_for(edges) words, parities.
#pragma once

#include <cstdint>

#include "state/arena.hpp"
#include "mesh/pair_bits.hpp"
#include "mesh/types.hpp"

namespace hexcp {

/// New quads reduced against a basis without changing it (what
/// Z2Cycles::closes_odd_cycle computes), ready to be appended as they are.
struct Z2Reduction {
  int new_edges = 0;       ///< edges not in the basis yet, in the order they get ids
  int pairs[24][2];
  int rows = 0, words = 0; ///< reduced rows (one per new pivot), of `words` words
  int piv[6];
  unsigned char par[6];
  const bits::Word* data = nullptr;  ///< rows x words, in the caller's scratch
};

class Z2Cycles {
 public:
  /// The complex of the boundary's quads; false if it has an odd 2-cycle.
  bool init(Arena& a, const std::vector<std::array<int, 2>>& edges, const std::vector<Quad>& quads);
  void copy_from(Arena& a, const Z2Cycles& o);

  int num_edges() const { return ne_; }
  int rank() const { return rank_; }

  /// Adds quad q (a new quad of the complex); false if it closes a 2-cycle
  /// with an odd number of quads.
  bool add_quad(Arena& a, const Quad& q);
  /// Whether adding the `count` new quads (at most 6) would close an odd
  /// 2-cycle, without changing anything. `scratch` holds
  /// scratch_words(count) words.
  /// If `out` is given (and no odd cycle closes), the reduction is left in
  /// it, its rows in `scratch`, for add_reduced().
  bool closes_odd_cycle(const Quad* quads, int count, bits::Word* scratch, Z2Reduction* out = nullptr) const;
  /// Appends a reduction made against this very basis: the same as adding
  /// its quads one by one with add_quad.
  void add_reduced(Arena& a, const Z2Reduction& r);
  std::size_t scratch_words(int count) const {
    return static_cast<std::size_t>(count + 1) * bits::words_for(ne_ + 4 * count);
  }

  std::size_t bytes_used() const {
    return table_.bytes_used() + piv_.bytes_used() + rows_.bytes_used() + par_.bytes_used();
  }

 private:
  struct Slot {
    std::uint32_t key;  ///< (a << 16 | b) + 1 for a < b; 0 = empty
    std::int32_t id;
  };
  static std::uint32_t key_of(int a, int b) {
    return a < b ? ((static_cast<std::uint32_t>(a) << 16) | static_cast<std::uint32_t>(b)) + 1
                 : ((static_cast<std::uint32_t>(b) << 16) | static_cast<std::uint32_t>(a)) + 1;
  }
  int edge(int a, int b) const;
  int add_edge(Arena& a, int u, int v);
  void rehash(Arena& a, int cap);
  void widen(Arena& a, int words);
  /// Reduces v (w words, w >= ew_) against the rows and extra rows; returns
  /// the pivot left or -1, accumulating parities into *parity.
  int reduce(bits::Word* v, int w, int* parity, const bits::Word* extra, const int* extra_piv,
             const unsigned char* extra_par, int extras, int extra_w) const;

  Store<Slot> table_;           ///< power-of-two capacity
  Store<std::int32_t> piv_;     ///< per edge id: the row with that pivot, or -1
  Store<bits::Word> rows_;      ///< rank_ rows of ew_ words
  Store<unsigned char> par_;    ///< per row: parity of the quads it sums
  int ne_ = 0, rank_ = 0, ew_ = 1;
};

}  // namespace hexcp
