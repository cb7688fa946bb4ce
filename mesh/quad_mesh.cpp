// hexcp — mesh core: validation and topology of closed quad surfaces.
#include "mesh/quad_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <queue>
#include <sstream>
#include <unordered_set>

#include "mesh/error.hpp"
#include "mesh/graph.hpp"
#include "mesh/vec3.hpp"

namespace hexcp {

std::string where(const std::string& file, int line) {
  if (file.empty()) return "";
  if (line > 0) return file + ":" + std::to_string(line) + ": ";
  return file + ": ";
}

namespace {

std::string quad_name(const MeshData& d, int q) {
  std::ostringstream s;
  s << "quad " << q + 1 << " (";
  for (int i = 0; i < 4; ++i) s << (i ? " " : "") << d.quads[q][i] + 1;
  s << ")";
  return s.str();
}

int line_of(const std::vector<int>& lines, int i) {
  return i >= 0 && i < static_cast<int>(lines.size()) ? lines[i] : 0;
}


}  // namespace

double signed_volume(const std::vector<Vec3>& p, const std::vector<Quad>& quads,
                     const std::vector<int>& which) {
  double v = 0;
  for (int q : which) {
    const Quad& f = quads[q];
    for (int t = 1; t <= 2; ++t) v += dot(p[f[0]], cross(p[f[t]], p[f[t + 1]]));
  }
  return v / 6.0;
}

double winding_number(const std::vector<Vec3>& p, const std::vector<Quad>& quads,
                      const std::vector<int>& which, const Vec3& x) {
  // Van Oosterom & Strackee's solid angle of each triangle.
  double w = 0;
  for (int q : which) {
    const Quad& f = quads[q];
    for (int t = 1; t <= 2; ++t) {
      Vec3 a = p[f[0]] - x, b = p[f[t]] - x, c = p[f[t + 1]] - x;
      double la = norm(a), lb = norm(b), lc = norm(c);
      double num = dot(a, cross(b, c));
      double den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
      w += 2 * std::atan2(num, den);
    }
  }
  return w / (4 * M_PI);
}

bool QuadMesh::bipartite() const {
  return std::all_of(components_.begin(), components_.end(),
                     [](const Component& c) { return c.bipartite; });
}

bool QuadMesh::bounds_balls() const {
  return std::all_of(components_.begin(), components_.end(),
                     [](const Component& c) { return c.genus == 0 && c.nesting == 0; });
}

MeshData QuadMesh::to_data() const {
  MeshData d;
  d.source = source_;
  d.points = points_;
  d.quads = quads_;
  return d;
}

namespace {

using EdgeQuads = std::map<std::array<int, 2>, std::vector<int>>;

/// 1. Each quad: indices in range, 4 distinct vertices.
void check_quads(const MeshData& d) {
  const std::string& file = d.source;
  const int nv = static_cast<int>(d.points.size());
  for (int q = 0; q < static_cast<int>(d.quads.size()); ++q) {
    for (int i = 0; i < 4; ++i)
      if (d.quads[q][i] < 0 || d.quads[q][i] >= nv)
        throw InputError(where(file, line_of(d.quad_line, q)) + "quad " + std::to_string(q + 1) +
                         ": vertex index " + std::to_string(d.quads[q][i] + 1) +
                         " out of range 1.." + std::to_string(nv));
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (d.quads[q][i] == d.quads[q][j])
          throw InputError(where(file, line_of(d.quad_line, q)) + quad_name(d, q) +
                           " has vertex " + std::to_string(d.quads[q][i] + 1) + " twice");
  }
}

/// 2. The quads at each vertex; every vertex is used.
std::vector<std::vector<int>> vertex_quads(const MeshData& d) {
  const int nv = static_cast<int>(d.points.size());
  std::vector<std::vector<int>> vquads(nv);
  for (int q = 0; q < static_cast<int>(d.quads.size()); ++q)
    for (int v : d.quads[q]) vquads[v].push_back(q);
  for (int v = 0; v < nv; ++v)
    if (vquads[v].empty())
      throw InputError(where(d.source, line_of(d.point_line, v)) + "vertex " +
                       std::to_string(v + 1) + " is in no quadrilateral");
  return vquads;
}

/// 3. The quads at each edge; every edge lies in exactly two quads.
EdgeQuads edge_quads(const MeshData& d) {
  EdgeQuads edges;
  for (int q = 0; q < static_cast<int>(d.quads.size()); ++q)
    for (int i = 0; i < 4; ++i) {
      int a = d.quads[q][i], b = d.quads[q][(i + 1) % 4];
      edges[{std::min(a, b), std::max(a, b)}].push_back(q);
    }
  for (auto& [e, qs] : edges)
    if (qs.size() != 2) {
      std::ostringstream s;
      s << "edge (" << e[0] + 1 << ", " << e[1] + 1 << ") lies in " << qs.size()
        << " quadrilateral" << (qs.size() == 1 ? "" : "s") << " (";
      for (size_t i = 0; i < qs.size(); ++i) s << (i ? ", " : "") << "quad " << qs[i] + 1;
      s << "); a closed surface needs exactly 2"
        << (qs.size() == 1 ? ": the surface has a hole there" : "");
      throw InputError(where(d.source, line_of(d.quad_line, qs.front())) + s.str());
    }
  return edges;
}

/// 4. The link of vertex v is one cycle: the quads around v, adjacent when
/// they share an edge at v, are connected (a walk from the first reaches all).
void check_link(const MeshData& d, int v, const std::vector<int>& qs, EdgeQuads& edges) {
  std::vector<int> seen(qs.size(), 0);
  auto other_edges = [&](int q) {
    const Quad& f = d.quads[q];
    int i = static_cast<int>(std::find(f.begin(), f.end(), v) - f.begin());
    return std::array<int, 2>{f[(i + 1) % 4], f[(i + 3) % 4]};
  };
  size_t visited = 0;
  std::vector<int> stack{0};
  seen[0] = 1;
  while (!stack.empty()) {
    int k = stack.back();
    stack.pop_back();
    ++visited;
    for (int w : other_edges(qs[k]))
      for (int q2 : edges[{std::min(v, w), std::max(v, w)}]) {
        int k2 = static_cast<int>(std::find(qs.begin(), qs.end(), q2) - qs.begin());
        if (!seen[k2]) {
          seen[k2] = 1;
          stack.push_back(k2);
        }
      }
  }
  if (visited != qs.size())
    throw InputError(where(d.source, line_of(d.point_line, v)) + "vertex " + std::to_string(v + 1) +
                     " is not a manifold vertex: its quadrilaterals form more than one fan " +
                     "(the surface is pinched there)");
}

bool directed(const Quad& f, int a, int b) {
  for (int i = 0; i < 4; ++i)
    if (f[i] == a && f[(i + 1) % 4] == b) return true;
  return false;
}

/// 5. Components (by quad adjacency) and a consistent orientation: across
/// every edge, the two quads traverse it in opposite directions. Sets the
/// component of each quad and whether it is flipped; returns the number of
/// components.
int orient_consistently(const MeshData& d, EdgeQuads& edges, std::vector<int>* qcomp,
                        std::vector<char>* flip) {
  const int nq = static_cast<int>(d.quads.size());
  qcomp->assign(nq, -1);
  flip->assign(nq, 0);
  int ncomp = 0;
  for (int s = 0; s < nq; ++s) {
    if ((*qcomp)[s] >= 0) continue;
    std::queue<int> todo;
    todo.push(s);
    (*qcomp)[s] = ncomp;
    while (!todo.empty()) {
      int q = todo.front();
      todo.pop();
      Quad f = d.quads[q];
      if ((*flip)[q]) std::reverse(f.begin(), f.end());
      for (int i = 0; i < 4; ++i) {
        int a = f[i], b = f[(i + 1) % 4];
        const auto& adj = edges[{std::min(a, b), std::max(a, b)}];
        int q2 = adj[0] == q ? adj[1] : adj[0];
        // q2 must traverse b -> a.
        const char want = directed(d.quads[q2], a, b) ? 1 : 0;
        if ((*qcomp)[q2] < 0) {
          (*qcomp)[q2] = ncomp;
          (*flip)[q2] = want;
          todo.push(q2);
        } else if ((*flip)[q2] != want) {
          throw InputError(where(d.source, line_of(d.quad_line, q2)) +
                           "the surface is not orientable: " + quad_name(d, q2) +
                           " cannot be oriented consistently with " + quad_name(d, q) +
                           " across edge (" + std::to_string(a + 1) + ", " +
                           std::to_string(b + 1) + ")");
        }
      }
    }
    ++ncomp;
  }
  return ncomp;
}

}  // namespace

QuadMesh QuadMesh::from_data(const MeshData& d) {
  const int nq = static_cast<int>(d.quads.size());
  if (nq == 0) throw InputError(where(d.source, 0) + "the surface has no quadrilaterals");
  check_quads(d);
  const std::vector<std::vector<int>> vquads = vertex_quads(d);
  EdgeQuads edges = edge_quads(d);
  for (int v = 0; v < static_cast<int>(d.points.size()); ++v) check_link(d, v, vquads[v], edges);

  QuadMesh m;
  m.source_ = d.source;
  m.points_ = d.points;
  m.quads_ = d.quads;
  std::vector<int> qcomp;
  std::vector<char> flip;
  const int ncomp = orient_consistently(d, edges, &qcomp, &flip);
  for (int q = 0; q < nq; ++q)
    if (flip[q]) std::reverse(m.quads_[q].begin(), m.quads_[q].end());
  for (auto& [e, qs] : edges) m.edges_.push_back(e);
  m.build_components(qcomp, ncomp);
  m.orient_outward(&flip);
  return m;
}

void QuadMesh::build_components(const std::vector<int>& qcomp, int ncomp) {
  const int nv = num_vertices();
  components_.resize(ncomp);
  vertex_component_.assign(nv, -1);
  for (int q = 0; q < num_quads(); ++q) {
    components_[qcomp[q]].quads.push_back(q);
    for (int v : quads_[q]) vertex_component_[v] = qcomp[q];
  }
  for (int v = 0; v < nv; ++v) components_[vertex_component_[v]].vertices.push_back(v);
  for (auto& e : edges_) components_[vertex_component_[e[0]]].num_edges++;

  // 6. Euler characteristic, genus, bipartiteness per component.
  std::vector<std::vector<int>> adj(nv);
  for (auto& e : edges_) {
    adj[e[0]].push_back(e[1]);
    adj[e[1]].push_back(e[0]);
  }
  colouring_.assign(nv, -1);
  for (auto& c : components_) {
    c.euler = static_cast<int>(c.vertices.size()) - c.num_edges + static_cast<int>(c.quads.size());
    c.genus = (2 - c.euler) / 2;
    std::vector<int> col(nv, -1);
    const bool ok = two_colour(adj, c.vertices[0], col);
    c.bipartite = ok;
    if (ok)
      for (int v : c.vertices) colouring_[v] = col[v];
  }
}

void QuadMesh::orient_outward(std::vector<char>* flip) {
  // 7. Outward orientation from coordinates. A component enclosed by an
  // even number of others bounds the domain from outside (positive
  // volume); by an odd number, it bounds a hole (negative volume).
  const int ncomp = static_cast<int>(components_.size());
  bool known = true;
  std::vector<double> vol(ncomp);
  double scale = 0;
  for (auto& p : points_) scale = std::max({scale, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  for (int c = 0; c < ncomp; ++c) {
    vol[c] = signed_volume(points_, quads_, components_[c].quads);
    if (!(std::abs(vol[c]) > 1e-12 * std::max(1.0, scale * scale * scale))) known = false;
  }
  for (int c = 0; c < ncomp; ++c) {
    int enclosing = 0;
    if (known) {
      const Vec3& p = points_[components_[c].vertices[0]];
      for (int o = 0; o < ncomp; ++o)
        if (o != c && std::abs(winding_number(points_, quads_, components_[o].quads, p)) > 0.5)
          ++enclosing;
    }
    components_[c].nesting = known ? enclosing : -1;
    if (known && (vol[c] > 0) != (enclosing % 2 == 0))
      for (int q : components_[c].quads) {
        std::reverse(quads_[q].begin(), quads_[q].end());
        (*flip)[q] = !(*flip)[q];
      }
  }
  outward_known_ = known;
  reoriented_ = static_cast<int>(std::count(flip->begin(), flip->end(), 1));
}

std::string repeated_diagonal(const QuadMesh& m) {
  std::unordered_set<std::uint64_t> seen;
  for (int q = 0; q < m.num_quads(); ++q)
    for (int d = 0; d < 2; ++d) {
      const int a = m.quads()[q][d], c = m.quads()[q][d + 2];
      const std::uint64_t key =
          static_cast<std::uint64_t>(std::min(a, c)) << 32 | static_cast<std::uint32_t>(std::max(a, c));
      if (!seen.insert(key).second)
        return "the diagonal (" + std::to_string(a + 1) + ", " + std::to_string(c + 1) + ") of quad " +
               std::to_string(q + 1) +
               " is the diagonal of another quad: two hexahedra would meet in two opposite vertices of a face";
    }
  return "";
}

}  // namespace hexcp
