// hexcp — mesh core: the three pair relations of a partial mesh (thesis,
// 4.1.2): E (edges), D_Q (quad diagonals) and D_H (interior diagonals of
// hexahedra), as rows of bits over the vertex labels, in one block of
// 3 * n * W words owned by the caller.
#pragma once

#include <vector>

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

  /// Words for n vertex labels (a caller without a Problem: the shelling engine).
  static std::size_t size_words(int n) {
    return 3u * static_cast<std::size_t>(n) * bits::words_for(n);
  }

  /// Sets the relations of the boundary alone: E = its edges, D_Q = its quad
  /// diagonals, D_H empty.
  void init(const Problem& pb) {
    const std::size_t rows = static_cast<std::size_t>(n_) * w_;
    bits::copy(mem_ + E * rows, pb.boundary_edges(), static_cast<int>(rows));
    bits::copy(mem_ + DQ * rows, pb.boundary_diagonals(), static_cast<int>(rows));
    bits::clear(mem_ + DH * rows, static_cast<int>(rows));
  }

  /// The same from a list of quads over labels 0..n-1 (no Problem needed).
  void init(const std::vector<Quad>& quads) {
    bits::clear(mem_, static_cast<int>(3u * static_cast<std::size_t>(n_) * w_));
    for (const Quad& q : quads)
      for (int i = 0; i < 4; ++i) {
        bits::set_pair(mem_ + E * static_cast<std::size_t>(n_) * w_, w_, q[i], q[(i + 1) & 3]);
        if (i < 2) bits::set_pair(mem_ + DQ * static_cast<std::size_t>(n_) * w_, w_, q[i], q[i + 2]);
      }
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
    const unsigned m = forbidden_for(k);
    for (int r = E; r <= DH; ++r)
      if (m >> r & 1u) bits::or_into(out, row(static_cast<Rel>(r), a), w_);
  }

  /// The same rule for one pair: true if (a, b) may be a pair of kind k in
  /// a new hexahedron.
  bool allows(cube::PairKind k, int a, int b) const {
    const unsigned m = forbidden_for(k);
    for (int r = E; r <= DH; ++r)
      if ((m >> r & 1u) && has(static_cast<Rel>(r), a, b)) return false;
    return true;
  }

  /// Adds (a, b) to relation r; false if it was there already (so that an
  /// undo log removes only what it added).
  bool add_pair(Rel r, int a, int b) {
    if (has(r, a, b)) return false;
    bits::set_pair(mem_ + static_cast<std::size_t>(r) * n_ * w_, w_, a, b);
    return true;
  }
  void remove_pair(Rel r, int a, int b) {
    bits::Word* rows = mem_ + static_cast<std::size_t>(r) * n_ * w_;
    bits::reset(rows + static_cast<std::size_t>(a) * w_, b);
    bits::reset(rows + static_cast<std::size_t>(b) * w_, a);
  }

  /// The relations a pair of kind k of a new hexahedron must not already be
  /// in (bit r for Rel r): an edge not in D_Q or D_H, a face diagonal not in
  /// E or D_H, an interior diagonal in none of the three.
  static unsigned forbidden_for(cube::PairKind k) {
    if (k == cube::PairKind::Edge) return 1u << DQ | 1u << DH;
    if (k == cube::PairKind::FaceDiagonal) return 1u << E | 1u << DH;
    return 1u << E | 1u << DQ | 1u << DH;
  }

  static Rel rel_of(cube::PairKind k) {
    return k == cube::PairKind::Edge ? E : k == cube::PairKind::FaceDiagonal ? DQ : DH;
  }

 private:
  bits::Word* mem_;
  int n_, w_;
};

}  // namespace hexcp
