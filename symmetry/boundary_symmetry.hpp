// hexcp — symmetry: BoundarySymmetry, the data and the test of the rule that
// breaks the boundary's symmetry in the exhaustive search (BoundaryLexLeader,
// propagators/boundary_lex_leader.hpp; the thesis breaks it only in its
// shelling search, 5.1.4).
//
// The boundary layer of a mesh M: for each boundary quad q, with corners
// c0..c3 as the boundary lists them, U_M(q) = the 4 vertices of q's
// hexahedron joined by an edge to c0..c3 (its face opposite q). Reading the
// boundary quads in a fixed order q_0, q_1, ... gives a sequence S(M) of
// labels, boundary labels as they are and interior ones renamed nb, nb+1,
// ... in order of first appearance (so S does not depend on the interior
// labels). An automorphism g of the boundary maps M onto a mesh g(M) with
// U_g(M)(q_i) = g(U_M(q_j)) where g(q_j) = q_i, corner by corner.
// The rule: S(M) <=lex S(g(M)) for every g of the group.
//
// Why it never prunes the last representative of a class. The class of M is
// {g(M)} up to interior renaming. The order of the quads is fixed for the
// whole tree: q_0 is the quad the search glues its first hexahedron to (the
// same at every node: the root's choice), then breadth first over the
// boundary's edges. Let M* be a mesh of the class with the smallest S (a
// total preorder on a finite set): every g(M*) is in the class, so
// S(M*) <= S(g(M*)) for all g, and M* passes. The search finds M* (it finds
// every mesh up to interior renaming, and S is invariant under renaming).
// The check on a partial mesh compares the two sequences up to the first
// quad not covered on either side: a difference there is final (the
// hexahedra of that prefix and the renaming of its interior labels are
// fixed), so a partial mesh is pruned only if every completion fails. Ties
// (two meshes of a class with the same boundary layer) pass: the class
// filter of the search removes them by a canonical form of the whole mesh
// (search/classes.hpp).
//
// Sound for every domain and every rule of the model, all of them invariant
// under the boundary's automorphisms; not with --forbid-edge (not
// invariant: the model then switches it off). Plain C++, no Gecode.
//
// Cost: a completed hexahedron that covers a boundary quad is checked
// against each of the |G| - 1 elements, O(quads covered) each, after the
// covers are gathered from the hexahedra (6 per hexahedron, a table lookup
// each).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "mesh/quad_mesh.hpp"
#include "mesh/types.hpp"

namespace hexcp::sym {

class BoundarySymmetry {
 public:
  /// The automorphism group of `boundary` (vertices 0..nb-1).
  explicit BoundarySymmetry(const QuadMesh& boundary);
  /// The order of the group (the identity included).
  int order() const { return static_cast<int>(elements_.size()) + 1; }
  int nb() const { return nb_; }
  /// The boundary quad with diagonal (a, c) (either), or -1 (a, c < nb).
  int quad_at(int a, int c) const { return quad_at_[static_cast<std::size_t>(a) * nb_ + c]; }
  /// Whether the complete hexahedra `hexes` (hexes[0] the first glued, its
  /// face v0..v3 on a boundary quad) keep S(M) <=lex S(g(M)) for every g,
  /// as far as their boundary layer goes.
  bool lex_leader(const std::vector<Hex>& hexes) const;
  /// Whether h has a face on a boundary quad.
  bool covers_boundary(const Hex& h) const;

 private:
  struct Element {
    std::vector<int> image;                  ///< of each boundary label
    std::vector<int> pre;                    ///< pre[i] = j with g(q_j) = q_i
    std::vector<std::array<int, 4>> corner;  ///< corner[i][k]: the corner of q_pre[i] mapped to corner k of q_i
  };
  using Layer = std::vector<std::array<int, 4>>;  ///< U(q) per quad, -1: not covered
  Layer layer(const std::vector<Hex>& hexes) const;
  bool dominated(const Element& g, const Layer& u, const std::vector<int>& order, std::vector<int>& ren_id,
                 std::vector<int>& ren_g) const;
  int nb_;
  std::vector<Quad> quads_;
  std::vector<std::int16_t> quad_at_;
  std::vector<std::vector<int>> order_;  ///< order_[q]: the quads breadth first from q
  std::vector<Element> elements_;        ///< the group without the identity
};

}  // namespace hexcp::sym
