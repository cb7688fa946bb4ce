// hexcp — branchers: FrontBrancher, the advancing-front brancher (thesis,
// 4.1.1 Algorithm 1 and 4.1.2, "Advancing-front construction").
//
// Hexahedra are built one slot at a time. When the slot under
// construction is empty, the brancher glues it to a quad of the front (a
// FrontHeuristic picks which): a one-alternative choice that fixes v0..v3
// to the quad, so that face (v0, v3, v2, v1) is the quad with the
// orientation the front wants. It then branches on the other four vertices,
// one at a time (smallest domain first), one alternative per candidate
// label; with built-in precedence the candidates are the labels already
// used and only the next fresh interior label. An empty front is a
// solution: it is handed to the SolutionSink and the node fails, so that
// parallel workers never pause on a solution (see docs/model.md). A front
// left with all slots used is a failure; with the front bound, so is a
// front of more than 6 quads per slot left (each hexahedron removes at most
// 6 quads from the front: sound for every domain). With the front look-ahead,
// so is a front quad that no hexahedron can be glued to: one of its four free
// vertices has no candidate left among the labels used and the next fresh
// one, by the pair relations (sound for every domain: the relations only
// grow, and a label created later has no relation now, so the fresh label
// stands for it).
//
// State (copied with the space): the front (a QuadTable), the relations
// when the heuristic reads them, the completed hexahedra and the next
// fresh label. status() folds the slots completed by propagation into it;
// commit() depends only on the choice, as recomputation requires.
#pragma once

#include <gecode/int.hh>

#include "branchers/front_heuristic.hpp"
#include "branchers/solution_sink.hpp"
#include "branchers/vertex_order.hpp"
#include "mesh/problem.hpp"

namespace hexcp::branch {


struct FrontBrancherOptions {
  const FrontHeuristic* heuristic = nullptr;  ///< default: the first registered
  bool builtin_precedence = true;  ///< offer only the next fresh interior label
  bool front_bound = true;         ///< fail when 6 * (slots left) < front size
  /// Fail when some front quad has a free vertex without candidates.
  bool front_lookahead = true;
  const VertexOrder* vertex_order = nullptr;  ///< default: the first registered
  const ValueOrder* value_order = nullptr;    ///< default: the first registered
  SolutionSink* sink = nullptr;    ///< receives every solution (required)
};

/// Posts the front brancher on the slot variables x (8 per slot).
void front_brancher(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb,
                    const FrontBrancherOptions& opt);

}  // namespace hexcp::branch
