// hexcp — construct: the edges of a quad surface seen from its quads: the
// edge index of each quad side and the two quads of each edge. O(Q) build.
#pragma once

#include <array>
#include <vector>

#include "mesh/quad_mesh.hpp"

namespace hexcp::construct {

struct QuadSides {
  /// edge[4q + i]: the index (in QuadMesh::edges()) of side i of quad q,
  /// from corner i to corner i + 1.
  std::vector<int> edge;
  /// quads[e]: the two quads on edge e (the first has the smaller index).
  std::vector<std::array<int, 2>> quads;
  explicit QuadSides(const QuadMesh& m);
};

}  // namespace hexcp::construct
