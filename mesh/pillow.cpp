// hexcp — mesh core: pillowing.
#include "mesh/pillow.hpp"

namespace hexcp {

Pillowed pillow_boundary(const std::vector<Quad>& boundary, const std::vector<Hex>& hexes, int num_vertices) {
  Pillowed p;
  p.copy_of.assign(num_vertices, -1);
  p.num_vertices = num_vertices;
  for (const Quad& q : boundary)
    for (int v : q)
      if (p.copy_of[v] < 0) p.copy_of[v] = -2;  // marked: numbered below, in the order of v
  for (int v = 0; v < num_vertices; ++v)
    if (p.copy_of[v] == -2) p.copy_of[v] = p.num_vertices++;
  p.hexes.reserve(boundary.size() + hexes.size());
  for (const Quad& q : boundary)
    p.hexes.push_back({p.copy_of[q[0]], p.copy_of[q[1]], p.copy_of[q[2]], p.copy_of[q[3]], q[0], q[1], q[2], q[3]});
  for (Hex h : hexes) {
    for (int& v : h)
      if (p.copy_of[v] >= 0) v = p.copy_of[v];
    p.hexes.push_back(h);
  }
  return p;
}

}  // namespace hexcp
