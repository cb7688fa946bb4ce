// hexcp — model: the Gecode space that enumerates the combinatorial
// hexahedral meshes of a boundary (thesis, Chapter 4.1).
//
// Variables: 8 vertex labels per hexahedron slot, in VTK order; labels
// 0..nb-1 are the boundary's vertices, nb..n-1 interior ones. Slots are
// filled in order by the front brancher; a solution uses the first k of
// them. The Problem (boundary, limits, tables) is shared read-only by every
// space. Which rules are posted is chosen by ModelOptions; the rules' state
// lives in the propagators and the brancher, not here.
#pragma once

#include <string>
#include <vector>

#include <gecode/int.hh>

#include "branchers/front_brancher.hpp"
#include "mesh/problem.hpp"

namespace hexcp {

/// A rule's switch: on, off, or decided from the boundary (see docs/model.md).
enum class Switch { Auto, On, Off };

struct ModelOptions {
  /// Front heuristic by name (branchers/front_heuristic.hpp); "" = default.
  std::string front;
  /// Vertex and value orders by name (branchers/vertex_order.hpp); "" = default.
  std::string vertex_order;
  std::string value_order;
  /// Fail when the slots left cannot close the front (6 quads each).
  bool front_bound = true;
  /// Fail when a front quad has a free vertex without candidates.
  bool front_lookahead = true;
  /// Symmetry breaking of interior labels: built into the brancher, or
  /// Gecode's precede() over the slot variables (counts must agree).
  bool builtin_precedence = true;
  bool gecode_precede = false;
  /// Vertex distinctness within a hexahedron with Gecode's distinct()
  /// (IPL_VAL, one per slot) instead of DistinctVertices: the same pruning,
  /// kept to measure the cost of Gecode's Region lock (--gecode-distinct).
  bool gecode_distinct = false;
  /// A user constraint (the worked example of docs/extending.md): vertex
  /// pairs (0-based labels) that must not be edges. Read by the propagator
  /// during the search: these options must outlive it.
  std::vector<std::pair<int, int>> forbidden_edges;
  /// Topological rules (propagators/bipartite.hpp, z2_homology.hpp): Auto
  /// posts them iff the boundary bounds balls (QuadMesh::bounds_balls()),
  /// where both are sound; On forces them (sound only under the conditions
  /// in their headers), Off drops them.
  Switch bipartite = Switch::Auto;
  Switch homology = Switch::Auto;
};

/// The rules actually posted for a problem and options (Auto resolved).
struct RuleSet {
  bool front_bound = true;
  bool front_lookahead = true;
  bool builtin_precedence = true;
  bool gecode_precede = false;
  bool bipartite = false;
  bool homology = false;
  bool forbidden_edges = false;
  std::string front, vertex_order, value_order;
  std::vector<std::string> names() const;  ///< for reports: every rule on
};

RuleSet resolve_rules(const Problem& pb, const ModelOptions& opt);

class HexSpace : public Gecode::Space {
 protected:
  const Problem* pb_;
  Gecode::IntVarArray x_;

 public:
  /// Posts the model. Throws InputError for an unknown front heuristic.
  HexSpace(const Problem& pb, const ModelOptions& opt, branch::SolutionSink& sink);
  HexSpace(HexSpace& s);
  Gecode::Space* copy() override;

  const Problem& problem() const { return *pb_; }
  const Gecode::IntVarArray& vars() const { return x_; }
  /// The completely assigned slots, as hexahedra.
  std::vector<Hex> complete_hexes() const;
};

}  // namespace hexcp
