// hexcp — construct: the diagonals.
#include "construct/diagonals.hpp"

#include <algorithm>
#include <cstdint>
#include <unordered_set>

namespace hexcp::construct {

namespace {

double dist2(const Vec3& a, const Vec3& b) {
  return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z);
}

}  // namespace

std::string shared_diagonal(const QuadMesh& m) {
  std::unordered_set<std::uint64_t> seen;
  for (int q = 0; q < m.num_quads(); ++q)
    for (int d = 0; d < 2; ++d) {
      const int a = m.quads()[q][d], c = m.quads()[q][d + 2];
      const std::uint64_t key = static_cast<std::uint64_t>(std::min(a, c)) << 32 | static_cast<std::uint32_t>(std::max(a, c));
      if (!seen.insert(key).second)
        return "the diagonal (" + std::to_string(a + 1) + ", " + std::to_string(c + 1) + ") of quad " +
               std::to_string(q + 1) +
               " is the diagonal of another quad: two hexahedra would meet in two opposite vertices of a face";
    }
  return "";
}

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
