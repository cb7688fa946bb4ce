// hexcp — mesh core: ball recognition with Regina.
#include <algorithm>
#include <array>
#include <map>
#include <set>

#include <triangulation/dim3.h>

#include "mesh/ball_test.hpp"
#include "mesh/hex_pattern.hpp"

namespace hexcp {

bool regina_available() { return true; }

namespace {

/// The tetrahedra of the mesh's barycentric-like subdivision: for every
/// face of every hexahedron, one tetrahedron per edge of the face, spanned
/// by the edge, the face's centre and the hexahedron's centre. Points: the
/// mesh vertices, then one per distinct face, then one per hexahedron.
struct Subdivision {
  std::map<std::array<int, 4>, int> face_id;
  std::vector<std::array<int, 4>> tets;
};

std::array<int, 4> face_key(const Hex& h, const std::array<int, 4>& f) {
  std::array<int, 4> k{h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
  std::sort(k.begin(), k.end());
  return k;
}

Subdivision subdivide(const std::vector<Hex>& hexes, int num_vertices) {
  Subdivision sd;
  int next = num_vertices;
  // Face centres first (their ids must be known before hexahedron centres).
  for (const Hex& h : hexes)
    for (const auto& f : cube::faces) sd.face_id.emplace(face_key(h, f), 0);
  for (auto& [k, id] : sd.face_id) id = next++;
  for (const Hex& h : hexes) {
    const int centre = next++;
    for (const auto& f : cube::faces) {
      const int fc = sd.face_id[face_key(h, f)];
      for (int i = 0; i < 4; ++i) sd.tets.push_back({h[f[i]], h[f[(i + 1) & 3]], fc, centre});
    }
  }
  return sd;
}

/// Glues the tetrahedra that share a triangle; returns the number of
/// distinct edges of the tetrahedra.
std::size_t glue(const std::vector<std::array<int, 4>>& tets, regina::Triangulation<3>& t) {
  std::vector<regina::Tetrahedron<3>*> simp;
  for (size_t i = 0; i < tets.size(); ++i) simp.push_back(t.newTetrahedron());
  std::map<std::array<int, 3>, std::pair<int, int>> open;  // triangle -> (tet, facet)
  std::set<std::array<int, 2>> edges;
  for (int a = 0; a < static_cast<int>(tets.size()); ++a) {
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        edges.insert({std::min(tets[a][i], tets[a][j]), std::max(tets[a][i], tets[a][j])});
    for (int facet = 0; facet < 4; ++facet) {
      std::array<int, 3> tri;
      for (int i = 0, k = 0; i < 4; ++i)
        if (i != facet) tri[k++] = tets[a][i];
      std::sort(tri.begin(), tri.end());
      auto it = open.find(tri);
      if (it == open.end()) {
        open.emplace(tri, std::make_pair(a, facet));
        continue;
      }
      const int b = it->second.first;
      int img[4];
      for (int i = 0; i < 4; ++i)
        img[i] = i == facet
                     ? it->second.second
                     : static_cast<int>(std::find(tets[b].begin(), tets[b].end(), tets[a][i]) -
                                        tets[b].begin());
      simp[a]->join(facet, simp[b], regina::Perm<4>(img[0], img[1], img[2], img[3]));
      open.erase(it);
    }
  }
  return edges.size();
}

}  // namespace

BallAnswer regina_is_ball(const std::vector<Hex>& hexes, int num_vertices, std::string* why) {
  const Subdivision sd = subdivide(hexes, num_vertices);
  regina::Triangulation<3> t;
  const std::size_t edges = glue(sd.tets, t);
  // Points of the complex: the mesh vertices used, the face and hexahedron centres.
  std::vector<char> used(num_vertices, 0);
  for (const Hex& h : hexes)
    for (int v : h) used[v] = 1;
  const std::size_t points = static_cast<std::size_t>(std::count(used.begin(), used.end(), 1)) +
                             sd.face_id.size() + hexes.size();
  if (t.countVertices() != points || t.countEdges() != edges) {
    if (why) *why = "the complex is pinched at a vertex or an edge (not a manifold)";
    return BallAnswer::NotBall;
  }
  if (t.isBall()) return BallAnswer::Ball;
  if (why) *why = "Regina: not a 3-ball";
  return BallAnswer::NotBall;
}

}  // namespace hexcp
