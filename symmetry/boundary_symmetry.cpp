// hexcp — symmetry: BoundarySymmetry.
#include "symmetry/boundary_symmetry.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <stdexcept>

#include "mesh/hex_pattern.hpp"
#include "symmetry/automorphisms.hpp"

namespace hexcp::sym {

namespace {

/// opposite[f][p]: for position p of face f, its neighbour off the face.
std::array<std::array<int, 8>, 6> make_opposite() {
  std::array<std::array<int, 8>, 6> o{};
  for (int f = 0; f < 6; ++f)
    for (int p : cube::faces[f])
      for (auto [a, b] : cube::edges) {
        const int other = a == p ? b : b == p ? a : -1;
        if (other >= 0 && std::find(cube::faces[f].begin(), cube::faces[f].end(), other) == cube::faces[f].end())
          o[f][p] = other;
      }
  return o;
}

const std::array<std::array<int, 8>, 6> opposite = make_opposite();

/// The quads breadth first from `from`, across edges, each quad's edges in order.
std::vector<int> breadth_first(const std::vector<Quad>& quads, int from,
                               const std::map<std::pair<int, int>, std::vector<int>>& by_edge) {
  std::vector<int> order{from};
  std::vector<bool> seen(quads.size(), false);
  seen[from] = true;
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Quad& q = quads[order[i]];
    for (int k = 0; k < 4; ++k) {
      const auto e = std::minmax(q[k], q[(k + 1) & 3]);
      for (int r : by_edge.at({e.first, e.second}))
        if (!seen[r]) {
          seen[r] = true;
          order.push_back(r);
        }
    }
  }
  for (std::size_t r = 0; r < quads.size(); ++r)  // other components, in order
    if (!seen[r]) order.push_back(static_cast<int>(r));
  return order;
}

}  // namespace

BoundarySymmetry::BoundarySymmetry(const QuadMesh& boundary)
    : nb_(boundary.num_vertices()), quads_(boundary.quads()) {
  const int nq = static_cast<int>(quads_.size());
  quad_at_.assign(static_cast<std::size_t>(nb_) * nb_, -1);
  std::map<std::pair<int, int>, std::vector<int>> by_edge;
  for (int q = 0; q < nq; ++q) {
    const Quad& c = quads_[q];
    for (int d = 0; d < 2; ++d) {  // both diagonals
      auto& at = quad_at_[static_cast<std::size_t>(c[d]) * nb_ + c[d + 2]];
      if (at >= 0) return;  // two quads with one diagonal: no symmetry breaking (the group is left empty)
      at = quad_at_[static_cast<std::size_t>(c[d + 2]) * nb_ + c[d]] = static_cast<std::int16_t>(q);
    }
    for (int k = 0; k < 4; ++k) {
      const auto e = std::minmax(c[k], c[(k + 1) & 3]);
      by_edge[{e.first, e.second}].push_back(q);
    }
  }
  for (int q = 0; q < nq; ++q) order_.push_back(breadth_first(quads_, q, by_edge));
  std::vector<SurfaceMap> group;
  try {
    group = automorphisms(boundary);
  } catch (const std::length_error&) {
    return;  // over a million elements (many isomorphic components): no symmetry breaking
  }
  for (std::size_t e = 1; e < group.size(); ++e) {  // group[0] is the identity
    Element g;
    g.image = group[e].image;
    g.pre.assign(nq, -1);
    g.corner.assign(nq, {});
    for (int j = 0; j < nq; ++j) {
      const Quad& c = quads_[j];
      const int i = quad_at(g.image[c[0]], g.image[c[2]]);
      g.pre[i] = j;
      for (int k = 0; k < 4; ++k)
        for (int m = 0; m < 4; ++m)
          if (g.image[c[m]] == quads_[i][k]) g.corner[i][k] = m;
    }
    elements_.push_back(std::move(g));
  }
}

bool BoundarySymmetry::covers_boundary(const Hex& h) const {
  for (const auto& f : cube::faces) {
    const int a = h[f[0]], c = h[f[2]];
    if (a < nb_ && c < nb_ && h[f[1]] < nb_ && h[f[3]] < nb_ && quad_at(a, c) >= 0) return true;
  }
  return false;
}

BoundarySymmetry::Layer BoundarySymmetry::layer(const std::vector<Hex>& hexes) const {
  Layer u(quads_.size(), {-1, -1, -1, -1});
  for (const Hex& h : hexes)
    for (int f = 0; f < 6; ++f) {
      const auto& fc = cube::faces[f];
      const int a = h[fc[0]], b = h[fc[1]], c = h[fc[2]], d = h[fc[3]];
      if (a >= nb_ || b >= nb_ || c >= nb_ || d >= nb_) continue;
      const int q = quad_at(a, c);
      if (q < 0) continue;
      const Quad& qc = quads_[q];
      if (!((qc[1] == b && qc[3] == d) || (qc[1] == d && qc[3] == b))) continue;
      for (int k = 0; k < 4; ++k)
        for (int p : fc)
          if (h[p] == qc[k]) u[q][k] = h[opposite[f][p]];
    }
  return u;
}

bool BoundarySymmetry::dominated(const Element& g, const Layer& u, const std::vector<int>& order,
                                 std::vector<int>& ren_id, std::vector<int>& ren_g) const {
  std::fill(ren_id.begin(), ren_id.end(), -1);
  std::fill(ren_g.begin(), ren_g.end(), -1);
  int next_id = nb_, next_g = nb_;
  auto rename = [this](int v, std::vector<int>& ren, int& next) {
    if (v < nb_) return v;
    if (ren[v] < 0) ren[v] = next++;
    return ren[v];
  };
  for (int qi : order) {
    const int qj = g.pre[qi];
    if (u[qi][0] < 0 || u[qj][0] < 0) return false;  // undecided from here on
    for (int k = 0; k < 4; ++k) {
      const int mine = rename(u[qi][k], ren_id, next_id);
      const int b = u[qj][g.corner[qi][k]];
      const int theirs = rename(b < nb_ ? g.image[b] : b, ren_g, next_g);
      if (theirs != mine) return theirs < mine;
    }
  }
  return false;  // equal: a tie passes
}

bool BoundarySymmetry::lex_leader(const std::vector<Hex>& hexes) const {
  if (hexes.empty() || elements_.empty()) return true;
  if (hexes[0][0] >= nb_ || hexes[0][2] >= nb_) return true;
  const int root = quad_at(hexes[0][0], hexes[0][2]);
  if (root < 0) return true;  // not glued to the boundary: nothing to compare
  const Layer u = layer(hexes);
  int labels = nb_;
  for (const Hex& h : hexes) labels = std::max(labels, 1 + *std::max_element(h.begin(), h.end()));
  std::vector<int> ren_id(labels), ren_g(labels);
  for (const Element& g : elements_)
    if (dominated(g, u, order_[root], ren_id, ren_g)) return false;
  return true;
}

}  // namespace hexcp::sym
