// Tests of check_hex_mesh: the bundled grids are valid meshes of their
// boundaries, one crafted invalid mesh per rule is rejected with a failure
// naming that rule, and random corruptions of small valid meshes get the
// same report as the checker before the vertex index (kept here as the
// reference).
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "mesh/hex_mesh.hpp"
#include "mesh/hex_pattern.hpp"
#include "mesh/io.hpp"
#include "mesh/quad_mesh.hpp"

using hexcp::check_hex_mesh;
using hexcp::Hex;
using hexcp::HexMeshReport;
using hexcp::MeshData;
using hexcp::Quad;
using hexcp::QuadMesh;

namespace {

std::string data_file(const std::string& rel) {
  return std::string(HEXCP_SOURCE_DIR) + "/examples/data/" + rel + ".mesh";
}

QuadMesh boundary(const std::string& name) {
  return QuadMesh::from_data(hexcp::read_mesh(data_file(name)));
}

MeshData grid(const std::string& name) { return hexcp::read_mesh(data_file("grids/" + name)); }

/// True if some failure contains `text`.
bool mentions(const HexMeshReport& r, const std::string& text) {
  return std::any_of(r.failures.begin(), r.failures.end(),
                     [&](const std::string& f) { return f.find(text) != std::string::npos; });
}

std::string all_failures(const HexMeshReport& r) {
  std::string s;
  for (auto& f : r.failures) s += f + "\n";
  return s;
}

/// The unit cube of examples/data/cube.mesh (vertices by z, then y, then x)
/// as one positive hexahedron.
const Hex cube_hex{0, 1, 3, 2, 4, 5, 7, 6};

/// The checker as it was before the vertex index (hexcp 9c44d19, std::map
/// and std::set throughout): the reference the fast one must agree with.
namespace reference {

using hexcp::Hex;
using hexcp::HexMeshReport;
using hexcp::Quad;
using hexcp::QuadMesh;
namespace cube = hexcp::cube;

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

HexMeshReport check_hex_mesh(const QuadMesh& boundary, const std::vector<Hex>& hexes,
                             int num_vertices, std::size_t max_failures = 50) {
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

}  // namespace reference

/// A valid mesh to corrupt: a boundary, hexahedra and their vertex count.
struct Sample {
  std::string name;
  QuadMesh boundary;
  std::vector<Hex> hexes;
  int nv;
};

/// An nx x ny x nz block of unit hexahedra (positive, VTK order), its
/// boundary the faces in one hexahedron as they run in it; the boundary's
/// vertices are numbered first.
Sample block(int nx, int ny, int nz) {
  auto id = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
  std::vector<Hex> hexes;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                         id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                         id(i, j + 1, k + 1)});
  std::map<std::array<int, 4>, std::vector<Quad>> faces;
  for (auto& h : hexes)
    for (auto& q : hexcp::hex_faces(h)) {
      std::array<int, 4> k = q;
      std::sort(k.begin(), k.end());
      faces[k].push_back(q);
    }
  const int n = (nx + 1) * (ny + 1) * (nz + 1);
  std::vector<int> label(n, -1);
  int nb = 0;
  MeshData d;
  for (auto& [k, qs] : faces)
    if (qs.size() == 1) {
      for (int v : qs[0])
        if (label[v] < 0) label[v] = nb++;
      d.quads.push_back(qs[0]);
    }
  for (int v = 0, next = nb; v < n; ++v)
    if (label[v] < 0) label[v] = next++;
  for (auto& q : d.quads)
    for (int& v : q) v = label[v];
  for (auto& h : hexes)
    for (int& v : h) v = label[v];
  d.points.resize(nb);
  for (int v = 0; v < n; ++v)
    if (label[v] < nb)
      d.points[label[v]] = {double(v % (nx + 1)), double(v / (nx + 1) % (ny + 1)),
                            double(v / ((nx + 1) * (ny + 1)))};
  return {std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz),
          QuadMesh::from_data(d), hexes, n};
}

