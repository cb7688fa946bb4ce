// hexcp — mesh core: the three pair relations of a partial mesh (thesis,
// 4.1.2 and 5.1.3): E (edges), D_Q (quad diagonals) and D_H (interior
// diagonals of hexahedra), as rows of bits over the vertex labels, in
// memory owned by the caller.
//
// In a valid combinatorial mesh the three relations are pairwise disjoint
// and no two hexahedra share an interior diagonal, so what the rules ask is
// "which labels may not be at this pair kind of a new hexahedron": for an
// edge, D_Q or D_H; for a face diagonal, E or D_H; for an interior
// diagonal, any of the three. Since the relations are disjoint, two rows per
// label hold all three: A(v) = D_Q(v) | D_H(v) (not at edge distance) and
// B(v) = E(v) | D_H(v) (not at face-diagonal distance); then E = B - A,
// D_Q = A - B, D_H = A & B, and an interior diagonal may be neither. Each
// label's two rows lie side by side (2 * w words a label), so that a state
// that gains labels grows by appending rows.
#pragma once

#include <vector>

#include "mesh/hex_pattern.hpp"
#include "mesh/pair_bits.hpp"
#include "mesh/problem.hpp"
#include "mesh/types.hpp"

namespace hexcp {

/// The three relations, read-only: a view on rows that someone else owns.
class PairRelationsView {
 public:
  enum Rel { E = 0, DQ = 1, DH = 2 };

  /// Words for labels 0..n-1 of rows of w words.
  static std::size_t size_words(int n, int w) { return 2u * static_cast<std::size_t>(n) * w; }
  static std::size_t size_words(const Problem& pb) { return size_words(pb.labels(), pb.words()); }

  /// A view on `mem` (size_words(n, w) words): labels 0..n-1.
  PairRelationsView(const bits::Word* mem, int n, int w) : mem_(mem), n_(n), w_(w) {}

  /// D_Q(v) | D_H(v): the labels that may not be at edge distance from v.
  const bits::Word* not_edge(int v) const { return mem_ + static_cast<std::size_t>(v) * 2 * w_; }
  /// E(v) | D_H(v): the labels that may not be at face-diagonal distance.
  const bits::Word* not_face_diagonal(int v) const { return not_edge(v) + w_; }

  bool has(Rel r, int a, int b) const {
    const bool x = bits::test(not_edge(a), b), y = bits::test(not_face_diagonal(a), b);
    return r == E ? (y && !x) : r == DQ ? (x && !y) : (x && y);
  }
  /// ORs E(v) into out.
  void edges_into(bits::Word* out, int v) const {
    const bits::Word *x = not_edge(v), *y = not_face_diagonal(v);
    for (int i = 0; i < w_; ++i) out[i] |= y[i] & ~x[i];
  }
  /// ORs D_Q(v) into out.
  void quad_diagonals_into(bits::Word* out, int v) const {
    const bits::Word *x = not_edge(v), *y = not_face_diagonal(v);
    for (int i = 0; i < w_; ++i) out[i] |= x[i] & ~y[i];
  }

  /// Labels u such that (a, u) cannot be a pair of kind k in a new
  /// hexahedron: for an edge, u in D_Q(a) or D_H(a); for a face diagonal,
  /// u in E(a) or D_H(a); for an interior diagonal, u in E(a), D_Q(a) or
  /// D_H(a) (no two hexahedra share an interior diagonal). ORed into out.
  void forbidden_into(bits::Word* out, cube::PairKind k, int a) const {
    if (k != cube::PairKind::FaceDiagonal) bits::or_into(out, not_edge(a), w_);
    if (k != cube::PairKind::Edge) bits::or_into(out, not_face_diagonal(a), w_);
  }

 protected:
  static constexpr int kA = 0, kB = 1;  ///< A(v) = D_Q | D_H, B(v) = E | D_H
  const bits::Word* mem_;
  int n_, w_;
};

/// The three relations on rows it may change (the owner's view).
class PairRelations : public PairRelationsView {
 public:
  /// A view on `mem` (size_words(n, w) words): labels 0..n-1.
  PairRelations(bits::Word* mem, int n, int w) : PairRelationsView(mem, n, w), wmem_(mem) {}

  /// Sets labels 0..n-1 to the relations of the boundary alone: E = its
  /// edges, D_Q = its quad diagonals, D_H empty (w must be pb.words()).
  void init(const Problem& pb) {
    for (int v = 0; v < n_; ++v) {
      if (v < pb.labels()) {
        bits::copy(a_row(v), pb.boundary_diagonals() + static_cast<std::size_t>(v) * w_, w_);
        bits::copy(b_row(v), pb.boundary_edges() + static_cast<std::size_t>(v) * w_, w_);
      } else {
        bits::clear(a_row(v), 2 * w_);
      }
    }
  }

  /// The same from a list of quads over labels below n, for a caller
  /// without a Problem (the shelling engine's surfaces).
  void init(const std::vector<Quad>& quads) {
    bits::clear(wmem_, static_cast<int>(size_words(n_, w_)));
    for (const Quad& q : quads)
      for (int i = 0; i < 4; ++i) {
        add_pair(E, q[i], q[(i + 1) & 3]);
        if (i < 2) add_pair(DQ, q[i], q[i + 2]);
      }
  }

  /// Adds the 28 pairs of hexahedron h (its labels must be below n).
  void add_hex(const Hex& h) {
    for (int i = 0; i < 8; ++i)
      for (int j = i + 1; j < 8; ++j) {
        const cube::PairKind k = cube::kind[i][j];
        if (k != cube::PairKind::Edge) set_pair(kA, h[i], h[j]);
        if (k != cube::PairKind::FaceDiagonal) set_pair(kB, h[i], h[j]);
      }
  }

  /// Adds the pair (a, b) to relation r (it must be in no other: the three
  /// are disjoint; adding it twice to r changes nothing).
  void add_pair(Rel r, int a, int b) {
    if (r != E) set_pair(kA, a, b);
    if (r != DQ) set_pair(kB, a, b);
  }

 private:
  bits::Word* a_row(int v) { return wmem_ + static_cast<std::size_t>(v) * 2 * w_; }
  bits::Word* b_row(int v) { return a_row(v) + w_; }
  void set_pair(int which, int a, int b) {
    bits::set(wmem_ + (static_cast<std::size_t>(a) * 2 + which) * w_, b);
    bits::set(wmem_ + (static_cast<std::size_t>(b) * 2 + which) * w_, a);
  }
  bits::Word* wmem_;
};

}  // namespace hexcp
