// hexcp — model: the Gecode space that enumerates the combinatorial
// hexahedral meshes of a boundary (thesis, Chapter 4.1).
//
// The space holds one partial-mesh state (state/mesh_state.hpp: the
// boundary and the hexahedra committed so far, with everything the rules
// read) and the front brancher (branchers/front_brancher.hpp). Only the
// hexahedron under construction is variables: 8 vertex labels in VTK order,
// created when the brancher glues it to the front, with the rules that are
// on (model/rules.hpp: the registry, and ModelOptions' switches) posted on
// them. Labels 0..nb-1 are
// the boundary's vertices, nb.. interior ones, within the label universe of
// the Problem. The Problem (boundary, limits, tables) is shared read-only by
// every space.
#pragma once

#include <gecode/int.hh>

#include "branchers/front_brancher.hpp"
#include "mesh/problem.hpp"
#include "model/rules.hpp"

namespace hexcp {

class HexSpace : public Gecode::Space {
 protected:
  const Problem* pb_;
  prop::MeshStateHandle state_;
  Gecode::SharedHandle rules_;  ///< keeps the rules posted on each hexahedron alive
  const branch::HexRules* book_ = nullptr;  ///< those rules

 public:
  /// Posts the model. Throws InputError for an unknown front heuristic.
  HexSpace(const Problem& pb, const ModelOptions& opt);
  HexSpace(HexSpace& s);
  Gecode::Space* copy() override;

  const Problem& problem() const { return *pb_; }
  /// The partial mesh: the hexahedra committed so far, the front, ...
  const PartialMesh& mesh() const { return state_.mesh(); }

  /// For tests and tools that build a partial mesh by hand, as the front
  /// brancher would (a space used so is not searched afterwards): glues a
  /// new hexahedron to the open front quad g (v0..v3 = g, so that face
  /// (v0, v3, v2, v1) is its wanted cycle) with the model's rules posted on
  /// it, and returns its 8 variables (the space may be failed). Throws
  /// std::logic_error if g is no open quad's wanted cycle.
  Gecode::IntVarArgs glue(const prop::Glued& g);
  /// Folds the hexahedron glued last, once complete, into the partial mesh;
  /// false (the space is then failed) if it contradicts it.
  bool fold(const Hex& h);
};

}  // namespace hexcp