/// Hexahedron k pillowed: its corners copied (labels from nv), a
/// hexahedron between each face and the copy (turned if the first way is
/// not valid), and the copy in its place.
Sample pillowed(Sample s, int k) {
  const Hex h = s.hexes[k];
  auto copy = [&](int v) {
    return s.nv + static_cast<int>(std::find(h.begin(), h.end(), v) - h.begin());
  };
  for (const Quad& q : hexcp::hex_faces(h))
    s.hexes.push_back({copy(q[0]), copy(q[1]), copy(q[2]), copy(q[3]), q[0], q[1], q[2], q[3]});
  for (int i = 0; i < 8; ++i) s.hexes[k][i] = s.nv + i;
  s.nv += 8;
  if (!reference::check_hex_mesh(s.boundary, s.hexes, s.nv).valid)
    for (std::size_t j = s.hexes.size() - 6; j < s.hexes.size(); ++j)
      std::rotate(s.hexes[j].begin(), s.hexes[j].begin() + 4, s.hexes[j].end());
  s.name += " pillowed at " + std::to_string(k + 1);
  return s;
}

/// One random corruption of `hexes` over vertices 0..*nv-1: two labels of
/// a hexahedron swapped, a label replaced by another (possibly out of
/// range, possibly a new vertex), a hexahedron duplicated, reversed or
/// dropped, or one vertex more or fewer.
void corrupt(std::vector<Hex>* hexes, int* nv, std::mt19937& rng) {
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  const int kind = pick(8);
  if (kind == 7 || hexes->empty()) {
    *nv += pick(2) ? 1 : -1;
    return;
  }
  const int k = pick(static_cast<int>(hexes->size()));
  Hex& h = (*hexes)[k];
  const int i = pick(8), j = (i + 1 + pick(7)) % 8;
  switch (kind) {
    case 0: std::swap(h[i], h[j]); break;
    case 1: h[i] = pick(*nv + 2) - 1; break;  // -1 and nv are out of range
    case 2: h[i] = (*nv)++; break;            // a new vertex: the mesh torn there
    case 3: {
      const Hex copy = h;
      hexes->insert(hexes->begin() + pick(static_cast<int>(hexes->size()) + 1), copy);
      break;
    }
    case 4: std::rotate(h.begin(), h.begin() + 4, h.end()); break;
    case 5: std::reverse(h.begin(), h.end()); break;
    default: hexes->erase(hexes->begin() + k); break;
  }
}

void check_same_report(const HexMeshReport& fast, const HexMeshReport& ref) {
  INFO("fast:\n" << all_failures(fast) << "reference:\n" << all_failures(ref));
  CHECK(fast.valid == ref.valid);
  CHECK(fast.failures == ref.failures);
  CHECK(std::set<std::string>(fast.failures.begin(), fast.failures.end()) ==
        std::set<std::string>(ref.failures.begin(), ref.failures.end()));
  CHECK(fast.vertices == ref.vertices);
  CHECK(fast.edges == ref.edges);
  CHECK(fast.faces == ref.faces);
  CHECK(fast.hexes == ref.hexes);
  CHECK(fast.interior_vertices == ref.interior_vertices);
  CHECK(fast.euler == ref.euler);
  CHECK(fast.mirrored == ref.mirrored);
}

struct Expect {
  const char* name;
  long v, e, f, h, interior, euler;
};

}  // namespace

TEST_CASE("check_hex_mesh: the bundled grids are valid") {
  const Expect all[] = {
      {"cube", 8, 12, 6, 1, 0, 1},          {"block_2x1x1", 12, 20, 11, 2, 0, 1},
      {"block_3x1x1", 16, 28, 16, 3, 0, 1}, {"block_2x2x1", 18, 33, 20, 4, 0, 1},
      {"block_2x2x2", 27, 54, 36, 8, 1, 1}, {"torus_ring", 32, 64, 40, 8, 0, 0},
  };
  for (const auto& x : all) {
    CAPTURE(x.name);
    QuadMesh b = boundary(x.name);
    MeshData g = grid(x.name);
    // The grid repeats the boundary: its first nb vertices and its quads.
    REQUIRE(g.points.size() >= static_cast<size_t>(b.num_vertices()));
    for (int v = 0; v < b.num_vertices(); ++v) {
      CHECK(g.points[v].x == b.points()[v].x);
      CHECK(g.points[v].y == b.points()[v].y);
      CHECK(g.points[v].z == b.points()[v].z);
    }
    CHECK(g.quads == b.quads());
    HexMeshReport r = check_hex_mesh(b, g.hexes, static_cast<int>(g.points.size()));
    INFO(all_failures(r));
    CHECK(r.valid);
    CHECK(r.failures.empty());
    CHECK_FALSE(r.mirrored);
    CHECK(r.vertices == x.v);
    CHECK(r.edges == x.e);
    CHECK(r.faces == x.f);
    CHECK(r.hexes == x.h);
    CHECK(r.interior_vertices == x.interior);
    CHECK(r.euler == x.euler);
    CHECK(static_cast<long>(hexcp::hex_edges(g.hexes).size()) == x.e);

    // The same hexahedra with every one mirrored (top and bottom swapped)
    // are a valid mesh too, reported as mirrored.
    std::vector<Hex> m = g.hexes;
    for (auto& h : m) std::rotate(h.begin(), h.begin() + 4, h.end());
    HexMeshReport rm = check_hex_mesh(b, m, static_cast<int>(g.points.size()));
    INFO(all_failures(rm));
    CHECK(rm.valid);
    CHECK(rm.mirrored);
    CHECK(rm.euler == x.euler);

    // The grid's own quads (read back) give the same boundary.
    QuadMesh b2 = QuadMesh::from_data([&] {
      MeshData d = g;
      d.points.resize(b.num_vertices());
      d.hexes.clear();
      return d;
    }());
    CHECK(b2.quads() == b.quads());
  }
}

