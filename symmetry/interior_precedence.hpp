// hexcp — symmetry: value precedence over the interior labels (thesis,
// 4.1.2, "Symmetry breaking", symmetry 1).
//
// Interior vertices are interchangeable: any relabelling of a mesh's
// interior vertices is the same mesh. Requiring the interior labels
// nb, nb+1, ... to appear for the first time in this order keeps exactly
// one labelling of each mesh. Two forms, whose counts must agree:
//  - built into branching (the default): when a vertex of the hexahedron
//    under construction is branched on, the alternatives are the labels
//    already used and only the next fresh one (FreshLabels below); the
//    order of first appearance is then the order of construction;
//  - Gecode's precede() over the slot variables in array order
//    (post_interior_precedence), with the brancher offering every label.
// Sound for every domain (it only removes relabelled copies).
#pragma once

#include <gecode/int.hh>

#include "mesh/problem.hpp"

namespace hexcp::sym {

/// The label a new interior vertex takes: one more than the largest
/// interior label used so far (nb if none).
class FreshLabels {
 public:
  explicit FreshLabels(int nb) : next_(nb) {}
  int next() const { return next_; }
  void use(int label) {
    if (label >= next_) next_ = label + 1;
  }
  /// True if `label` may be offered now: a used label or the next fresh one.
  bool offer(int label) const { return label <= next_; }

 private:
  int next_;
};

/// Posts precede(x, nb, nb+1, ..., n-1) on the slot variables.
void post_interior_precedence(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb);

}  // namespace hexcp::sym
