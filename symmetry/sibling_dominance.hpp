// hexcp — symmetry: SiblingDominance, the boundary's symmetry broken by
// dominance detection against the explored siblings of the search path
// (SBDD: the method the thesis uses for shellings, 5.1.4.2, here on the
// exhaustive model's tree).
//
// The tree. The front brancher glues each hexahedron v0..v3 on a front quad
// (a boundary quad or a face of an earlier hexahedron) and then branches on
// its free corners v4..v7 (v(i+4) is joined to v(i) by an edge), one
// alternative per label. An explored sibling on the path is a vertex choice
// of an ancestor A whose alternative c was taken before the one on the
// path: the node "A, corner pos = c" (ExploredSiblings). Its partial mesh:
// the complete hexahedra of A (the first `hex` of the current path, the same
// ones), and hexahedron `hex` with the corners A had fixed and corner pos = c.
//
// The rule. A node whose complete hexahedra contain the image of an
// explored sibling's partial mesh under some automorphism g of the boundary
// other than the identity, with interior labels renamed one-to-one onto
// interior labels, is pruned.
//
// Why it never prunes the last representative of a class. The subtree of a
// node holds every mesh that extends its partial mesh within the limits, up
// to the renaming of the interior labels it has not fixed: the model's rules
// are sound for every mesh, and the brancher tries every label that is not
// an interchangeable fresh one. (That needs the brancher's built-in
// precedence, whose candidates are the canonical labels, or no precedence;
// a precedence propagator fails siblings the brancher offered, and their
// subtrees then miss meshes: the model does not combine the two.) If node
// N holds the image of sibling S under g, every mesh M below N has g^-1(M)
// (renamed) in S's subtree, so M's class meets S's subtree, which the search
// explores in full (before N in a sequential search; in a parallel or
// decomposed one, by whichever worker holds it: the proof needs only that
// it is explored). Order the tree's nodes depth first: S comes before N (S
// is left of the path to N). The first node in that order that holds a mesh
// of a class C is not pruned, else an earlier sibling's subtree would hold a
// mesh of C, and that mesh is not pruned either (by induction on the order).
// So every class keeps a mesh. Every rule of the model and the limits
// (hexahedra, interior vertices) are invariant under g and renaming. Not
// sound with --forbid-edge (not invariant: the model then switches it off),
// nor together with BoundaryLexLeader (each keeps its own representative:
// `--symmetry boundary` is this rule, `--symmetry lex-leader` that one).
// Classes met twice are removed by the search's class filter
// (search/classes.hpp).
//
// The test (dominated): for each g, the images of the path's complete
// hexahedra 0, 1, ... are found one by one, as in the thesis's Algorithm 6:
// hexahedron j's glued quad has all its vertices mapped already (boundary
// labels by g, interior ones by the earlier images), so its image is the one
// hexahedron of the node on the image quad not taken yet, and that extends
// the renaming to v4..v7 (a contradiction ends g). Before hexahedron `hex`
// is matched, each sibling recorded at `hex` is tried: its fixed corners
// and corner pos = c against the hexahedron on the image of its glued quad.
// Each image is forced by the ones before, so for a given g the test is
// exact: it finds the image whenever the node holds one.
//
// Only images through the newest hexahedron. The brancher tests every node
// with a complete hexahedron more than its parent: the node P with the
// first n-1 hexahedra was tested, against the siblings recorded until then,
// and not pruned. So when node N (n hexahedra) holds the image of a sibling
// S, the image uses hexahedron n-1: for a sibling recorded at hexahedron
// n-1 the image has n hexahedra, all of N's; for an older one, an image
// inside the first n-1 would be one in P too (each image is forced, and
// the faces of the first n-1 hexahedra are the same in P and N), and P
// would have been pruned. Hence two cheap necessary conditions, tested
// first: g maps the boundary corners of an earlier hexahedron onto exactly
// the newest one's, or the fixed boundary corners of a sibling into them
// (NewestFilter; boundary labels are mapped by g, interior ones onto
// interior ones); and a sibling whose prefix images do not use the newest
// hexahedron must map onto it. Where a parent was not tested (a sub-
// problem replayed from its path) this can only prune less. In a
// sequential search the nodes pruned are exactly those the full test
// prunes (checked: the same node counts on every instance of the suite).
//
// State: the siblings are a list shared by the spaces of a path (each node
// a std::shared_ptr to its parent: a clone copies one pointer); the group is
// immutable and shared. Cost: per complete hexahedron, O(|G| (H + number of
// siblings on the path)) label tests for the filter, and for each g that
// passes it, table lookups. Plain C++, no Gecode.
#pragma once

#include <memory>
#include <vector>

#include "mesh/quad_mesh.hpp"
#include "mesh/types.hpp"

namespace hexcp::sym {

/// The alternatives explored before the one taken at one vertex choice of the
/// path; a list from the newest to the root.
struct ExploredSiblings {
  std::shared_ptr<const ExploredSiblings> parent;
  int hex = 0;             ///< the hexahedron branched on (the first `hex` are complete)
  int pos = 4;             ///< its corner branched on (4..7)
  Hex corners{};           ///< its labels at the choice, -1 where free
  std::vector<int> values; ///< the labels tried before
};
using SiblingPath = std::shared_ptr<const ExploredSiblings>;

class SiblingDominance {
 public:
  /// The automorphism group of `boundary` (vertices 0..nb-1).
  /// through_newest: test only the images through the newest hexahedron
  /// (off: every image; the same nodes in a sequential search).
  explicit SiblingDominance(const QuadMesh& boundary, bool through_newest = true);
  /// The order of the group (the identity included).
  int order() const { return static_cast<int>(images_.size()) + 1; }
  /// Whether the complete hexahedra `hexes` (in the order the search built
  /// them, each with v0..v3 on a boundary quad or a face of an earlier one)
  /// contain the image of an explored sibling on `path` (the newest first)
  /// under an automorphism other than the identity, through the newest
  /// hexahedron (the node without it is assumed tested; see above).
  /// Thread-safe.
  bool dominated(const std::vector<Hex>& hexes, const ExploredSiblings* path) const;

 private:
  int nb_;
  bool through_newest_;
  std::vector<std::vector<int>> images_;  ///< of each boundary label, per element but the identity
  std::vector<std::vector<int>> inverses_;  ///< the same elements' inverses
};

}  // namespace hexcp::sym
