// hexcp — construct: the diagonals.
#include "construct/diagonals.hpp"

#include "mesh/vec3.hpp"

namespace hexcp::construct {

std::vector<int> choose_diagonals(const QuadMesh& m) {
  std::vector<int> d(m.num_quads());
  const auto& p = m.points();
  for (int q = 0; q < m.num_quads(); ++q) {
    const Quad& v = m.quads()[q];
    d[q] = dist2(p[v[1]], p[v[3]]) < dist2(p[v[0]], p[v[2]]) ? 1 : 0;
  }
  return d;
}

}  // namespace hexcp::construct