TEST_CASE("hex_faces and hex_edges follow the cube pattern") {
  const Hex h{10, 11, 12, 13, 14, 15, 16, 17};
  auto f = hexcp::hex_faces(h);
  REQUIRE(f.size() == 6);
  CHECK(f[0] == Quad{10, 13, 12, 11});
  CHECK(f[1] == Quad{14, 15, 16, 17});
  auto e = hexcp::hex_edges({h});
  CHECK(e.size() == 12);
  for (auto [a, b] : e) CHECK(a < b);
  // Two hexahedra sharing a face: 12 + 12 - 4 edges.
  CHECK(hexcp::hex_edges({h, Hex{14, 15, 16, 17, 18, 19, 20, 21}}).size() == 20);
}

TEST_CASE("check_hex_mesh: one invalid mesh per rule") {
  const QuadMesh cube = boundary("cube");

  SUBCASE("two hexahedra sharing only two diagonal vertices of a face") {
    // Vertices 1 and 4 (file numbering) are a diagonal of the bottom face of
    // both.
    const Hex b{0, 8, 3, 9, 10, 11, 12, 13};
    HexMeshReport r = check_hex_mesh(cube, {cube_hex, b}, 14);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "hexahedron 1 and hexahedron 2 share vertices 1 and 4 that are not an edge "
                      "of both"));
  }
  SUBCASE("two hexahedra sharing an edge of one that is a diagonal of the other") {
    // 1-2 is an edge of the cube, 0-2 (local) a face diagonal of b.
    const Hex b{0, 8, 1, 9, 10, 11, 12, 13};
    HexMeshReport r = check_hex_mesh(cube, {cube_hex, b}, 14);
    CHECK(mentions(r, "share vertices 1 and 2 that are not an edge of both"));
  }
  SUBCASE("two hexahedra sharing 3 vertices") {
    const Hex b{0, 1, 3, 8, 9, 10, 11, 12};
    HexMeshReport r = check_hex_mesh(cube, {cube_hex, b}, 13);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "hexahedron 1 and hexahedron 2 share 3 vertices, which is not a vertex, an "
                      "edge or a face of both"));
  }
  SUBCASE("two hexahedra sharing 4 vertices that are not a face") {
    // The cube's bottom 1 2 4 3 sits on b's local 0, 5, 2, 7: a tetrahedron
    // of alternate corners of b, not a face.
    const Hex b{0, 8, 3, 9, 10, 1, 11, 2};
    HexMeshReport r = check_hex_mesh(cube, {cube_hex, b}, 12);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "hexahedron 1 and hexahedron 2 share 4 vertices that are not a face of both"));
  }
  SUBCASE("two hexahedra sharing the vertices of a face as different 4-cycles") {
    // b's bottom face has the cube's top vertices 5 6 8 7 in the order 5 6 7 8.
    const Hex b{4, 5, 6, 7, 8, 9, 10, 11};
    HexMeshReport r = check_hex_mesh(cube, {cube_hex, b}, 12);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "hexahedron 1 and hexahedron 2 share the vertices of a face but not the same "
                      "4-cycle"));
    // The shared vertices are the cube's top quad, now in two hexahedra.
    CHECK(mentions(r, "boundary quad 2 (5 6 8 7) lies in two hexahedra (1, 2)"));
  }
  SUBCASE("a face in three hexahedra") {
    const Hex b{4, 5, 7, 6, 8, 9, 11, 10}, c{4, 5, 7, 6, 12, 13, 15, 14};
    HexMeshReport r = check_hex_mesh(cube, {cube_hex, b, c}, 16);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "face (5 6 8 7) lies in 3 hexahedra (1, 2, 3)"));
  }
  SUBCASE("a missing boundary quad") {
    const QuadMesh b = boundary("block_2x1x1");
    MeshData g = grid("block_2x1x1");
    HexMeshReport r = check_hex_mesh(b, {g.hexes[0]}, 12);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    // The second cube's 5 boundary quads are in no hexahedron.
    int missing = 0;
    for (auto& f : r.failures)
      if (f.find("is in no hexahedron") != std::string::npos) ++missing;
    CHECK(missing == 5);
    CHECK(mentions(r, "boundary quad "));
  }
  SUBCASE("no hexahedra at all") {
    HexMeshReport r = check_hex_mesh(cube, {}, 8);
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "the mesh has no hexahedra"));
    CHECK(mentions(r, "boundary quad 1 (1 3 4 2) is in no hexahedron"));
  }
  SUBCASE("a boundary quad in two hexahedra") {
    // A second hexahedron on top of the cube, across its top quad.
    const Hex b{4, 5, 7, 6, 8, 9, 11, 10};
    HexMeshReport r = check_hex_mesh(cube, {cube_hex, b}, 12);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "boundary quad 2 (5 6 8 7) lies in two hexahedra (1, 2)"));
  }
  SUBCASE("an interior face traversed twice in the same direction") {
    // The 2x1x1 grid with its second hexahedron mirrored: the shared face
    // runs the same way in both; the second one's boundary faces then run
    // against the boundary, which is the only other failure.
    const QuadMesh b = boundary("block_2x1x1");
    MeshData g = grid("block_2x1x1");
    std::rotate(g.hexes[1].begin(), g.hexes[1].begin() + 4, g.hexes[1].end());
    HexMeshReport r = check_hex_mesh(b, g.hexes, 12);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(r.failures.size() == 2);
    CHECK(mentions(r, "is traversed in the same direction by both (the mesh is not oriented)"));
    CHECK(mentions(r, "the hexahedra are not oriented alike: 5 boundary faces run with the "
                      "boundary and 5 against it"));
  }
  SUBCASE("a hexahedron with a repeated vertex") {
    HexMeshReport r = check_hex_mesh(cube, {Hex{0, 1, 3, 2, 4, 5, 7, 7}}, 8);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "hexahedron 1: vertex 8 appears twice"));
  }
  SUBCASE("a vertex index out of range") {
    HexMeshReport r = check_hex_mesh(cube, {Hex{0, 1, 3, 2, 4, 5, 7, 8}}, 8);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "hexahedron 1: vertex index 9 out of range 1..8"));
    HexMeshReport r2 = check_hex_mesh(cube, {Hex{-1, 1, 3, 2, 4, 5, 7, 6}}, 8);
    CHECK(mentions(r2, "hexahedron 1: vertex index 0 out of range 1..8"));
  }
  SUBCASE("an unused interior vertex") {
    HexMeshReport r = check_hex_mesh(cube, {cube_hex}, 9);
    CHECK_FALSE(r.valid);
    REQUIRE(r.failures.size() == 1);
    CHECK(r.failures[0] == "interior vertex 9 is in no hexahedron");
  }
  SUBCASE("fewer vertices than the boundary") {
    HexMeshReport r = check_hex_mesh(cube, {cube_hex}, 7);
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "the mesh has 7 vertices, fewer than the boundary's 8"));
  }
  SUBCASE("a face in one hexahedron that is not a boundary quad") {
    // The cube cut into two stacked hexahedra: their side faces are not
    // the cube's quads (which are in no hexahedron).
    const Hex lower{0, 1, 3, 2, 8, 9, 11, 10}, upper{8, 9, 11, 10, 4, 5, 7, 6};
    HexMeshReport r = check_hex_mesh(cube, {lower, upper}, 12);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "face (1 2 10 9) of hexahedron 1 lies in one hexahedron but is not a "
                      "boundary quad"));
    CHECK(mentions(r, "boundary quad 3 (1 2 6 5) is in no hexahedron"));
  }
  SUBCASE("a face with a boundary quad's vertices as another 4-cycle") {
    // The cube with its bottom corners 3 and 4 swapped.
    HexMeshReport r = check_hex_mesh(cube, {Hex{0, 1, 2, 3, 4, 5, 7, 6}}, 8);
    INFO(all_failures(r));
    CHECK_FALSE(r.valid);
    CHECK(mentions(r, "has the vertices of boundary quad 1 but is another 4-cycle"));
  }
  SUBCASE("the failure list is capped") {
    const Hex lower{0, 1, 3, 2, 8, 9, 11, 10}, upper{8, 9, 11, 10, 4, 5, 7, 6};
    HexMeshReport r = check_hex_mesh(cube, {lower, upper}, 12, 2);
    CHECK_FALSE(r.valid);
    REQUIRE(r.failures.size() == 3);
    CHECK(r.failures[2] == "... (more failures)");
  }
}

