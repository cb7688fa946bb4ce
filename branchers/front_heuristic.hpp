// hexcp — branchers: which front quad the next hexahedron is glued to.
//
// Any choice is complete: every quad of the front is covered by exactly one
// hexahedron of every completion, so gluing the next hexahedron to any one
// of them misses nothing. A heuristic must be a function of the partial mesh
// alone (the front, the relations, the labels used; state/partial_mesh.hpp),
// so that every mesh is built in exactly one order. Adding one: a class in
// front_heuristic.cpp and one line in front_heuristics().
#pragma once

#include <string>
#include <vector>

#include "state/glue_candidates.hpp"
#include "state/partial_mesh.hpp"

namespace hexcp::branch {

/// What a heuristic may look at.
struct FrontState {
  const PartialMesh& mesh;  ///< its front() records, oldest first (open or closed)
  /// If not null (needs_scores()): for each open front record, the
  /// candidate counts of the free vertices of a hexahedron glued to it
  /// (state/glue_candidates.hpp: the fewest, and their product).
  const GlueScore* scores = nullptr;
};

class FrontHeuristic {
 public:
  virtual ~FrontHeuristic() = default;
  virtual std::string name() const = 0;
  virtual std::string description() const = 0;
  /// True if select() reads FrontState::scores.
  virtual bool needs_scores() const { return false; }
  /// The index of an open record of s.mesh.front() (there is at least one).
  virtual int select(const FrontState& s) const = 0;
};

/// Every registered heuristic, the default first.
const std::vector<const FrontHeuristic*>& front_heuristics();
/// The heuristic called `name`, or null.
const FrontHeuristic* find_front_heuristic(const std::string& name);

}  // namespace hexcp::branch
