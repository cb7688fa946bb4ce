// hexcp — mesh core: the 2-colouring of a partial mesh's vertex graph, as
// the rule Bipartite reads it (propagators/bipartite.hpp; thesis 4.1.2,
// "meshes of a topological ball ... have a bipartite graph").
//
// A class is a set of labels whose relative colours are fixed: at the start
// one class per boundary component (its 2-colouring, up to a swap of its two
// colours), later the union of the classes a hexahedron joins. A label joins
// the class of the hexahedron in which it is first used, with the colour the
// cube's pattern gives its position (cube::colour); a hexahedron whose
// labels belong to two classes merges them, swapping the colours of one if
// needed. Unused labels have no class. Per class, two rows of bits hold its
// labels of each colour.
#pragma once

#include <cstdint>

#include "state/arena.hpp"
#include "mesh/pair_bits.hpp"
#include "mesh/quad_mesh.hpp"
#include "mesh/types.hpp"

namespace hexcp {

class ColourClasses {
 public:
  /// The boundary's colouring (it must be bipartite); rows of w words for
  /// `labels` labels.
  void init(Arena& a, const QuadMesh& boundary, int labels, int w);
  void copy_from(Arena& a, const ColourClasses& o);

  int num_classes() const { return classes_; }
  /// Classes that still hold labels (merges empty the others).
  int live_classes() const { return live_; }
  /// The class of label v, or -1 if v is unused.
  int class_of(int v) const { return v < cls_.size() ? cls_[v] : -1; }
  int colour_of(int v) const { return col_[v]; }
  /// The labels of class c with colour k.
  const bits::Word* side(int c, int k) const { return sides_.data() + (2 * static_cast<std::size_t>(c) + k) * w_; }

  void grow_labels(Arena& a, int labels);
  /// Folds hexahedron h in (its labels below the labels given to
  /// grow_labels); false if two of its vertices have the wrong relative
  /// colour.
  bool add_hex(const Hex& h);

  std::size_t bytes_used() const { return cls_.bytes_used() + col_.bytes_used() + sides_.bytes_used(); }

 private:
  void join(int v, int c, int k);
  void merge(int into, int from, int flip);
  Store<std::int16_t> cls_;
  Store<std::uint8_t> col_;
  Store<bits::Word> sides_;  ///< (2 * class + colour) x w words
  int classes_ = 0, live_ = 0, w_ = 1;
};

}  // namespace hexcp
