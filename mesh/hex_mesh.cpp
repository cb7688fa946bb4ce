// hexcp — mesh core: validation of combinatorial hexahedral meshes.
#include "mesh/hex_mesh.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "mesh/hex_pattern.hpp"

namespace hexcp {

namespace {

using Key = std::array<int, 4>;

Key sorted_key(const Quad& q) {
  Key k = q;
  std::sort(k.begin(), k.end());
  return k;
}

/// +1 if b is the cycle a in the same direction, -1 if reversed, 0 if a
/// different cycle on (possibly) the same vertices.
int same_cycle(const Quad& a, const Quad& b) {
  for (int r = 0; r < 4; ++r) {
    bool fwd = true, bwd = true;
    for (int i = 0; i < 4; ++i) {
      if (a[i] != b[(i + r) % 4]) fwd = false;
      if (a[i] != b[(r - i + 4) % 4]) bwd = false;
    }
    if (fwd) return 1;
    if (bwd) return -1;
  }
  return 0;
}

std::string hex_name(int h) { return "hexahedron " + std::to_string(h + 1); }

std::string quad_str(const Quad& q) {
  std::ostringstream s;
  s << "(" << q[0] + 1 << " " << q[1] + 1 << " " << q[2] + 1 << " " << q[3] + 1 << ")";
  return s.str();
}

}  // namespace

std::vector<Quad> hex_faces(const Hex& h) {
  std::vector<Quad> f;
  for (auto& c : cube::faces) f.push_back({h[c[0]], h[c[1]], h[c[2]], h[c[3]]});
  return f;
}

std::vector<std::array<int, 2>> hex_edges(const std::vector<Hex>& hexes) {
  std::set<std::array<int, 2>> e;
  for (auto& h : hexes)
    for (auto [a, b] : cube::edges) e.insert({std::min(h[a], h[b]), std::max(h[a], h[b])});
  return {e.begin(), e.end()};
}

namespace {

/// Collects the failures of one check, at most `max` of them.
class Failures {
 public:
  Failures(HexMeshReport* r, std::size_t max) : r_(r), max_(max) {}
  void operator()(const std::string& s) {
    if (r_->failures.size() < max_) r_->failures.push_back(s);
    else if (r_->failures.size() == max_) r_->failures.push_back("... (more failures)");
  }

