// hexcp — construct: the diagonals.
#include "construct/diagonals.hpp"

#include <algorithm>

namespace hexcp::construct {

namespace {

double dist2(const Vec3& a, const Vec3& b) {
  return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z);
}

}  // namespace

std::string shared_diagonal(const QuadMesh& m) { return repeated_diagonal(m); }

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
