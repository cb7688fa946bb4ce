// hexcp — propagators: BoundaryLexLeader, the boundary's symmetry broken on
// the hexahedra that cover boundary quads (thesis 4.1.2 and 5.1.4).
//
// Rule: the boundary layer of the mesh is lexicographically no larger than
// its image under any automorphism of the boundary, read quad by quad from
// the quad of the first hexahedron (symmetry/boundary_symmetry.hpp, where
// the proof that the smallest mesh of every class passes is).
//
// Sound for every domain and rule of the model (each is invariant under the
// boundary's automorphisms), not with forbidden edges (the model does not
// post it then). Posted with `--symmetry lex-leader` only: the default method
// is SiblingDominance (symmetry/sibling_dominance.hpp), which prunes more.
//
// State: a pointer to the immutable BoundarySymmetry, shared by all spaces.
// Wakes on assignments; does nothing until the hexahedron is complete.
// Cost: at completion, if the hexahedron covers a boundary quad, the
// boundary layer is gathered from all hexahedra (6 table lookups each) and
// compared with its |G| - 1 images.
#pragma once

#include "propagators/hex_rule.hpp"
#include "symmetry/boundary_symmetry.hpp"

namespace hexcp::prop {

class BoundaryLexLeader : public prop::HexRule {
 protected:
  const sym::BoundarySymmetry* sym_;
  BoundaryLexLeader(Gecode::Home home, const prop::HexVars& x, const prop::MeshStateView& s, int hex,
                    const sym::BoundarySymmetry* sym)
      : HexRule(home, x, s, hex), sym_(sym) {}
  BoundaryLexLeader(Gecode::Space& home, BoundaryLexLeader& p) : HexRule(home, p), sym_(p.sym_) {}
  Gecode::ExecStatus filter(Gecode::Space&) override { return Gecode::ES_FIX; }
  Gecode::ExecStatus check_complete(Gecode::Space& home) override;

 public:
  static Gecode::ExecStatus post(Gecode::Home home, const prop::HexVars& x, const prop::MeshStateView& s, int hex,
                                 const sym::BoundarySymmetry* sym);
  Gecode::Propagator* copy(Gecode::Space& home) override;
};

}  // namespace hexcp::prop