 private:
  HexMeshReport* r_;
  std::size_t max_;
};

/// 8 distinct vertices in range: good[h] for each hexahedron that has them.
std::vector<char> check_vertices(const std::vector<Hex>& hexes, int num_vertices, Failures& fail) {
  const int nh = static_cast<int>(hexes.size());
  std::vector<char> good(nh, 1);
  for (int h = 0; h < nh; ++h) {
    for (int v : hexes[h])
      if (v < 0 || v >= num_vertices) {
        fail(hex_name(h) + ": vertex index " + std::to_string(v + 1) + " out of range 1.." +
             std::to_string(num_vertices));
        good[h] = 0;
      }
    for (int i = 0; i < 8 && good[h]; ++i)
      for (int j = i + 1; j < 8; ++j)
        if (hexes[h][i] == hexes[h][j]) {
          fail(hex_name(h) + ": vertex " + std::to_string(hexes[h][i] + 1) + " appears twice");
          good[h] = 0;
          break;
        }
  }
  return good;
}

/// The face of the cube whose corners are the local indices `l`, or -1.
int cube_face_of(const std::vector<int>& l) {
  std::vector<int> ls(l);
  std::sort(ls.begin(), ls.end());
  for (int f = 0; f < 6; ++f) {
    std::vector<int> fs(cube::faces[f].begin(), cube::faces[f].end());
    std::sort(fs.begin(), fs.end());
    if (fs == ls) return f;
  }
  return -1;
}

/// Hexahedra h and g share the vertices at local indices loc (in h) and
/// loc_g (in g): nothing, a vertex, an edge of both, or a face of both with
/// the same 4-cycle.
void check_pair(const std::vector<Hex>& hexes, int h, int g, const std::vector<int>& loc,
                const std::vector<int>& loc_g, Failures& fail) {
  const size_t s = loc.size();
  const std::string who = hex_name(h) + " and " + hex_name(g);
  if (s == 1) return;
  if (s == 2) {
    const bool e1 = cube::kind[loc[0]][loc[1]] == cube::PairKind::Edge;
    const bool e2 = cube::kind[loc_g[0]][loc_g[1]] == cube::PairKind::Edge;
    if (!e1 || !e2)
      fail(who + " share vertices " + std::to_string(hexes[h][loc[0]] + 1) + " and " +
           std::to_string(hexes[h][loc[1]] + 1) + " that are not an edge of both");
    return;
  }
  if (s == 4) {
    const int fh = cube_face_of(loc), fg = cube_face_of(loc_g);
    if (fh < 0 || fg < 0) {
      fail(who + " share 4 vertices that are not a face of both");
      return;
    }
    const Quad qh = hex_faces(hexes[h])[fh], qg = hex_faces(hexes[g])[fg];
    if (same_cycle(qh, qg) == 0)
      fail(who + " share the vertices of a face but not the same 4-cycle: " + quad_str(qh) +
           " vs " + quad_str(qg));
    return;
  }
  fail(who + " share " + std::to_string(s) + " vertices, which is not a vertex, an edge " +
       "or a face of both");
}

/// Pairwise compatibility, through a vertex -> hexahedra index.
void check_pairs(const std::vector<Hex>& hexes, const std::vector<char>& good, int num_vertices,
                 Failures& fail) {
  const int nh = static_cast<int>(hexes.size());
  std::vector<std::vector<int>> vhex(std::max(num_vertices, 0));
  for (int h = 0; h < nh; ++h)
    if (good[h])
      for (int v : hexes[h]) vhex[v].push_back(h);
  for (int h = 0; h < nh; ++h) {
    if (!good[h]) continue;
    std::map<int, std::vector<int>> shared;  // other hex -> local indices in h
    for (int i = 0; i < 8; ++i)
      for (int g : vhex[hexes[h][i]])
        if (g > h) shared[g].push_back(i);
    for (auto& [g, loc] : shared) {
      std::vector<int> loc_g;
      for (int i : loc)
        loc_g.push_back(static_cast<int>(std::find(hexes[g].begin(), hexes[g].end(), hexes[h][i]) -
                                         hexes[g].begin()));
      check_pair(hexes, h, g, loc, loc_g, fail);
    }
  }
}

struct FaceUse {
  int hex;
  Quad cycle;
};
using FaceUses = std::map<Key, std::vector<FaceUse>>;

/// A face in two hexahedra: an interior face, traversed in opposite directions.
void check_interior_face(const std::vector<FaceUse>& uses, bool boundary_quad, int bq,
                         Failures& fail) {
  if (boundary_quad) {
    fail("boundary quad " + std::to_string(bq + 1) + " " + quad_str(uses[0].cycle) +
         " lies in two hexahedra (" + std::to_string(uses[0].hex + 1) + ", " +
         std::to_string(uses[1].hex + 1) + ")");
  } else if (same_cycle(uses[0].cycle, uses[1].cycle) != -1) {
    fail("interior face " + quad_str(uses[0].cycle) + " of " + hex_name(uses[0].hex) + " and " +
         hex_name(uses[1].hex) +
         (same_cycle(uses[0].cycle, uses[1].cycle) == 1
              ? " is traversed in the same direction by both (the mesh is not oriented)"
              : " is a different 4-cycle in each"));
  }
}

/// Faces: one hexahedron (a boundary quad, in the boundary's direction or
/// every one against it) or two (opposite directions); every boundary quad
/// covered. Sets r->mirrored.
void check_faces(const QuadMesh& boundary, const FaceUses& face_uses, HexMeshReport* r,
                 Failures& fail) {
  std::map<Key, int> bquad;
  for (int q = 0; q < boundary.num_quads(); ++q) bquad[sorted_key(boundary.quads()[q])] = q;
  int with = 0, against = 0;
  for (auto& [k, uses] : face_uses) {
    auto it = bquad.find(k);
    if (uses.size() > 2) {
      std::string s = "face " + quad_str(uses[0].cycle) + " lies in " +
                      std::to_string(uses.size()) + " hexahedra (";
      for (size_t i = 0; i < uses.size(); ++i)
        s += (i ? ", " : "") + std::to_string(uses[i].hex + 1);
      fail(s + ")");
    } else if (uses.size() == 2) {
      check_interior_face(uses, it != bquad.end(), it != bquad.end() ? it->second : -1, fail);
    } else if (it == bquad.end()) {
      fail("face " + quad_str(uses[0].cycle) + " of " + hex_name(uses[0].hex) +
           " lies in one hexahedron but is not a boundary quad");
    } else if (int d = same_cycle(uses[0].cycle, boundary.quads()[it->second]); d == 0) {
      fail("face " + quad_str(uses[0].cycle) + " of " + hex_name(uses[0].hex) +
           " has the vertices of boundary quad " + std::to_string(it->second + 1) +
           " but is another 4-cycle");
    } else {
      (d == 1 ? with : against)++;
    }
  }
  for (int q = 0; q < boundary.num_quads(); ++q)
    if (face_uses.count(sorted_key(boundary.quads()[q])) == 0)
      fail("boundary quad " + std::to_string(q + 1) + " " + quad_str(boundary.quads()[q]) +
           " is in no hexahedron");
  if (with && against)
    fail("the hexahedra are not oriented alike: " + std::to_string(with) +
         " boundary faces run with the boundary and " + std::to_string(against) + " against it");
  r->mirrored = against > 0 && with == 0;
}

/// Vertex, edge and face counts and the Euler characteristic; an interior
/// vertex in no hexahedron is a failure.
void count_cells(const std::vector<Hex>& hexes, const std::vector<char>& good, int num_vertices,
                 int nb, std::size_t faces, HexMeshReport* r, Failures& fail) {
  const int nh = static_cast<int>(hexes.size());
  std::vector<char> used(std::max(num_vertices, 0), 0);
  for (int h = 0; h < nh; ++h)
    if (good[h])
      for (int v : hexes[h]) used[v] = 1;
  for (int v = 0; v < num_vertices; ++v) {
    if (used[v]) {
      r->vertices++;
      if (v >= nb) r->interior_vertices++;
    } else if (v >= nb) {
      fail("interior vertex " + std::to_string(v + 1) + " is in no hexahedron");
    }
  }
  std::vector<Hex> ok_hexes;
  for (int h = 0; h < nh; ++h)
    if (good[h]) ok_hexes.push_back(hexes[h]);
  r->edges = static_cast<long>(hex_edges(ok_hexes).size());
  r->faces = static_cast<long>(faces);
  r->euler = r->vertices - r->edges + r->faces - r->hexes;
}

}  // namespace

HexMeshReport check_hex_mesh(const QuadMesh& boundary, const std::vector<Hex>& hexes,
                             int num_vertices, std::size_t max_failures) {
  HexMeshReport r;
  Failures fail(&r, max_failures);
  const int nb = boundary.num_vertices();
  const int nh = static_cast<int>(hexes.size());
  r.hexes = nh;
  if (num_vertices < nb) fail("the mesh has " + std::to_string(num_vertices) +
                              " vertices, fewer than the boundary's " + std::to_string(nb));
  const std::vector<char> good = check_vertices(hexes, num_vertices, fail);
  check_pairs(hexes, good, num_vertices, fail);
  FaceUses face_uses;
  for (int h = 0; h < nh; ++h)
    if (good[h])
      for (auto& f : hex_faces(hexes[h])) face_uses[sorted_key(f)].push_back({h, f});
  check_faces(boundary, face_uses, &r, fail);
  count_cells(hexes, good, num_vertices, nb, face_uses.size(), &r, fail);
  if (nh == 0) fail("the mesh has no hexahedra");
  r.valid = r.failures.empty();
  return r;
}

}  // namespace hexcp
