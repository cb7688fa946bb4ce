// hexcp — propagators: Bipartite.
//
// Rule (thesis, 4.1.2, "Using topological properties during the search":
// "meshes of a topological ball ... have a bipartite graph [Eppstein
// 1999]"): the vertex graph of the mesh has a 2-colouring, and within each
// hexahedron the colours follow the cube's, cube::colour (v0, v2, v5, v7
// against v1, v3, v4, v6). The colour classes of the partial mesh
// (state/colour_classes.hpp: one per boundary component at the start, merged
// by hexahedra) fix the relative colours of the labels used so far. As soon
// as a vertex of the hexahedron under construction is fixed to a label of
// class c, every other position loses the labels of c whose colour is not
// the one that position needs relative to it, and two fixed vertices of one
// class with the wrong relative colour fail. Unused (fresh) labels have no
// class yet and fit any position; the brancher folds the complete
// hexahedron into the classes.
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
// to be even): the rule is then unsound, and the model fails at once.
// Whatever the domain, it also rejects combinatorial meshes of other
// 3-manifolds with the same boundary, which is wanted. The model posts it
// by default only on boundaries of balls (QuadMesh::bounds_balls());
// elsewhere only on request (`hexcp info` says when it is sound).
//
// Not posted when one class holds every used label (a connected boundary):
// the free vertices' initial domains (glued()) already say all.
//
// State: the classes are the space's partial-mesh state; the rule keeps the
// classes it has applied (up to 8; a hexahedron meets at most 8). Wakes on
// assignments. Cost per newly met class: one row union and one domain update
// per free vertex.
#pragma once

#include "propagators/hex_rule.hpp"

namespace hexcp::prop {

class Bipartite : public HexRule {
 protected:
  int applied_ = 0;       ///< classes applied so far
  int cls_[8], off_[8];   ///< each with the colour position 0 has in it
  Bipartite(Gecode::Home home, const HexVars& x, const MeshStateView& s, int hex);
  Bipartite(Gecode::Space& home, Bipartite& p);
  Gecode::ExecStatus filter(Gecode::Space& home) override;
  /// The classes met by the fixed vertices; false on a colour conflict.
  bool classes(int* cls, int* off, int* k) const;

 public:
  /// v4..v7 cannot take the labels of v0's class with the wrong colour
  /// (v0..v3 = g lie on a front quad: one class), ORed into `forb`.
  static void glued(const PartialMesh& m, const Glued& g, GluedRows forb);
  static Gecode::ExecStatus post(Gecode::Home home, const HexVars& x, const MeshStateView& s, int hex);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  /// Sound for balls, and for any domain whose boundary is bipartite (see
  /// above); unsound where the boundary is not bipartite.
  static Soundness soundness(const QuadMesh& boundary);
};

}  // namespace hexcp::prop
