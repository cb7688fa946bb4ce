// hexcp — branchers: FoldHex, the fold of a complete hexahedron into the
// space's partial-mesh state (thesis 4.1.1, Algorithm 1: "add the
// hexahedron to the mesh").
//
// The front brancher glues a hexahedron to a front quad and branches on its
// free vertices; when all 8 are fixed, the hexahedron becomes part of the
// partial mesh: its faces close or open front quads (state/partial_mesh.hpp).
// That change of the state is this propagator's, posted with the
// hexahedron's rules. It runs at Gecode's lowest priority (PropCost::record),
// after every rule on the hexahedron has reached its fixpoint and seen the
// complete hexahedron; so the brancher's status() and choice() only read a
// state that is up to date. It fails when the hexahedron contradicts the
// partial mesh (the rules rule that out; the fold checks it again).
//
// A replayed path (recomputation, a subproblem) commits the brancher's
// choices without propagating in between: the glue commit of hexahedron k + 1
// then folds hexahedron k itself, from the labels its choice carries. Both
// paths call MeshStateHandle::ensure_folded (state/mesh_state.hpp), which
// states the invariant; whichever comes first folds, the other finds it done.
//
// Sound for every domain (it prunes nothing). State: the 8 views, the
// state's handle, the hexahedron's index. Cost: one wake-up per free vertex
// fixed, and the fold (PartialMesh::add_hex) once.
#pragma once

#include <gecode/int.hh>

#include "propagators/hex_rule.hpp"
#include "state/mesh_state.hpp"

namespace hexcp::branch {

class FoldHex : public Gecode::Propagator {
 public:
  /// Posts the fold of hexahedron `hex`, whose 8 variables are x.
  static Gecode::ExecStatus post(Gecode::Home home, const prop::HexVars& x, const prop::MeshStateHandle& s,
                                 int hex);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  Gecode::ExecStatus propagate(Gecode::Space& home, const Gecode::ModEventDelta& med) override;
  Gecode::PropCost cost(const Gecode::Space& home, const Gecode::ModEventDelta& med) const override;
  void reschedule(Gecode::Space& home) override;
  std::size_t dispose(Gecode::Space& home) override;

 private:
  FoldHex(Gecode::Home home, const prop::HexVars& x, const prop::MeshStateHandle& s, int hex);
  FoldHex(Gecode::Space& home, FoldHex& p);
  Gecode::Int::IntView x_[8];
  prop::MeshStateHandle state_;
  int hex_;
};

}  // namespace hexcp::branch
