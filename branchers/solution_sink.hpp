// hexcp — branchers: where solutions go.
//
// The front brancher hands every mesh it completes to a SolutionSink from
// inside the search and fails the node, so solutions are counted and
// written while all workers keep searching. found() is called concurrently
// by the workers of a parallel search: implementations must be
// thread-safe. Counts are 64-bit.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/types.hpp"

namespace hexcp::branch {

class SolutionSink {
 public:
  virtual ~SolutionSink() = default;
  /// A mesh: its hexahedra in construction order, over labels
  /// 0..nb+interior-1 (boundary first, interior in order of appearance).
  virtual void found(const std::vector<Hex>& hexes, int interior) = 0;
};

}  // namespace hexcp::branch
