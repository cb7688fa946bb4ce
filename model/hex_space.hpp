// hexcp — model: the Gecode space that enumerates the combinatorial
// hexahedral meshes of a boundary (thesis, Chapter 4.1).
//
// The space holds one partial-mesh state (state/mesh_state.hpp: the
// boundary and the hexahedra committed so far, with everything the rules
// read) and the front brancher (branchers/front_brancher.hpp). Only the
// hexahedron under construction is variables: 8 vertex labels in VTK order,
// created when the brancher glues it to the front, with the rules that
// ModelOptions selects posted on them (ModelRules below). Labels 0..nb-1 are
// the boundary's vertices, nb.. interior ones, within the label universe of
// the Problem. The Problem (boundary, limits, tables) is shared read-only by
// every space.
#pragma once

#include <string>
#include <vector>

#include <gecode/int.hh>

#include "branchers/front_brancher.hpp"
#include "mesh/problem.hpp"

namespace hexcp {

/// A rule's switch: on, off, or decided from the boundary (see docs/model.md).
enum class Switch { Auto, On, Off };

/// How interior labels are kept in order (propagators/interior_precedence.hpp).
enum class Precedence { Builtin, Propagator, Gecode, None };

/// Which symmetry of the boundary is broken: none (every mesh of a class is
/// found), or the boundary's automorphisms, by dominance against the
/// explored siblings of the path (Boundary: symmetry/sibling_dominance.hpp)
/// or by the earlier lex-leader rule on the boundary layer (LexLeader:
/// propagators/boundary_lex_leader.hpp; kept to compare). Either keeps at least
/// one mesh per class; the search's class filter keeps one.
enum class Symmetry { None, Boundary, LexLeader };

struct ModelOptions {
  /// Front heuristic by name (branchers/front_heuristic.hpp); "" = default.
  std::string front;
  /// Vertex and value orders by name (branchers/vertex_order.hpp); "" = default.
  std::string vertex_order;
  std::string value_order;
  /// Fail when the hexahedra left cannot close the front (6 quads each);
  /// off: only the limit H (propagators/front_bound.hpp).
  bool front_bound = true;
  /// Fail when the hexahedra left cannot cover the front's vertices (each
  /// front vertex needs ceil(d / c) more; propagators/front_vertex_bound.hpp).
  bool front_vertex_bound = true;
  /// Fail when a front quad has a free vertex without candidates.
  bool front_lookahead = true;
  /// No pinched vertex or edge (propagators/manifold.hpp); off: meshes of
  /// pseudo-manifolds too (--no-manifold).
  bool manifold = true;
  /// Off unless asked for (hexcp bound and the examples ask); switched off
  /// with forbidden edges (not invariant) and without value precedence.
  Symmetry symmetry = Symmetry::None;
  /// With Symmetry::Boundary: test only the images through the newest
  /// hexahedron (exact when every parent was tested); off: every image
  /// (--full-dominance-test; symmetry/sibling_dominance.hpp).
  bool dominance_through_newest = true;
  Precedence precedence = Precedence::Builtin;
  /// Vertex distinctness within a hexahedron with Gecode's distinct()
  /// (IPL_VAL) instead of DistinctVertices: the same pruning, kept to
  /// measure the cost of Gecode's Region lock (--gecode-distinct).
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
  /// The label universe nb + min(V, 4 (H - 1)) (Problem::label_bound_proof);
  /// off: nb + V, to measure it (--no-label-bound). Read by whoever builds
  /// the Problem (Problem's tight_labels).
  bool label_bound = true;
};

/// The rules actually posted for a problem and options (Auto resolved).
struct RuleSet {
  bool front_bound = true;
  bool front_vertex_bound = true;
  bool front_lookahead = true;
  bool manifold = true;
  Precedence precedence = Precedence::Builtin;
  bool gecode_distinct = false;
  bool bipartite = false;
  bool homology = false;
  bool forbidden_edges = false;
  bool boundary_symmetry = false;  ///< BoundaryLexLeader posted (the group may still be trivial)
  bool sibling_dominance = false;  ///< SiblingDominance in the brancher
  bool dominance_through_newest = true;  ///< its test restricted to the newest hexahedron
  /// Whether the boundary's symmetry is broken (by either method).
  bool breaks_symmetry() const { return boundary_symmetry || sibling_dominance; }
  /// "boundary" (dominance), "lex-leader" or "none".
  const char* symmetry_name() const;
  bool label_bound = true;
  std::string front, vertex_order, value_order;
  std::vector<std::string> names() const;  ///< for reports: every rule on
};

/// Throws InputError for an unknown heuristic or order.
RuleSet resolve_rules(const Problem& pb, const ModelOptions& opt);

class HexSpace : public Gecode::Space {
 protected:
  const Problem* pb_;
  prop::MeshStateHandle state_;
  Gecode::SharedHandle rules_;  ///< keeps the rules posted on each hexahedron alive
  const branch::HexRules* book_ = nullptr;  ///< those rules

 public:
  /// Posts the model. Throws InputError for an unknown front heuristic.
  HexSpace(const Problem& pb, const ModelOptions& opt, branch::SolutionSink& sink);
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
