// hexcp — mesh core: the front of a partial mesh (thesis 4.1.2,
// "Advancing-front construction", Figure 21).
//
// The front is the set of open quads: boundary quads not yet covered by a
// hexahedron, and faces of exactly one committed hexahedron that are not
// boundary quads. Each open quad keeps the cycle that the hexahedron which
// will cover it must present as its outward face: a boundary quad its own
// outward cycle, a hexahedron's face that face reversed. Quads are records
// in creation order (the boundary's in file order, then the new faces of
// each hexahedron in cube face order, mesh/hex_pattern.hpp), which the front
// heuristics read; a closed quad stays as a closed record, until a copy of a
// front with as many closed records as open ones keeps only the open ones,
// in order. Every corner of an
// open quad is threaded into a list per label (a closed quad leaves the
// lists), so the open quads around a label are walked without scanning the
// front.
//
// Per label a, O(a) is the row of labels c such that (a, c) is a diagonal of
// an open quad. Closed quads are not kept: their diagonals remain in D_Q
// (mesh/pair_relations.hpp), so a diagonal in D_Q but not in O belongs to a
// closed quad.
//
// Memory from an Arena; a copy takes the open quads and the rows of the
// labels in use, so its size follows the partial mesh.
#pragma once

#include <cstdint>

#include "state/arena.hpp"
#include "mesh/pair_bits.hpp"
#include "mesh/types.hpp"

namespace hexcp {

struct FrontQuad {
  std::int16_t v[4];     ///< the wanted cycle
  std::int32_t next[4];  ///< the next corner (4 * record + index) around v[i], or -1
  std::int32_t id;       ///< creation number: the boundary's quads are 0..Fb-1
  std::int32_t open;     ///< 1 while on the front
};

class Front {
 public:
  /// The boundary's quads (outward cycles), all open; rows and lists for
  /// `labels` labels, rows of w words.
  void init(Arena& a, const std::vector<Quad>& boundary_quads, int labels, int w);
  /// A copy of o (its open quads in order), with room for `room_quads` more.
  void copy_from(Arena& a, const Front& o, int room_quads);

  /// Number of open quads.
  int size() const { return open_count_; }
  /// Records 0..records()-1, open ones and closed ones, in creation order.
  int records() const { return quads_.size(); }
  const FrontQuad& operator[](int r) const { return quads_[r]; }
  bool is_open(int r) const { return quads_[r].open != 0; }
  /// O(a): the partners of a through a diagonal of an open quad.
  const bits::Word* open_partners(int a) const { return open_.data() + static_cast<std::size_t>(a) * w_; }
  /// The open record with diagonal (a, c), or -1; *rot is then the index of
  /// a in its cycle (c is at rot + 2).
  int find(int a, int c, int* rot = nullptr) const;
  /// Whether an open quad has label a as a corner.
  bool touches(int a) const { return a < head_.size() && head_[a] >= 0; }
  /// Calls f(record, index of a) for every open quad around label a.
  template <class F>
  void for_each_around(int a, F&& f) const {
    for (int k = head_[a]; k >= 0; k = quads_[k >> 2].next[k & 3]) f(k >> 2, k & 3);
  }

  /// Rows and lists for labels 0..labels-1 (new ones empty).
  void grow_labels(Arena& a, int labels);
  /// Closes open record r.
  void close(int r);
  /// Opens a quad wanting `cycle`.
  void open(Arena& a, const Quad& cycle);

  std::size_t bytes_used() const { return quads_.bytes_used() + open_.bytes_used() + head_.bytes_used(); }

 private:
  void mark(const FrontQuad& q, bool on);
  void thread(int r);
  Store<FrontQuad> quads_;
  Store<bits::Word> open_;     ///< labels x w words
  Store<std::int32_t> head_;   ///< per label: first corner, or -1
  int w_ = 1, open_count_ = 0;
  std::int32_t next_id_ = 0;
};

}  // namespace hexcp
