// hexcp — mesh core: the three pair relations of a partial mesh (thesis,
// 4.1.2): E (edges), D_Q (quad diagonals) and D_H (interior diagonals of
// hexahedra), as rows of bits over the vertex labels, in one block of
// 3 * n * W words owned by the caller.
#pragma once

#include "mesh/hex_pattern.hpp"
#include "mesh/pair_bits.hpp"
#include "mesh/problem.hpp"
#include "mesh/types.hpp"

namespace hexcp {

class PairRelations {
 public:
  enum Rel { E = 0, DQ = 1, DH = 2 };

  static std::size_t size_words(const Problem& pb) {
    return 3u * static_cast<std::size_t>(pb.labels()) * pb.words();
  }

  /// A view on `mem` (size_words(pb) words).
  PairRelations(bits::Word* mem, int n, int w) : mem_(mem), n_(n), w_(w) {}

  /// Sets the relations of the boundary alone: E = its edges, D_Q = its quad
  /// diagonals, D_H empty.
  void init(const Problem& pb) {
    const std::size_t rows = static_cast<std::size_t>(n_) * w_;
    bits::copy(mem_ + E * rows, pb.boundary_edges(), static_cast<int>(rows));
    bits::copy(mem_ + DQ * rows, pb.boundary_diagonals(), static_cast<int>(rows));
    bits::clear(mem_ + DH * rows, static_cast<int>(rows));
  }

  const bits::Word* row(Rel r, int v) const {
    return mem_ + (static_cast<std::size_t>(r) * n_ + v) * w_;
  }
  bool has(Rel r, int a, int b) const { return bits::test(row(r, a), b); }

  /// Adds the 28 pairs of hexahedron h.
  void add_hex(const Hex& h) {
    for (int i = 0; i < 8; ++i)
      for (int j = i + 1; j < 8; ++j) {
        Rel r = rel_of(cube::kind[i][j]);
        bits::set_pair(mem_ + static_cast<std::size_t>(r) * n_ * w_, w_, h[i], h[j]);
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
  bits::Word* mem_;
  int n_, w_;
};

}  // namespace hexcp
