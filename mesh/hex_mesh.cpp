// hexcp — mesh core: validation of combinatorial hexahedral meshes.
//
// In about linear time and linear memory: an index of the hexahedra at each
// vertex (offsets into one flat array) gives each hexahedron the later ones
// that meet it in a vertex other than its busiest one (so that a vertex in
// very many hexahedra, the apex of a construction, makes no quadratic
// number of pairs), and each vertex the faces and edges whose smallest
// label it is. Faces are grouped vertex by vertex, in the order of their
// sorted labels: the failures come in the order a map from sorted labels
// to faces gave them.
#include "mesh/hex_mesh.hpp"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <span>
#include <sstream>
#include <tuple>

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

/// Face f of h as the cycle of its labels (hex_faces(h)[f]).
Quad face_of(const Hex& h, int f) {
  const auto& c = cube::faces[f];
  return {h[c[0]], h[c[1]], h[c[2]], h[c[3]]};
}

/// The local index of label v in h (8 if none).
int index_in(const Hex& h, int v) {
  return static_cast<int>(std::find(h.begin(), h.end(), v) - h.begin());
}

/// At each corner of the cube: the 3 faces through it and the 3 corners
/// joined to it by an edge.
struct CornerTables {
  std::array<std::array<int, 3>, 8> faces{}, neighbours{};
};

constexpr CornerTables make_corner_tables() {
  CornerTables t;
  std::array<int, 8> nf{}, nn{};
  for (int f = 0; f < 6; ++f)
    for (int c : cube::faces[f]) t.faces[c][nf[c]++] = f;
  for (auto [a, b] : cube::edges) {
    t.neighbours[a][nn[a]++] = b;
    t.neighbours[b][nn[b]++] = a;
  }
  return t;
}
inline constexpr CornerTables corner = make_corner_tables();

}  // namespace

std::vector<Quad> hex_faces(const Hex& h) {
  std::vector<Quad> f;
  for (int i = 0; i < 6; ++i) f.push_back(face_of(h, i));
  return f;
}

