// hexcp — branchers: FrontBrancher, the advancing-front brancher (thesis,
// 4.1.1 Algorithm 1 and 4.1.2, "Advancing-front construction").
//
// Hexahedra are built one at a time, and only the one under construction is
// variables. Its fold propagator (branchers/fold_hex.hpp) folds it into the
// space's partial-mesh state (state/mesh_state.hpp) once it is complete, after
// every rule on it; so when the brancher is asked, the state is up to date:
//  - a hexahedron under construction with free vertices: it branches on one
//    (the VertexOrder picks which), one alternative per candidate label, in
//    the ValueOrder's order; with built-in precedence the candidates are the
//    labels already used and only the next fresh one
//    (propagators/interior_precedence.hpp);
//  - none, or a complete one, and an empty front: the space is solved (a
//    mesh; status() is false and the engine returns it);
//  - otherwise it glues a new hexahedron to a front quad chosen by a
//    FrontHeuristic (a one-alternative choice): its commit has the model
//    create the 8 variables v0..v7 and post its rules on them (HexRules),
//    with v0..v3 fixed to the quad so that face (v0, v3, v2, v1) is the quad
//    with the orientation the front wants, and posts its fold.
//
// choice() describes and changes nothing; commit() changes the space. The
// brancher only branches: every pruning, the hexahedron limit and the front
// bound included, is a rule (propagators/). Its choices hold what their
// commit needs, so that commit depends on the choice alone, as recomputation
// and the decomposed searches require: a glue choice also carries the
// hexahedron it follows, which its commit folds in if the space has not (a
// replayed path commits without propagating in between; see
// MeshStateHandle::ensure_folded).
//
// With `--symmetry boundary` it also keeps, for SiblingDominance, the list of
// the explored siblings of its path (a commit of alternative a > 0 of a
// vertex choice adds alternatives 0..a-1), and when a hexahedron is complete
// it asks whether the node is dominated: then its one choice fails. The test
// is SiblingDominance's (symmetry/); only the brancher sees which
// alternatives were explored, so it carries the list. With built-in
// precedence, a free vertex whose domain holds no label it may offer (fresh
// labels beyond the next one only) has no alternative: its one choice fails.
//
// State: the handle of the partial-mesh state, the 8 views of the
// hexahedron under construction and its index, and (with dominance) one
// shared pointer to the list of explored siblings; all else is the state's.
#pragma once

#include <gecode/int.hh>

#include "branchers/front_heuristic.hpp"
#include "branchers/vertex_order.hpp"
#include "propagators/hex_rule.hpp"
#include "symmetry/sibling_dominance.hpp"

namespace hexcp::branch {

/// How the model starts each new hexahedron (model/hex_space.cpp).
class HexRules : public prop::GluedRules {
 public:
  /// Creates the 8 variables of hexahedron k, v0..v3 fixed to g, v4..v7
  /// over the labels a new hexahedron may take that the rules allow given
  /// g, and posts the rules on them (the space may then be failed).
  virtual prop::HexVars start(Gecode::Space& home, const prop::MeshStateHandle& s, int k,
                              const prop::Glued& g) const = 0;
};

struct FrontBrancherOptions {
  const FrontHeuristic* heuristic = nullptr;  ///< default: the first registered
  bool builtin_precedence = true;  ///< offer only the next fresh interior label
  const VertexOrder* vertex_order = nullptr;  ///< default: the first registered
  const ValueOrder* value_order = nullptr;    ///< default: the first registered
  const HexRules* rules = nullptr; ///< posted on every hexahedron (required; outlives the search)
  int slots = 0;                   ///< the most hexahedra (Problem::slots())
  /// If set, the brancher records the explored siblings of its path and
  /// fails a node that holds the image of one (symmetry/sibling_dominance.hpp)
  /// each time a hexahedron is complete. Outlives the search.
  const sym::SiblingDominance* dominance = nullptr;
};

/// Posts the front brancher on the space's partial-mesh state.
void front_brancher(Gecode::Home home, const prop::MeshStateHandle& s, const FrontBrancherOptions& opt);

}  // namespace hexcp::branch
