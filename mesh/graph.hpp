// hexcp — mesh core: small graph helpers shared by the surface and the
// volume checks.
#pragma once

#include <queue>
#include <vector>

namespace hexcp {

/// 2-colours the connected part of the graph `adj` that holds `start`, by
/// breadth-first search: col[v] becomes 0 or 1 for each vertex reached
/// (col has one entry per vertex, -1 for "not yet coloured", and col[start]
/// must be -1). False as soon as an edge joins two vertices of one colour
/// (the part is not bipartite; col is then partly filled).
inline bool two_colour(const std::vector<std::vector<int>>& adj, int start, std::vector<int>& col) {
  col[start] = 0;
  std::queue<int> todo;
  todo.push(start);
  while (!todo.empty()) {
    const int v = todo.front();
    todo.pop();
    for (int w : adj[v]) {
      if (col[w] < 0) {
        col[w] = 1 - col[v];
        todo.push(w);
      } else if (col[w] == col[v]) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace hexcp