std::vector<std::array<int, 2>> hex_edges(const std::vector<Hex>& hexes) {
  std::vector<std::array<int, 2>> e;
  e.reserve(12 * hexes.size());
  for (auto& h : hexes)
    for (auto [a, b] : cube::edges) e.push_back({std::min(h[a], h[b]), std::max(h[a], h[b])});
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  return e;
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

/// The good hexahedra at each vertex, in increasing order: offsets into
/// one flat array.
class VertexHexes {
 public:
  VertexHexes(const std::vector<Hex>& hexes, const std::vector<char>& good, int num_vertices);
  int num_vertices() const { return static_cast<int>(start_.size()) - 1; }
  std::span<const int> of(int v) const {
    return {hex_.data() + start_[v], hex_.data() + start_[v + 1]};
  }

 private:
  std::vector<std::size_t> start_;
  std::vector<int> hex_;
};

VertexHexes::VertexHexes(const std::vector<Hex>& hexes, const std::vector<char>& good,
                         int num_vertices)
    : start_(std::max(num_vertices, 0) + 1, 0) {
  const int nh = static_cast<int>(hexes.size());
  for (int h = 0; h < nh; ++h)
    if (good[h])
      for (int v : hexes[h]) ++start_[v + 1];
  for (std::size_t v = 1; v < start_.size(); ++v) start_[v] += start_[v - 1];
  hex_.resize(start_.back());
  std::vector<std::size_t> next(start_.begin(), start_.end() - 1);
  for (int h = 0; h < nh; ++h)
    if (good[h])
      for (int v : hexes[h]) hex_[next[v]++] = h;
}

/// The face of the cube whose corners are the local indices in `mask`
/// (bit i for corner i), or -1.
int cube_face_of(unsigned mask) {
  for (int f = 0; f < 6; ++f) {
    unsigned m = 0;
    for (int c : cube::faces[f]) m |= 1u << c;
    if (m == mask) return f;
  }
  return -1;
}

unsigned corner_mask(std::span<const int> loc) {
  unsigned m = 0;
  for (int i : loc) m |= 1u << i;
  return m;
}

/// Hexahedra h and g share the vertices at local indices loc (in h,
/// increasing) and loc_g (in g): nothing, a vertex, an edge of both, or a
/// face of both with the same 4-cycle.
void check_pair(const std::vector<Hex>& hexes, int h, int g, std::span<const int> loc,
                std::span<const int> loc_g, Failures& fail) {
  const size_t s = loc.size();
  auto who = [&] { return hex_name(h) + " and " + hex_name(g); };
  if (s == 1) return;
  if (s == 2) {
    const bool e1 = cube::kind[loc[0]][loc[1]] == cube::PairKind::Edge;
    const bool e2 = cube::kind[loc_g[0]][loc_g[1]] == cube::PairKind::Edge;
    if (!e1 || !e2)
      fail(who() + " share vertices " + std::to_string(hexes[h][loc[0]] + 1) + " and " +
           std::to_string(hexes[h][loc[1]] + 1) + " that are not an edge of both");
    return;
  }
  if (s == 4) {
    const int fh = cube_face_of(corner_mask(loc)), fg = cube_face_of(corner_mask(loc_g));
    if (fh < 0 || fg < 0) {
      fail(who() + " share 4 vertices that are not a face of both");
      return;
    }
    const Quad qh = face_of(hexes[h], fh), qg = face_of(hexes[g], fg);
    if (same_cycle(qh, qg) == 0)
      fail(who() + " share the vertices of a face but not the same 4-cycle: " + quad_str(qh) +
           " vs " + quad_str(qg));
    return;
  }
  fail(who() + " share " + std::to_string(s) + " vertices, which is not a vertex, an edge " +
       "or a face of both");
}

/// The later hexahedra that h meets in a vertex other than `skip`, its
/// vertex in the most hexahedra (any one that meets h in two vertices or
/// more is among them, and a vertex in very many hexahedra costs nothing
/// here): (other hexahedron << 3 | local index in h), sorted. Returns skip.
int shared_with_later(const std::vector<Hex>& hexes, const VertexHexes& at, int h,
                      std::vector<std::uint64_t>* shared) {
  int skip = 0;
  for (int i = 1; i < 8; ++i)
    if (at.of(hexes[h][i]).size() > at.of(hexes[h][skip]).size()) skip = i;
  shared->clear();
  for (int i = 0; i < 8; ++i) {
    if (i == skip) continue;
    const std::span<const int> gs = at.of(hexes[h][i]);
    for (auto it = std::upper_bound(gs.begin(), gs.end(), h); it != gs.end(); ++it)
      shared->push_back(static_cast<std::uint64_t>(*it) << 3 | static_cast<unsigned>(i));
  }
  std::sort(shared->begin(), shared->end());
  return skip;
}

/// Pairwise compatibility, through the vertex -> hexahedra index: each pair
/// (h < g) that shares two vertices or more once, by h and then g.
void check_pairs(const std::vector<Hex>& hexes, const std::vector<char>& good,
                 const VertexHexes& at, Failures& fail) {
  const int nh = static_cast<int>(hexes.size());
  std::vector<std::uint64_t> shared;
  for (int h = 0; h < nh; ++h) {
    if (!good[h]) continue;
    const int skip = shared_with_later(hexes, at, h, &shared);
    for (std::size_t a = 0, b = 0; a < shared.size(); a = b) {
      const int g = static_cast<int>(shared[a] >> 3);
      std::array<int, 8> loc{}, loc_g{};  // g meets h in at most its 8 distinct vertices
      int s = 0;
      for (b = a; b < shared.size() && static_cast<int>(shared[b] >> 3) == g; ++b)
        loc[s++] = static_cast<int>(shared[b] & 7);
      if (index_in(hexes[g], hexes[h][skip]) < 8) {  // insert skip in order
        int j = s++;
        for (; j > 0 && loc[j - 1] > skip; --j) loc[j] = loc[j - 1];
        loc[j] = skip;
      }
      if (s == 1) continue;
      for (int j = 0; j < s; ++j) loc_g[j] = index_in(hexes[g], hexes[h][loc[j]]);
      check_pair(hexes, h, g, {loc.data(), static_cast<size_t>(s)},
                 {loc_g.data(), static_cast<size_t>(s)}, fail);
    }
  }
}

struct FaceUse {
  int hex;
  Quad cycle;
};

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

/// The boundary's quads by their sorted labels. A key finds the last quad
/// with it (as a map filled in quad order keeps), and marks every quad with
/// it as covered by a hexahedron.
class BoundaryKeys {
 public:
  explicit BoundaryKeys(const QuadMesh& boundary) : covered_(boundary.num_quads(), 0) {
    for (int q = 0; q < boundary.num_quads(); ++q)
      keys_.push_back({sorted_key(boundary.quads()[q]), q});
    std::sort(keys_.begin(), keys_.end());
  }
  /// The boundary quad with sorted labels k, or -1.
  int find(const Key& k) {
    auto by_key = [](const std::pair<Key, int>& e, const Key& x) { return e.first < x; };
    auto lo = std::lower_bound(keys_.begin(), keys_.end(), k, by_key), hi = lo;
    for (; hi != keys_.end() && hi->first == k; ++hi) covered_[hi->second] = 1;
    return lo == hi ? -1 : std::prev(hi)->second;
  }
  bool covered(int q) const { return covered_[q]; }

 private:
  std::vector<std::pair<Key, int>> keys_;  // sorted
  std::vector<char> covered_;              // per quad
};

/// The faces of one set of sorted labels (bq: the boundary quad with them,
/// or -1): one hexahedron (a boundary quad, counted in `with` or `against`
/// the boundary's direction) or two (opposite directions).
void check_face(const QuadMesh& boundary, const std::vector<FaceUse>& uses, int bq, int* with,
                int* against, Failures& fail) {
  if (uses.size() > 2) {
    std::string s = "face " + quad_str(uses[0].cycle) + " lies in " +
                    std::to_string(uses.size()) + " hexahedra (";
    for (size_t i = 0; i < uses.size(); ++i)
      s += (i ? ", " : "") + std::to_string(uses[i].hex + 1);
    fail(s + ")");
  } else if (uses.size() == 2) {
    check_interior_face(uses, bq >= 0, bq, fail);
  } else if (bq < 0) {
    fail("face " + quad_str(uses[0].cycle) + " of " + hex_name(uses[0].hex) +
         " lies in one hexahedron but is not a boundary quad");
  } else if (int d = same_cycle(uses[0].cycle, boundary.quads()[bq]); d == 0) {
    fail("face " + quad_str(uses[0].cycle) + " of " + hex_name(uses[0].hex) +
         " has the vertices of boundary quad " + std::to_string(bq + 1) +
         " but is another 4-cycle");
  } else {
    ++(d == 1 ? *with : *against);
  }
}

/// A face of a hexahedron at its smallest label: the other three labels
/// (sorted), the hexahedron, and the face's index in it.
struct FaceAt {
  std::array<int, 3> rest;
  int hex, face;
  bool operator<(const FaceAt& o) const { return std::tie(rest, hex) < std::tie(o.rest, o.hex); }
};

/// The faces of the good hexahedra whose smallest label is a, by their
/// sorted labels and then by hexahedron.
void faces_at(const std::vector<Hex>& hexes, const VertexHexes& at, int a,
              std::vector<FaceAt>* out) {
  out->clear();
  for (int g : at.of(a))
    for (int f : corner.faces[index_in(hexes[g], a)]) {
      const Quad q = face_of(hexes[g], f);
      if (std::min({q[0], q[1], q[2], q[3]}) < a) continue;
      FaceAt u{{}, g, f};
      int n = 0;
      for (int v : q)
        if (v != a) u.rest[n++] = v;
      std::sort(u.rest.begin(), u.rest.end());
      out->push_back(u);
    }
  std::sort(out->begin(), out->end());
}

/// Faces: each in one hexahedron (a boundary quad, in the boundary's
/// direction or every one against it) or two (opposite directions); every
/// boundary quad covered. Sets r->mirrored and r->faces.
void check_faces(const QuadMesh& boundary, const std::vector<Hex>& hexes, const VertexHexes& at,
                 HexMeshReport* r, Failures& fail) {
  BoundaryKeys bquad(boundary);
  std::vector<FaceAt> here;
  std::vector<FaceUse> uses;
  int with = 0, against = 0;
  for (int a = 0; a < at.num_vertices(); ++a) {
    faces_at(hexes, at, a, &here);
    for (std::size_t i = 0, j = 0; i < here.size(); i = j) {
      uses.clear();
      for (j = i; j < here.size() && here[j].rest == here[i].rest; ++j)
        uses.push_back({here[j].hex, face_of(hexes[here[j].hex], here[j].face)});
      const auto& k = here[i].rest;
      check_face(boundary, uses, bquad.find({a, k[0], k[1], k[2]}), &with, &against, fail);
      r->faces++;
    }
  }
  for (int q = 0; q < boundary.num_quads(); ++q)
    if (!bquad.covered(q))
      fail("boundary quad " + std::to_string(q + 1) + " " + quad_str(boundary.quads()[q]) +
           " is in no hexahedron");
  if (with && against)
    fail("the hexahedra are not oriented alike: " + std::to_string(with) +
         " boundary faces run with the boundary and " + std::to_string(against) + " against it");
  r->mirrored = against > 0 && with == 0;
}

/// Distinct edges of the good hexahedra, each counted at its smaller end.
long count_edges(const std::vector<Hex>& hexes, const VertexHexes& at) {
  std::vector<int> seen(at.num_vertices(), -1);  // seen[b]: the last a that counted (a, b)
  long n = 0;
  for (int a = 0; a < at.num_vertices(); ++a)
    for (int g : at.of(a))
      for (int c : corner.neighbours[index_in(hexes[g], a)])
        if (const int b = hexes[g][c]; b > a && seen[b] != a) {
          seen[b] = a;
          ++n;
        }
  return n;
}

/// Vertex and edge counts and the Euler characteristic (after r->faces);
/// an interior vertex in no hexahedron is a failure.
void count_cells(const std::vector<Hex>& hexes, const VertexHexes& at, int nb, HexMeshReport* r,
                 Failures& fail) {
  for (int v = 0; v < at.num_vertices(); ++v) {
    if (!at.of(v).empty()) {
      r->vertices++;
      if (v >= nb) r->interior_vertices++;
    } else if (v >= nb) {
      fail("interior vertex " + std::to_string(v + 1) + " is in no hexahedron");
    }
  }
  r->edges = count_edges(hexes, at);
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
  const VertexHexes at(hexes, good, num_vertices);
  check_pairs(hexes, good, at, fail);
  check_faces(boundary, hexes, at, &r, fail);
  count_cells(hexes, at, nb, &r, fail);
  if (nh == 0) fail("the mesh has no hexahedra");
  r.valid = r.failures.empty();
  return r;
}

}  // namespace hexcp
