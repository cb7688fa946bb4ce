// hexcp — shelling: chords of a quad surface.
#include "shelling/chords.hpp"

#include <numeric>
#include <vector>

namespace hexcp::shell {

ChordCount count_chords(const sym::QuadGraph& g) {
  // Union-find over half-edges: a half-edge with its twin (one edge), and
  // with the opposite half-edge of its quad (the chord goes across).
  thread_local std::vector<int> parent;
  const int nh = g.num_half_edges();
  parent.resize(nh);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto unite = [&](int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[a] = b;
  };
  for (int h = 0; h < nh; ++h) unite(h, g.twin(h));
  for (int q = 0; q < g.num_quads(); ++q) {
    unite(4 * q, 4 * q + 2);
    unite(4 * q + 1, 4 * q + 3);
  }
  ChordCount c;
  for (int h = 0; h < nh; ++h) c.chords += find(h) == h;
  for (int q = 0; q < g.num_quads(); ++q) c.self_crossings += find(4 * q) == find(4 * q + 1);
  return c;
}

}  // namespace hexcp::shell