TEST_CASE("check_hex_mesh: the same report as the reference on random corruptions") {
  std::vector<Sample> samples;
  for (const char* name :
       {"cube", "block_2x1x1", "block_3x1x1", "block_2x2x1", "block_2x2x2", "torus_ring"}) {
    MeshData g = grid(name);
    samples.push_back({name, boundary(name), g.hexes, static_cast<int>(g.points.size())});
  }
  samples.push_back(block(3, 2, 2));
  samples.push_back(block(3, 3, 3));
  samples.push_back(pillowed(block(3, 3, 3), 13));  // the centre hexahedron
  samples.push_back(pillowed(samples[4], 0));       // a corner of the 2x2x2 block
  // Each also mirrored (every hexahedron's top and bottom swapped).
  for (std::size_t i = 0, n = samples.size(); i < n; ++i) {
    Sample m = samples[i];
    for (auto& h : m.hexes) std::rotate(h.begin(), h.begin() + 4, h.end());
    m.name += " mirrored";
    samples.push_back(m);
  }
  // Every kind of failure should come up.
  const std::vector<std::string> kinds = {
      // one hexahedron
      "out of range", "appears twice",
      // two hexahedra
      "that are not an edge of both", "share 3 vertices", "share 8 vertices",
      "4 vertices that are not a face of both", "not the same 4-cycle",
      // faces
      "hexahedra (", "lies in two hexahedra", "(the mesh is not oriented)",
      "is a different 4-cycle in each", "is not a boundary quad", "but is another 4-cycle",
      "is in no hexahedron", "not oriented alike",
      // vertices, and the whole
      "interior vertex", "fewer than the boundary's", "the mesh has no hexahedra",
      "... (more failures)"};
  std::vector<int> met(kinds.size(), 0);
  std::mt19937 rng(20240);
  const std::size_t caps[] = {0, 1, 2, 5, 50, 1000000};
  int trials = 0, invalid = 0;
  for (const Sample& s : samples) {
    CAPTURE(s.name);
    REQUIRE(reference::check_hex_mesh(s.boundary, s.hexes, s.nv).valid);
    check_same_report(check_hex_mesh(s.boundary, s.hexes, s.nv),
                      reference::check_hex_mesh(s.boundary, s.hexes, s.nv));
    for (int t = 0; t < 400; ++t) {
      CAPTURE(t);
      std::vector<Hex> hexes = s.hexes;
      int nv = s.nv;
      for (int c = 1 + static_cast<int>(rng() % 3); c > 0; --c) corrupt(&hexes, &nv, rng);
      const std::size_t cap = caps[rng() % 6];
      const HexMeshReport ref = reference::check_hex_mesh(s.boundary, hexes, nv, cap);
      check_same_report(check_hex_mesh(s.boundary, hexes, nv, cap), ref);
      ++trials;
      invalid += !ref.valid;
      for (const auto& f : ref.failures)
        for (std::size_t k = 0; k < kinds.size(); ++k)
          met[k] += f.find(kinds[k]) != std::string::npos;
    }
  }
  MESSAGE(trials << " corrupted meshes, " << invalid << " invalid");
  CHECK(invalid > trials / 2);
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    CAPTURE(kinds[k]);
    CHECK(met[k] > 0);
  }
}
