// hexcp — construct: the odd walls (a T-join).
#include "construct/t_join.hpp"

#include <stdexcept>

namespace hexcp::construct {

namespace {

struct Dual {
  const QuadSides& s;
  int other(int q, int i) const {
    const auto& two = s.quads[s.edge[4 * q + i]];
    return two[0] == q ? two[1] : two[0];
  }
};

std::vector<int> bfs_order(const Dual& d, int nq, std::vector<int>* parent_side) {
  std::vector<int> order{0};
  parent_side->assign(nq, -2);
  (*parent_side)[0] = -1;
  for (std::size_t at = 0; at < order.size(); ++at)
    for (int i = 0; i < 4; ++i) {
      const int r = d.other(order[at], i);
      if ((*parent_side)[r] != -2) continue;
      for (int k = 0; k < 4; ++k)
        if (d.other(r, k) == order[at]) (*parent_side)[r] = k;
      order.push_back(r);
    }
  return order;
}

/// Toggles the edges of a shortest path from u to the nearest quad with
/// need set (at most `limit` quads visited); clears both needs. False if
/// none was found.
bool pair_nearby(const Dual& d, int u, std::vector<char>& need, std::vector<char>& odd, int limit,
                 std::vector<int>& from, std::vector<int>& seen_list) {
  seen_list.assign(1, u);
  from[u] = -1;
  bool found = false;
  for (std::size_t at = 0; at < seen_list.size() && !found && static_cast<int>(seen_list.size()) < limit; ++at)
    for (int i = 0; i < 4 && !found; ++i) {
      const int q = seen_list[at], r = d.other(q, i);
      if (from[r] != -2) continue;
      from[r] = d.s.edge[4 * q + i];
      seen_list.push_back(r);
      if (need[r]) {
        found = true;
        need[r] = need[u] = 0;
        for (int v = r; v != u;) {
          const int e = from[v];
          odd[e] ^= 1;
          v = d.s.quads[e][0] == v ? d.s.quads[e][1] : d.s.quads[e][0];
        }
      }
    }
  for (int v : seen_list) from[v] = -2;
  return found;
}

}  // namespace

OddWalls odd_walls(const QuadMesh& m, const QuadSides& sides, const TJoinOptions& options) {
  const int nq = m.num_quads();
  if (nq % 2 != 0) throw std::invalid_argument("an odd number of quads has no T-join");
  const Dual d{sides};
  std::vector<int> parent_side;
  const std::vector<int> order = bfs_order(d, nq, &parent_side);
  if (static_cast<int>(order.size()) != nq) throw std::invalid_argument("the surface is not connected");
  OddWalls w;
  w.odd.assign(sides.quads.size(), 0);
  std::vector<char> need(nq, 1);
  auto free_neighbours = [&](int q) {
    int n = 0;
    for (int i = 0; i < 4; ++i) n += need[d.other(q, i)];
    return n;
  };
  for (int q : order) {
    if (!need[q] || !options.match) continue;
    int best = -1, best_free = 5;
    for (int i = 0; i < 4; ++i) {
      const int r = d.other(q, i);
      if (r != q && need[r] && free_neighbours(r) < best_free) best = i, best_free = free_neighbours(r);
    }
    if (best < 0) continue;
    w.odd[sides.edge[4 * q + best]] = 1;
    need[q] = need[d.other(q, best)] = 0;
    w.matched_quads += 2;
  }
  std::vector<int> from(nq, -2), seen;
  for (int q : order)
    if (need[q] && options.pair_search > 0) pair_nearby(d, q, need, w.odd, options.pair_search, from, seen);
  for (auto it = order.rbegin(); it != order.rend(); ++it)  // the rest over the tree
    if (need[*it] && parent_side[*it] >= 0) {
      w.odd[sides.edge[4 * *it + parent_side[*it]]] ^= 1;
      need[*it] = 0;
      need[d.other(*it, parent_side[*it])] ^= 1;
    }
  for (int q = 0; q < nq; ++q) {
    int k = 0;
    for (int i = 0; i < 4; ++i) k += w.odd[sides.edge[4 * q + i]];
    if (k % 2 == 0) throw std::logic_error("odd_walls: quad " + std::to_string(q + 1) + " is even");
    w.three_odd += k == 3;
  }
  return w;
}

}  // namespace hexcp::construct
