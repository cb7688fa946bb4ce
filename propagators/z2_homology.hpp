// hexcp — propagators: Z2Homology.
//
// Rule (thesis, 4.1.2, "Using topological properties during the search",
// the homology groups over Z2): every 2-cycle over Z2 of the quad complex of
// the partial mesh — the boundary's quads and the quads of the committed
// hexahedra, each quad once — contains an even number of quads. Every set of
// hexahedra is bounded by an even number of quads (6 per hexahedron, shared
// ones counted twice), and in a mesh of a ball every 2-cycle bounds a set of
// hexahedra; quads are never removed, so a 2-cycle with an odd number of
// quads can never be completed into a mesh.
//
// The 2-cycle basis is part of the space's partial-mesh state
// (state/z2_cycles.hpp); the brancher adds the new quads of each complete
// hexahedron to it. This rule checks earlier: whenever a face of the
// hexahedron under construction has its 4 vertices fixed and is a new quad
// (its diagonal is no open quad's), the fixed new faces of the hexahedron
// are reduced together, tentatively (nothing is committed), and an odd
// 2-cycle among them fails (sound: those faces will be quads of every
// completion). It never prunes a domain.
//
// Soundness: needs H2(domain; Z2) = 0, so that every 2-cycle bounds: balls,
// handlebodies, and in fact every domain embedded in R^3 none of whose
// boundary components encloses another (Alexander duality). Unsound for
// nested boundaries: in a hollow ball the outer sphere is a 2-cycle that
// bounds no hexahedra (only outer and inner sphere together do), so
// components with odd numbers of quads would be rejected although the shell
// may be meshable. The model posts it by default only on boundaries of balls
// (QuadMesh::bounds_balls()); elsewhere only on request.
//
// State: the faces checked so far (6 bits). Wakes on assignments. Cost: one
// tentative reduction of at most 6 quads against the basis (r rows of
// words_for(edges) words) each time the set of fixed new faces grows.
#pragma once

#include "propagators/hex_rule.hpp"

namespace hexcp::prop {

class Z2Homology : public HexRule {
 protected:
  unsigned checked_ = 0;  ///< the fixed new faces checked so far
  using HexRule::HexRule;
  Z2Homology(Gecode::Space& home, Z2Homology& p);
  Gecode::ExecStatus filter(Gecode::Space& home) override;

 public:
  static Gecode::ExecStatus post(Gecode::Home home, const HexVars& x, const MeshStateView& s, int hex);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  /// Sound when H2(domain; Z2) = 0: for balls, and where no component of
  /// the boundary encloses another; unsound where one does.
  static Soundness soundness(const QuadMesh& boundary);
  Gecode::PropCost cost(const Gecode::Space& home, const Gecode::ModEventDelta& med) const override;
};

}  // namespace hexcp::prop
