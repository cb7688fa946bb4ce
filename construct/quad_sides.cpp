// hexcp — construct: quad sides.
#include "construct/quad_sides.hpp"

#include <algorithm>
#include <stdexcept>

namespace hexcp::construct {

QuadSides::QuadSides(const QuadMesh& m) {
  const auto& edges = m.edges();  // sorted (a < b)
  edge.assign(4 * static_cast<std::size_t>(m.num_quads()), -1);
  quads.assign(edges.size(), {-1, -1});
  for (int q = 0; q < m.num_quads(); ++q)
    for (int i = 0; i < 4; ++i) {
      const int a = m.quads()[q][i], b = m.quads()[q][(i + 1) & 3];
      const std::array<int, 2> key{std::min(a, b), std::max(a, b)};
      const auto it = std::lower_bound(edges.begin(), edges.end(), key);
      if (it == edges.end() || *it != key) throw std::logic_error("QuadSides: a side that is not an edge");
      const int e = static_cast<int>(it - edges.begin());
      edge[4 * q + i] = e;
      quads[e][quads[e][0] < 0 ? 0 : 1] = q;
    }
}

}  // namespace hexcp::construct
