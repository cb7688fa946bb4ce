// hexcp — search: where solutions go.
//
// Every engine hands each mesh it returns (a solved HexSpace: search/engines
// of driver.cpp and decomposed.cpp) to a SolutionSink, which counts and
// writes it. found() may be called from several threads of a search at once:
// implementations must be thread-safe. Counts are 64-bit.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/types.hpp"

namespace hexcp {

class HexSpace;

class SolutionSink {
 public:
  virtual ~SolutionSink() = default;
  /// A mesh: its hexahedra in construction order, over labels
  /// 0..nb+interior-1 (boundary first, interior in order of appearance).
  virtual void found(const std::vector<Hex>& hexes, int interior) = 0;
  /// The mesh of a solved space.
  void found(const HexSpace& solution);
};

}  // namespace hexcp
