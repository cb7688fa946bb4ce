// hexcp — propagators: Bipartite.
//
// Rule (thesis, 4.1.2, "Using topological properties during the search":
// "meshes of a topological ball ... have a bipartite graph [Eppstein
// 1999]"): the vertex graph of the mesh has a 2-colouring, and within each
// hexahedron the colours follow the cube's, cube::colour (v0, v2, v5, v7
// against v1, v3, v4, v6). The boundary's 2-colouring fixes the colours of
// its vertices; with several boundary components, each component's
// colouring is only fixed up to a swap, until a hexahedron joins two of
// them. So the state is a set of colour classes: a class is a set of
// labels whose relative colours are known (one per boundary component at
// the start, one per unused interior label), with the labels of each
// colour as a row of bits. An interior vertex joins a class on its first
// use. As soon as a vertex of the hexahedron under construction is fixed,
// the labels of its class whose colour is not the one another position
// needs (relative to it, by cube::colour) are removed from that position's
// candidates, and two fixed vertices of one class with the wrong relative
// colour fail; when the hexahedron is complete its 8 vertices are folded
// in: their classes merge (with a swap if needed). Reads assigned vertices
// only (woken by PC_INT_VAL), so its result does not depend on the order
// of events.
//
// Soundness. Sound for balls (Eppstein) and unions of disjoint balls. More
// generally it is sound whenever the boundary is bipartite and every cycle
// of the mesh is Z2-homologous in the domain to a cycle of the boundary:
// the parity of a cycle's length is a Z2-homology invariant of the mesh
// (each quad has 4 edges), so then every cycle is even. This holds for
// handlebodies, and in fact for every compact domain embedded in R^3
// (H1(boundary; Z2) -> H1(domain; Z2) is onto there, by Lefschetz and
// Alexander duality), as long as the boundary is bipartite. With a
// non-bipartite boundary no mesh is bipartite, while meshes may exist
// (Erickson 2014 only requires the null-homologous cycles of the boundary
// to be even): the rule is then unsound, and posting it fails at once.
// Whatever the domain, it also rejects combinatorial meshes of other
// 3-manifolds with the same boundary, which is wanted. The model posts it
// by default only on boundaries of balls (QuadMesh::bounds_balls());
// elsewhere only on request (`hexcp info` says when it is sound).
//
// State (space memory, copied with the space): class and colour of each of
// the n labels, and two rows of ceil(n/64) words per class. Cost per
// propagation: up to 8 row unions per position and 7 domain updates;
// commit: O(n) per merged class (at most 7 merges per hexahedron).
#pragma once

#include "propagators/slot_propagator.hpp"

namespace hexcp::prop {

class Bipartite : public SlotPropagator {
 protected:
  int* cls_;          ///< class of each label (a label of the class)
  int* col_;          ///< colour of each label within its class
  bits::Word* side_;  ///< rows (2 * class + colour) of words() words: labels
  Bipartite(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb);
  Bipartite(Gecode::Space& home, Bipartite& p);
  Gecode::ExecStatus filter(Gecode::Space& home, Gecode::Int::IntView* v) override;
  Gecode::ExecStatus commit_hex(Gecode::Space& home, const Hex& h) override;
  bits::Word* side(int c, int colour) const {
    return side_ + (2 * static_cast<std::size_t>(c) + colour) * pb_->words();
  }

 public:
  /// Fails (ES_FAILED) if the boundary is not bipartite.
  static Gecode::ExecStatus post(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  std::size_t dispose(Gecode::Space& home) override;
  /// The colour class and colour of a label (for tests).
  int label_class(int v) const { return cls_[v]; }
  int label_colour(int v) const { return col_[v]; }
};

/// Posts Bipartite on the slot variables x (8 per slot); fails the space if
/// the boundary is not bipartite.
void bipartite(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb);

}  // namespace hexcp::prop
