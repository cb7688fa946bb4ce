// hexcp — propagators: Manifold, no pinched vertex or edge.
//
// Rule (the thesis's meshes are of domains in R^3): in a mesh of
// a domain in R^3 the hexahedra around a vertex form one ball — their link,
// a triangle per hexahedron (its corner), an edge per face at the vertex, is
// one sphere, or one disc at a boundary vertex — and the hexahedra around an
// edge form one cycle through the faces at the edge (one path from boundary
// quad to boundary quad at a boundary edge). Two groups of hexahedra that
// meet only at a vertex or along an edge (a pinch) make no mesh of such a
// domain, although they pass every other rule (the oracle counts 192 of the
// 196 meshes of block_3x1x1 within 9 hexahedra and 6 interior vertices as
// pinched).
//
// When can the partial mesh tell? A vertex (an edge) with no open quad
// around it is closed: every quad at it lies in two hexahedra, or in one if
// it is a boundary quad, so its link is a closed surface (a surface whose
// boundary is the boundary quads' edges); a new hexahedron at it would add
// three faces at the vertex (two at the edge) none of which can be an
// existing quad (it would be in three hexahedra), hence a new component of
// the link, a pinch. So a closed vertex is no vertex of a new hexahedron,
// and a closed edge is no edge of one. (If the closed link already has two
// components the partial mesh is pinched anyway.) v0..v3 lie on the front
// quad, so they are open; a free vertex loses the closed labels, and the
// free end of an edge whose other end a is fixed loses a's partners along
// closed edges: E(a) minus the neighbours of a in open quads. These are
// pruned when the hexahedron is created (glued), and as its free vertices
// are fixed.
//
// Closing. When the complete hexahedron closes the last open quads around
// one of its vertices (edges), that vertex's link (edge's fan) is final:
// check_complete fails if it is not one sphere (one disc at a boundary
// vertex, Euler characteristic 2 or 1, one group through the faces at the
// vertex) or the fan is not one group (mesh/links.hpp). Every vertex and
// edge of a complete mesh closes once, when its last open quad closes, and
// that quad is a face of the closing hexahedron, so a complete mesh found
// has no pinch: the rule keeps exactly the unpinched meshes.
//
// Sound for every domain in R^3 (every boundary given with coordinates
// bounds one). `--no-manifold` switches it off.
//
// State: the positions handled (a byte). Wakes on assignments. Cost: a walk
// of the open quads around each newly fixed vertex, and one domain update
// per edge neighbour; at completion a walk of the open quads at each
// vertex, and for each vertex or edge that closes a pass over the
// hexahedra.
#pragma once

#include "propagators/hex_rule.hpp"

namespace hexcp::prop {

class Manifold : public HexRule {
 protected:
  unsigned done_ = glued_mask;
  using HexRule::HexRule;
  Manifold(Gecode::Space& home, Manifold& p) : HexRule(home, p), done_(p.done_) {}
  Gecode::ExecStatus filter(Gecode::Space& home) override;
  Gecode::ExecStatus check_complete(Gecode::Space& home) override;

 public:
  /// The labels of the partial mesh with no open quad around them.
  static void closed_labels(const PartialMesh& m, bits::Word* out);
  /// The partners b of a along closed edges: E(a) minus a's neighbours in
  /// open quads.
  static void closed_edges(const PartialMesh& m, int a, bits::Word* out);
  /// v4..v7 lose the closed labels, and v(i+4) the closed-edge partners of
  /// v(i): ORed into `forb`.
  static void glued(const PartialMesh& m, const Glued& g, GluedRows forb);
  /// Whether folding the complete hexahedron h into m closes a vertex or
  /// an edge whose link or fan is pinched.
  static bool closes_pinch(const PartialMesh& m, const Hex& h);
  static Gecode::ExecStatus post(Gecode::Home home, const HexVars& x, const MeshStateView& s, int hex);
  Gecode::Propagator* copy(Gecode::Space& home) override;
};

}  // namespace hexcp::prop
