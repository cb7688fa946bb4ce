// hexcp — branchers: which front quad the next hexahedron is glued to.
//
// Any choice is complete: every quad of the front is covered by exactly one
// hexahedron of every completion, so gluing the next hexahedron to any one
// of them misses nothing. A heuristic must be a function of the partial
// mesh alone (the front, the relations, the labels used), so that every
// mesh is built in exactly one order. Adding one: a class here and one line
// in front_heuristics() (front_heuristic.cpp).
#pragma once

#include <string>
#include <vector>

#include "mesh/pair_relations.hpp"
#include "mesh/problem.hpp"
#include "mesh/quad_table.hpp"

namespace hexcp::branch {

/// What a heuristic may look at.
struct FrontState {
  const Problem& problem;
  const QuadTable& front;         ///< open quads are the front
  const PairRelations* relations; ///< null unless needs_relations()
  int next_fresh;                 ///< the label a new interior vertex would get
  /// If not null: for each quad, the fewest candidates of its free
  /// vertices (min of glue_candidates), -1 for closed quads.
  const int* min_candidates = nullptr;
};

class FrontHeuristic {
 public:
  virtual ~FrontHeuristic() = default;
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  /// True if select() reads FrontState::relations.
  virtual bool needs_relations() const { return false; }
  /// An open quad of s.front (there is at least one).
  virtual int select(const FrontState& s) const = 0;
};

/// Every registered heuristic, the default first.
const std::vector<const FrontHeuristic*>& front_heuristics();
/// The heuristic called `name`, or null.
const FrontHeuristic* find_front_heuristic(const std::string& name);

/// Number of candidates of each free vertex v4..v7 of a hexahedron glued to
/// open quad q (existing labels and one fresh one, minus those the pair
/// relations rule out), as used by "fewest".
std::array<int, 4> glue_candidates(const FrontState& s, int q);
/// The smallest of glue_candidates(s, q) (s.min_candidates[q] when given).
int fewest_candidates(const FrontState& s, int q);

}  // namespace hexcp::branch
