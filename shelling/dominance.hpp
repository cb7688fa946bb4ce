// hexcp — shelling: symmetry breaking by dominance detection (SBDD;
// thesis 5.1.4.2–5.1.4.3, Algorithms 6 and 7).
//
// The explored part of the tree is one sequence (Figure 35): the
// hexahedra of the current path, each marked as a branching point, and
// after each of them its children whose subtrees are fully explored (the
// no-goods). A node is dominated when, for some automorphism s of the
// boundary, its partial mesh H contains the image of a no-good (the path
// down to it and itself) and the hexahedra of H outside that image can be
// inserted by flips starting from it, in some order (Algorithm 7, at most
// `budget` orders tried). Algorithm 6 finds the image hexahedron by
// hexahedron: s is known on the boundary; each hexahedron of the sequence
// has a face that was glued when it was inserted, whose vertices s already
// maps, so its image is one of the (at most 2) hexahedra of H on the image
// of that face, and that one extends s to the 4 vertices off the face.
//
// Soundness: if a dominated node N were pruned, every mesh M below N still
// has a class representative: s^-1(M) is reached from the no-good by flips
// (the order found, then N's own path), so it lies in the no-good's
// subtree, which was explored (up to nodes pruned earlier, by induction on
// the order of exploration). Only a found order prunes: a budget that runs
// out never does. Limits are kept: the image has as many hexahedra and
// interior vertices. The test may miss a dominated node (a greedy choice
// of image, the budget), never invent one; classes met twice are removed
// by the search through mesh_class_form.
#pragma once

#include <cstdint>
#include <vector>

#include "shelling/state.hpp"
#include "symmetry/automorphisms.hpp"

namespace hexcp::shell {

class NoGoods {
 public:
  /// A node on the path: its hexahedron and one of its glued faces.
  void enter(const Hex& h, int glued_face);
  /// Its subtree is explored: it becomes a no-good of its parent.
  void leave();
  std::size_t size() const { return items_.size(); }

  /// Whether the partial mesh of `state` (the node to test, its own
  /// hexahedron inserted but not entered) is dominated.
  bool dominated(const ShellState& state, const std::vector<Quad>& boundary,
                 const std::vector<sym::SurfaceMap>& group, int budget);

 private:
  struct Item {
    Hex hex;
    int face;
    bool path;
  };
  std::vector<Item> items_;
  // Scratch of one test.
  std::vector<int> sigma_, inverse_, trail_;
  std::vector<char> seen_;
  int match(const Item& it, const ShellState& state);
  void undo_to(std::size_t mark);
  bool extend(int v, int w);
};

/// Algorithm 7: whether `rest` can be inserted by flips, one at a time in
/// some order, into the state (at most `budget` failed orders tried).
bool try_reverse_shell(ShellState& state, std::vector<Hex>& rest, int budget);

}  // namespace hexcp::shell
