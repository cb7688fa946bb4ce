// hexcp — propagators: value precedence over the interior labels (thesis,
// 4.1.2, "Symmetry breaking", symmetry 1), in three forms whose counts
// agree (tested).
//
// Interior vertices are interchangeable: any relabelling of a mesh's
// interior vertices is the same mesh. The fresh labels (those not used by
// the committed hexahedra, f0, f0 + 1, ...) must appear for the first time in
// order along the positions v4, v5, v6, v7 of the hexahedron under
// construction (v0..v3 lie on the front, so they are used labels). Since the
// hexahedra are built in an order that is a function of the partial mesh
// alone, this keeps exactly one labelling of each mesh. Propagation, for
// each position j in order: j can be fresh only with a label in
// [f0 + s, f0 + p], where p is the number of earlier positions that can
// still be fresh and s the number that must be; a fixed f0 + t at j needs t
// earlier fresh positions, and if exactly t can be, they are.
//
// That is the propagator InteriorPrecedence (--precedence propagator). The
// other forms:
//  - built into the front brancher (the default, FreshLabels below): the
//    alternatives offered for a vertex are the labels already used and only
//    the next fresh one, so fresh labels appear in the order the vertices
//    are branched on (a function of the domains, hence of the partial mesh);
//  - Gecode's precede() over (v4, v5, v6, v7) with the values f0..f0+3, one
//    per hexahedron (--precedence gecode).
//
// Sound for every domain (it only removes relabelled copies). The
// propagator's state: f0 (an int); it reads bounds, so it wakes on bound
// changes. Cost: 4 positions, at most 8 bound updates.
#pragma once

#include "propagators/hex_rule.hpp"

namespace hexcp::prop {

using prop::HexRule;
using prop::HexVars;
using prop::MeshStateView;

/// The label a new interior vertex takes: one more than the largest label
/// used so far.
class FreshLabels {
 public:
  explicit FreshLabels(int first) : next_(first) {}
  int next() const { return next_; }
  void use(int label) {
    if (label >= next_) next_ = label + 1;
  }
  /// True if `label` may be offered now: a used label or the next fresh one.
  bool offer(int label) const { return label <= next_; }

 private:
  int next_;
};

class InteriorPrecedence : public HexRule {
 protected:
  int first_fresh_;
  InteriorPrecedence(Gecode::Home home, const HexVars& x, const MeshStateView& s, int hex);
  InteriorPrecedence(Gecode::Space& home, InteriorPrecedence& p);
  Gecode::ExecStatus filter(Gecode::Space& home) override;
  /// A fixed fresh label f0 + t at position j: t earlier positions fresh.
  Gecode::ExecStatus need_earlier(Gecode::Space& home, int j, int maybe, bool* changed);

 public:
  static Gecode::ExecStatus post(Gecode::Home home, const HexVars& x, const MeshStateView& s, int hex);
  Gecode::Propagator* copy(Gecode::Space& home) override;
};

/// Posts Gecode's precede() over v4..v7 of the hexahedron under construction
/// with the fresh labels f0 = s.mesh().labels_used(), f0 + 1, ... (those in
/// the label universe).
void post_gecode_precedence(Gecode::Home home, const HexVars& x, const MeshStateView& s);

}  // namespace hexcp::prop
