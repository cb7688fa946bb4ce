// hexcp — mesh core: the three pair relations of a partial mesh (thesis,
// 4.1.2 and 5.1.3): E (edges), D_Q (quad diagonals) and D_H (interior
// diagonals of hexahedra), as rows of bits over the vertex labels, in
// memory owned by the caller: for each label its E, D_Q and D_H rows side
// by side (3 * w words a label), so that a state that gains labels grows by
// appending rows.
//
// In a valid combinatorial mesh the three relations are pairwise disjoint
// and no two hexahedra share an interior diagonal; forbidden_into() gives,
// for one vertex of a new hexahedron and a pair kind of the cube, the labels
// the other vertex of the pair cannot take.
#pragma once

#include "mesh/hex_pattern.hpp"
#include "mesh/pair_bits.hpp"
#include "mesh/problem.hpp"
#include "mesh/types.hpp"

namespace hexcp {

class PairRelations {
 public:
  enum Rel { E = 0, DQ = 1, DH = 2 };

  /// Words for labels 0..n-1 of rows of w words.
  static std::size_t size_words(int n, int w) { return 3u * static_cast<std::size_t>(n) * w; }
  static std::size_t size_words(const Problem& pb) { return size_words(pb.labels(), pb.words()); }

  /// A view on `mem` (size_words(n, w) words): labels 0..n-1.
  PairRelations(bits::Word* mem, int n, int w) : mem_(mem), n_(n), w_(w) {}

  /// Sets labels 0..n-1 to the relations of the boundary alone: E = its
  /// edges, D_Q = its quad diagonals, D_H empty (w must be pb.words()).
  void init(const Problem& pb) {
    for (int v = 0; v < n_; ++v) {
      bits::Word* r = mem_ + static_cast<std::size_t>(v) * 3 * w_;
      if (v < pb.labels()) {
        bits::copy(r + E * w_, pb.boundary_edges() + static_cast<std::size_t>(v) * w_, w_);
        bits::copy(r + DQ * w_, pb.boundary_diagonals() + static_cast<std::size_t>(v) * w_, w_);
      } else {
        bits::clear(r, 2 * w_);
      }
      bits::clear(r + DH * w_, w_);
    }
  }

  const bits::Word* row(Rel r, int v) const {
    return mem_ + (static_cast<std::size_t>(v) * 3 + r) * w_;
  }
  bool has(Rel r, int a, int b) const { return bits::test(row(r, a), b); }

  /// Adds the 28 pairs of hexahedron h (its labels must be below n).
  void add_hex(const Hex& h) {
    for (int i = 0; i < 8; ++i)
      for (int j = i + 1; j < 8; ++j) {
        const Rel r = rel_of(cube::kind[i][j]);
        bits::set(at(r, h[i]), h[j]);
        bits::set(at(r, h[j]), h[i]);
      }
  }

  /// Labels u such that (a, u) cannot be a pair of kind k in a new
  /// hexahedron: for an edge, u in D_Q(a) or D_H(a); for a face diagonal,
  /// u in E(a) or D_H(a); for an interior diagonal, u in E(a), D_Q(a) or
  /// D_H(a) (no two hexahedra share an interior diagonal). ORed into out.
  void forbidden_into(bits::Word* out, cube::PairKind k, int a) const {
    if (k != cube::PairKind::Edge) bits::or_into(out, row(E, a), w_);
    if (k != cube::PairKind::FaceDiagonal) bits::or_into(out, row(DQ, a), w_);
    bits::or_into(out, row(DH, a), w_);
  }

  static Rel rel_of(cube::PairKind k) {
    return k == cube::PairKind::Edge ? E : k == cube::PairKind::FaceDiagonal ? DQ : DH;
  }

 private:
  bits::Word* at(Rel r, int v) { return mem_ + (static_cast<std::size_t>(v) * 3 + r) * w_; }
  bits::Word* mem_;
  int n_, w_;
};

}  // namespace hexcp
