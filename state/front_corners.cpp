// hexcp — mesh core: the hexahedra a front's labels still need.
#include "state/front_corners.hpp"

#include <bit>

namespace hexcp {

namespace {

constexpr int max_examined = 16;  ///< more quads around a label: c(a) = 3 unexamined

/// The two neighbours of a in one open quad around it.
struct Sides {
  int u, w;
};

/// Whether two quads around a may be faces of one hexahedron at a: exactly
/// one common neighbour of a.
bool may_share(const Sides& p, const Sides& q) {
  const int common = (p.u == q.u) + (p.u == q.w) + (p.w == q.u) + (p.w == q.w);
  return common == 1;
}

/// The largest clique (at most 3) of "may_share" among s[0..d-1], d <= 16:
/// the pairs as bit masks, then a triangle is a sharing pair (i, j) with a
/// common sharing partner.
int largest_clique(const Sides* s, int d) {
  unsigned adj[max_examined] = {};
  bool pair = false;
  for (int i = 0; i < d; ++i)
    for (int j = i + 1; j < d; ++j)
      if (may_share(s[i], s[j])) {
        adj[i] |= 1u << j;
        adj[j] |= 1u << i;
        pair = true;
      }
  if (!pair) return 1;
  for (int i = 0; i < d; ++i)
    for (unsigned m = adj[i] & ~((2u << i) - 1); m; m &= m - 1)
      if (adj[i] & adj[std::countr_zero(m)]) return 3;
  return 2;
}

}  // namespace

int corner_need(const Front& front, int a) {
  if (!front.touches(a)) return 0;
  Sides s[max_examined];
  int d = 0;
  front.for_each_around(a, [&](int r, int i) {
    if (d < max_examined) s[d] = {front[r].v[(i + 1) & 3], front[r].v[(i + 3) & 3]};
    ++d;
  });
  const int c = d > max_examined ? 3 : largest_clique(s, d);
  return (d + c - 1) / c;
}

}  // namespace hexcp
