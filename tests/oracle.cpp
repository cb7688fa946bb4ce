// hexcp tests — the brute-force oracle (see oracle.hpp for the definition
// it enumerates and why the search is complete).
#include "oracle.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <string>

namespace hexcp::oracle {

namespace {

using Key = std::array<int, 4>;  // a face's labels, sorted

// ---------------------------------------------------------------------------
// The cube, from the coordinates of its corners.

std::array<int, 3> vtk_corner(int k) { return {(k ^ (k >> 1)) & 1, (k >> 1) & 1, (k >> 2) & 1}; }

int corner_at(const std::array<int, 3>& p) {
  for (int k = 0; k < 8; ++k)
    if (vtk_corner(k) == p) return k;
  throw std::logic_error("oracle: no cube corner at these coordinates");
}

/// The four corners with coordinate `axis` equal to `side`, as a cycle
/// running counterclockwise seen from outside (normal (2 side - 1) e_axis).
std::array<int, 4> outward_face(int axis, int side) {
  std::vector<int> on;
  for (int k = 0; k < 8; ++k)
    if (vtk_corner(k)[axis] == side) on.push_back(k);
  const int sign = 2 * side - 1;
  auto turn = [&](int p, int q) {  // ((p - c) x (q - c)) . normal, doubled coordinates
    std::array<int, 3> u{}, w{};
    for (int i = 0; i < 3; ++i) {
      u[i] = i == axis ? 0 : 2 * vtk_corner(p)[i] - 1;
      w[i] = i == axis ? 0 : 2 * vtk_corner(q)[i] - 1;
    }
    const std::array<int, 3> c{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
                               u[0] * w[1] - u[1] * w[0]};
    return c[axis] * sign;
  };
  auto adjacent = [](int p, int q) {
    int d = 0;
    for (int i = 0; i < 3; ++i) d += vtk_corner(p)[i] != vtk_corner(q)[i];
    return d == 1;
  };
  std::array<int, 4> cycle{on[0], -1, -1, -1};
  for (int i = 1; i < 4; ++i)
    for (int q : on)
      if (adjacent(cycle[i - 1], q) && turn(cycle[i - 1], q) > 0) cycle[i] = q;
  return cycle;
}

/// The 24 rotations: signed permutation matrices of determinant +1, acting
/// on the corners' centred coordinates.
std::vector<std::array<int, 8>> cube_rotations() {
  std::vector<std::array<int, 8>> out;
  std::array<int, 3> axes{0, 1, 2};
  do {
    int inversions = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) inversions += axes[i] > axes[j];
    for (int signs = 0; signs < 8; ++signs) {
      int det = inversions % 2 ? -1 : 1;
      for (int i = 0; i < 3; ++i) det *= (signs >> i) & 1 ? -1 : 1;
      if (det != 1) continue;
      std::array<int, 8> r{};
      for (int k = 0; k < 8; ++k) {
        std::array<int, 3> p{};
        for (int i = 0; i < 3; ++i) {
          const int c = 2 * vtk_corner(k)[axes[i]] - 1;
          p[i] = (((signs >> i) & 1 ? -c : c) + 1) / 2;
        }
        r[k] = corner_at(p);
      }
      out.push_back(r);
    }
  } while (std::next_permutation(axes.begin(), axes.end()));
  return out;
}

Cube make_cube() {
  Cube c;
  for (int k = 0; k < 8; ++k) c.corner[k] = vtk_corner(k);
  // z = 0 first: the search puts the face it closes there.
  const int order[6][2] = {{2, 0}, {2, 1}, {1, 0}, {0, 1}, {1, 1}, {0, 0}};
  for (int f = 0; f < 6; ++f) c.faces[f] = outward_face(order[f][0], order[f][1]);
  int e = 0;
  for (int p = 0; p < 8; ++p)
    for (int q = p + 1; q < 8; ++q) {
      int d = 0;
      for (int i = 0; i < 3; ++i) d += c.corner[p][i] != c.corner[q][i];
      c.adjacent[p][q] = c.adjacent[q][p] = d == 1;
      if (d == 1) c.edges[e++] = {p, q};
    }
  for (int k = 0; k < 8; ++k) c.adjacent[k][k] = false;
  for (int f = 0; f < 6; ++f) {
    c.face_mask[f] = 0;
    for (int k : c.faces[f]) c.face_mask[f] |= 1u << k;
  }
  c.rotations = cube_rotations();
  return c;
}

// ---------------------------------------------------------------------------
// Faces, cycles and whole-hexahedron compatibility.

const Cube& kCube = cube();  // cube() builds it on first use, whatever the order

Quad face_of(const Hex& h, int f) {
  const auto& c = kCube.faces[f];
  return {h[c[0]], h[c[1]], h[c[2]], h[c[3]]};
}

Key key_of(const Quad& q) {
  Key k = q;
  std::sort(k.begin(), k.end());
  return k;
}

Quad reversed(const Quad& q) { return {q[0], q[3], q[2], q[1]}; }

/// b is the cycle a, in a's direction, from any start.
bool same_direction(const Quad& a, const Quad& b) {
  for (int r = 0; r < 4; ++r)
    if (a[0] == b[r] && a[1] == b[(r + 1) % 4] && a[2] == b[(r + 2) % 4] && a[3] == b[(r + 3) % 4])
      return true;
  return false;
}

bool is_cube_edge(int p, int q) { return kCube.adjacent[p][q]; }

/// The face of the cube whose corners are exactly these four, or -1.
int cube_face_on(std::array<int, 4> corners) {
  std::sort(corners.begin(), corners.end());
  for (int f = 0; f < 6; ++f) {
    Key k = kCube.faces[f];
    std::sort(k.begin(), k.end());
    if (k == corners) return f;
  }
  return -1;
}

/// Rule 1: the shared labels are nothing, one label, an edge of both, or
/// a face of both that is the same 4-cycle (in either direction).
bool compatible(const Hex& a, const Hex& b) {
  std::array<int, 8> in_a{}, in_b{};
  int shared = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      if (a[i] == b[j]) {
        if (shared == 4) return false;
        in_a[shared] = i;
        in_b[shared] = j;
        ++shared;
      }
  if (shared <= 1) return true;
  if (shared == 2) return is_cube_edge(in_a[0], in_a[1]) && is_cube_edge(in_b[0], in_b[1]);
  if (shared != 4) return false;
  const int fa = cube_face_on({in_a[0], in_a[1], in_a[2], in_a[3]});
  const int fb = cube_face_on({in_b[0], in_b[1], in_b[2], in_b[3]});
  if (fa < 0 || fb < 0) return false;
  const Quad qa = face_of(a, fa), qb = face_of(b, fb);
  return same_direction(qa, qb) || same_direction(qa, reversed(qb));
}

/// Some face of the cube has every corner of the bit set `corners`.
bool on_one_face(unsigned corners) {
  for (unsigned f : kCube.face_mask)
    if ((corners & ~f) == 0) return true;
  return false;
}

/// A necessary condition for rule 1 between g and any completion of the
/// partial tuple t (corners with set[k]): the labels shared so far are
/// part of a vertex, an edge or a face of both with the same cycle, so
/// there are at most 4, they lie in one face of each, and two of them are
/// joined by an edge in t iff they are in g.
bool partly_compatible(const Hex& t, const std::array<char, 8>& set, const Hex& g) {
  std::array<int, 8> in_t{}, in_g{};
  unsigned mask_t = 0, mask_g = 0;
  int shared = 0;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; set[i] && j < 8; ++j)
      if (t[i] == g[j]) {
        if (shared == 4) return false;
        in_t[shared] = i;
        in_g[shared++] = j;
        mask_t |= 1u << i;
        mask_g |= 1u << j;
      }
  if (shared <= 1) return true;
  if (!on_one_face(mask_t) || !on_one_face(mask_g)) return false;
  for (int a = 0; a < shared; ++a)
    for (int b = a + 1; b < shared; ++b)
      if (is_cube_edge(in_t[a], in_t[b]) != is_cube_edge(in_g[a], in_g[b])) return false;
  return true;
}

bool distinct_in_range(const Hex& h, int n) {
  for (int i = 0; i < 8; ++i) {
    if (h[i] < 0 || h[i] >= n) return false;
    for (int j = i + 1; j < 8; ++j)
      if (h[i] == h[j]) return false;
  }
  return true;
}

}  // namespace

const Cube& cube() {
  static const Cube c = make_cube();
  return c;
}

// ---------------------------------------------------------------------------
// The search.

struct Oracle::State {
  struct FaceUse {
    int count = 0;
    Quad cycle{};  ///< as a face of the first hexahedron that has it
  };
  Mesh hexes;
  std::map<Key, FaceUse> faces;  ///< faces of placed hexahedra that are not boundary quads
  std::vector<char> covered;     ///< boundary quad in a placed hexahedron
  std::vector<std::vector<int>> hexes_at;  ///< per label: the placed hexahedra that have it
};

/// A tuple under construction: which corners have a label yet.
struct Oracle::Tuple {
  Hex t{};
  std::array<char, 8> set{};
};

Oracle::Oracle(const QuadMesh& boundary, Bounds bounds, Options options)
    : boundary_(&boundary), bounds_(bounds), options_(options), nb_(boundary.num_vertices()) {
  if (bounds.max_hexes < 0 || bounds.max_interior < 0)
    throw std::invalid_argument("oracle: negative bounds");
  n_ = nb_ + bounds.max_interior;
  quads_at_.resize(nb_);
  for (int q = 0; q < boundary.num_quads(); ++q) {
    boundary_key_[key_of(boundary.quads()[q])] = q;
    for (int v : boundary.quads()[q]) quads_at_[v].push_back(q);
  }
}

/// Rule 2 for one face of a new hexahedron: a boundary quad not yet in a
/// hexahedron, in its direction; or a face in at most one placed
/// hexahedron, traversed the other way.
bool Oracle::face_allowed(const State& s, const Quad& q) const {
  const Key k = key_of(q);
  if (auto b = boundary_key_.find(k); b != boundary_key_.end())
    return !s.covered[b->second] && same_direction(q, boundary_->quads()[b->second]);
  auto u = s.faces.find(k);
  return u == s.faces.end() ||
         (u->second.count < 2 && same_direction(q, reversed(u->second.cycle)));
}

/// Rule 1 against the hexahedron B_q that boundary quad q will lie in
/// (pruned search only). B_q has q as a face, so a hexahedron t != B_q
/// shares with it at least t's labels on q; that must be part of a vertex,
/// an edge or a face of both. Three labels of q, or two opposite ones, lie
/// in no face of B_q but q, and t cannot have q (a boundary quad lies in
/// one hexahedron): so t shares with q at most one label, or an edge of q
/// that is an edge of t, or all of q as a face of t in q's direction
/// (t is B_q). On a partial tuple: every pair of labels of q set in t is
/// an edge of t if it is an edge of q, a face diagonal of t if it is a
/// diagonal of q, and they lie in one face of t.
bool Oracle::future_boundary_allowed(const Tuple& x, int q) const {
  const Quad& quad = boundary_->quads()[q];
  std::array<int, 4> corner{};  // corner of t carrying quad[i], or -1
  int shared = 0;
  for (int i = 0; i < 4; ++i) {
    corner[i] = -1;
    for (int k = 0; k < 8; ++k)
      if (x.set[k] && x.t[k] == quad[i]) corner[i] = k;
    shared += corner[i] >= 0;
  }
  if (shared <= 1) return true;
  unsigned on = 0;
  for (int i = 0; i < 4; ++i)
    if (corner[i] >= 0) on |= 1u << corner[i];
  if (!on_one_face(on)) return false;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j)
      if (corner[i] >= 0 && corner[j] >= 0 && is_cube_edge(corner[i], corner[j]) != (j - i != 2))
        return false;
  const bool complete = std::all_of(x.set.begin(), x.set.end(), [](char c) { return c != 0; });
  if (!complete) return true;
  if (shared == 2) return (corner[0] < 0 || corner[2] < 0) && (corner[1] < 0 || corner[3] < 0);
  if (shared == 3) return false;
  const int f = cube_face_on(corner);
  return f >= 0 && same_direction(face_of(x.t, f), quad);
}

/// The checks on a tuple whose corner k was just set (pruned search):
/// rule 1 on the labels set so far against every placed hexahedron and
/// every boundary quad's future hexahedron, rule 2 on its completed faces.
bool Oracle::early_allowed(const State& s, const Tuple& x, int k) const {
  // The labels shared with a hexahedron without x.t[k] are those it had.
  for (int g : s.hexes_at[x.t[k]])
    if (!partly_compatible(x.t, x.set, s.hexes[g])) return false;
  if (x.t[k] < nb_)
    for (int q : quads_at_[x.t[k]])
      if (!future_boundary_allowed(x, q)) return false;
  for (int f = 0; f < 6; ++f) {
    const auto& c = kCube.faces[f];
    const bool has_k = c[0] == k || c[1] == k || c[2] == k || c[3] == k;
    if (has_k && x.set[c[0]] && x.set[c[1]] && x.set[c[2]] && x.set[c[3]] &&
        !face_allowed(s, face_of(x.t, f)))
      return false;
  }
  return true;
}

/// A complete new hexahedron: rules 1 and 2 against the placed ones (and,
/// pruned, against the boundary quads' future hexahedra).
bool Oracle::admissible(const State& s, const Hex& t) const {
  for (const Hex& g : s.hexes)
    if (!compatible(t, g)) return false;
  for (int f = 0; f < 6; ++f)
    if (!face_allowed(s, face_of(t, f))) return false;
  if (options_.pruned) {
    Tuple x{t, {1, 1, 1, 1, 1, 1, 1, 1}};
    for (int q = 0; q < boundary_->num_quads(); ++q)
      if (!future_boundary_allowed(x, q)) return false;
  }
  return true;
}

void Oracle::place(State& s, const Hex& t) const {
  for (int v : t) s.hexes_at[v].push_back(static_cast<int>(s.hexes.size()));
  s.hexes.push_back(t);
  for (int f = 0; f < 6; ++f) {
    const Quad q = face_of(t, f);
    const Key k = key_of(q);
    if (auto b = boundary_key_.find(k); b != boundary_key_.end()) {
      s.covered[b->second] = 1;
    } else {
      auto& use = s.faces[k];
      if (use.count++ == 0) use.cycle = q;
    }
  }
}

void Oracle::unplace(State& s) const {
  const Hex t = s.hexes.back();
  s.hexes.pop_back();
  for (int v : t) s.hexes_at[v].pop_back();
  for (int f = 0; f < 6; ++f) {
    const Key k = key_of(face_of(t, f));
    if (auto b = boundary_key_.find(k); b != boundary_key_.end()) {
      s.covered[b->second] = 0;
    } else if (--s.faces[k].count == 0) {
      s.faces.erase(k);
    }
  }
}

/// The outward cycles a new hexahedron may close: uncovered boundary quads
/// (in order), then the reversed open faces of placed hexahedra.
std::vector<Quad> Oracle::open_faces(const State& s) const {
  std::vector<Quad> open;
  for (int q = 0; q < boundary_->num_quads(); ++q)
    if (!s.covered[q]) open.push_back(boundary_->quads()[q]);
  for (const Hex& h : s.hexes)
    for (int f = 0; f < 6; ++f) {
      const Quad q = face_of(h, f);
      auto u = s.faces.find(key_of(q));
      if (u != s.faces.end() && u->second.count == 1) open.push_back(reversed(q));
    }
  return open;
}

bool Oracle::start(const Mesh& placed, State& s) const {
  s = State{};
  s.covered.assign(boundary_->num_quads(), 0);
  s.hexes_at.assign(n_, {});
  if (static_cast<int>(placed.size()) > bounds_.max_hexes) return false;
  for (const Hex& h : placed) {
    if (!distinct_in_range(h, n_) || !admissible(s, h)) return false;
    place(s, h);
  }
  return true;
}

void Oracle::require_no_detached_room(const State& s) const {
  const int open = static_cast<int>(open_faces(s).size());
  const int room = bounds_.max_hexes - static_cast<int>(s.hexes.size()) - (open + 5) / 6;
  if (n_ >= 12 && room >= 7)
    throw std::domain_error("oracle: H = " + std::to_string(bounds_.max_hexes) + " and " +
                            std::to_string(n_) +
                            " labels leave room for a detached closed component (7 hexahedra, "
                            "12 labels), which the search does not enumerate");
}

/// Every admissible hexahedron with outward face `need`, put on the cube's
/// z = 0 face (one tuple per hexahedron: a rotation takes any face, from
/// any start, there): the other four corners take every label not on the
/// tuple — or, with fresh labels in order, every label except the interior
/// ones used nowhere but the smallest of those.
std::vector<Hex> Oracle::candidates(const State& s, const Quad& need, Labels labels,
                                    size_t limit) const {
  Tuple x;
  const auto& f0 = kCube.faces[0];
  for (int i = 0; i < 4; ++i) {
    x.t[f0[i]] = need[i];
    x.set[f0[i]] = 1;
  }
  std::vector<int> free;
  for (int k = 0; k < 8; ++k)
    if (!x.set[k]) free.push_back(k);
  std::vector<Hex> out;
  std::function<bool(size_t)> fill = [&](size_t i) {  // false: the limit is reached
    if (i == free.size()) {
      if (admissible(s, x.t)) out.push_back(x.t);
      return out.size() < limit;
    }
    const int k = free[i];
    bool fresh_offered = false;
    for (int v = 0; v < n_; ++v) {
      bool on_tuple = false;
      for (int c = 0; c < 8; ++c) on_tuple |= x.set[c] && x.t[c] == v;
      if (on_tuple) continue;
      if (labels == Labels::FreshInOrder && v >= nb_ && s.hexes_at[v].empty()) {
        if (fresh_offered) continue;
        fresh_offered = true;
      }
      x.t[k] = v;
      x.set[k] = 1;
      const bool go_on = options_.pruned && !early_allowed(s, x, k) ? true : fill(i + 1);
      x.set[k] = 0;
      if (!go_on) return false;
    }
    return true;
  };
  fill(0);
  return out;
}

bool Oracle::extend(State& s, const MeshVisitor& visit, Labels labels) const {
  const std::vector<Quad> open = open_faces(s);
  if (open.empty()) {
    if (!is_valid_mesh(s.hexes))
      throw std::logic_error("oracle: the search closed a front on an invalid mesh");
    return visit(s.hexes);
  }
  const int left = bounds_.max_hexes - static_cast<int>(s.hexes.size());
  if (static_cast<int>(open.size()) > 6 * left) return true;
  // Any open face will do (each lies in exactly one more hexahedron of a
  // completion); pruned, the one with the fewest candidates.
  // A list is cut short once it is as long as the shortest so far.
  std::vector<Hex> branch = candidates(s, open.back(), labels, SIZE_MAX);
  for (size_t i = 1; options_.pruned && i < open.size() && branch.size() > 1; ++i) {
    std::vector<Hex> other = candidates(s, open[open.size() - 1 - i], labels, branch.size());
    if (other.size() < branch.size()) branch = std::move(other);
  }
  for (const Hex& t : branch) {
    place(s, t);
    const bool go_on = extend(s, visit, labels);
    unplace(s);
    if (!go_on) return false;
  }
  return true;
}

bool Oracle::for_each_mesh(const MeshVisitor& visit, Labels labels) const {
  return for_each_completion({}, visit, labels);
}

bool Oracle::for_each_completion(const Mesh& placed, const MeshVisitor& visit,
                                 Labels labels) const {
  State s;
  if (!start(placed, s)) return true;
  require_no_detached_room(s);
  return extend(s, visit, labels);
}

bool Oracle::for_each_slot_completion(const Mesh& placed, const PartialHex& slot,
                                      const SlotVisitor& visit) const {
  State s;
  if (!start(placed, s)) return true;
  // A slot hexahedron only lowers the room left (it closes at most 6 faces).
  require_no_detached_room(s);
  Hex t{};
  std::function<bool(int)> fill = [&](int k) -> bool {
    if (k == 8) {
      if (!distinct_in_range(t, n_) || !admissible(s, t)) return true;
      place(s, t);
      const Hex chosen = t;
      const bool go_on = extend(
          s, [&](const Mesh& m) { return visit(m, chosen); }, Labels::All);
      unplace(s);
      return go_on;
    }
    if (slot[k] >= 0) {
      t[k] = slot[k];
      return fill(k + 1);
    }
    for (int v = 0; v < n_; ++v) {
      if (std::find(t.begin(), t.begin() + k, v) != t.begin() + k ||
          std::find(slot.begin() + k, slot.end(), v) != slot.end())
        continue;
      t[k] = v;
      if (!fill(k + 1)) return false;
    }
    return true;
  };
  return fill(0);
}

std::array<std::set<int>, 8> Oracle::slot_support(const Mesh& placed,
                                                  const PartialHex& slot) const {
  std::array<std::set<int>, 8> support;
  for_each_slot_completion(placed, slot, [&](const Mesh&, const Hex& t) {
    for (int k = 0; k < 8; ++k) support[k].insert(t[k]);
    return true;
  });
  return support;
}

std::set<MeshKey> Oracle::meshes() const {
  std::set<MeshKey> out;
  for_each_mesh([&](const Mesh& m) {
    out.insert(canonical(m, nb_));
    return true;
  });
  return out;
}

bool Oracle::is_valid_mesh(const Mesh& m) const {
  if (static_cast<int>(m.size()) > bounds_.max_hexes) return false;
  for (size_t i = 0; i < m.size(); ++i) {
    if (!distinct_in_range(m[i], n_)) return false;
    for (size_t j = 0; j < i; ++j)
      if (!compatible(m[i], m[j])) return false;
  }
  std::map<Key, std::vector<Quad>> uses;
  for (const Hex& h : m)
    for (int f = 0; f < 6; ++f) uses[key_of(face_of(h, f))].push_back(face_of(h, f));
  for (const auto& [k, cycles] : uses) {
    auto b = boundary_key_.find(k);
    if (b != boundary_key_.end()) {
      if (cycles.size() != 1 || !same_direction(cycles[0], boundary_->quads()[b->second]))
        return false;
    } else if (cycles.size() != 2 || !same_direction(cycles[0], reversed(cycles[1]))) {
      return false;
    }
  }
  for (const auto& bq : boundary_->quads())
    if (!uses.count(key_of(bq))) return false;
  return true;
}

// ---------------------------------------------------------------------------
// Canonical forms.

namespace {

Hex smallest_rotation(const Hex& h) {
  Hex best = h;
  for (const auto& r : kCube.rotations) {
    Hex t{};
    for (int k = 0; k < 8; ++k) t[k] = h[r[k]];
    best = std::min(best, t);
  }
  return best;
}

/// What an interior label is, whatever its value: how many hexahedra
/// have it, then the boundary labels joined to it by an edge, then those
/// in a hexahedron with it.
std::vector<int> interior_signature(const Mesh& m, int nb, int u) {
  std::vector<int> count{0}, joined, mates;
  for (const Hex& h : m) {
    if (std::find(h.begin(), h.end(), u) == h.end()) continue;
    ++count[0];
    for (int v : h)
      if (v < nb) mates.push_back(v);
    for (const auto& e : kCube.edges) {
      if (h[e[0]] == u && h[e[1]] < nb) joined.push_back(h[e[1]]);
      if (h[e[1]] == u && h[e[0]] < nb) joined.push_back(h[e[0]]);
    }
  }
  std::sort(joined.begin(), joined.end());
  std::sort(mates.begin(), mates.end());
  count.push_back(-1);
  count.insert(count.end(), joined.begin(), joined.end());
  count.push_back(-1);
  count.insert(count.end(), mates.begin(), mates.end());
  return count;
}

}  // namespace

MeshKey canonical(const Mesh& m, int nb) {
  // Interior labels in the order of their signatures; the smallest form
  // over the orders that keep it (permutations within equal signatures).
  // Relabelling the mesh relabels the signatures' owners and nothing else,
  // so every labelling of one mesh yields the same set of forms.
  std::vector<std::pair<std::vector<int>, int>> interior;
  std::set<int> seen;
  for (const Hex& h : m)
    for (int v : h)
      if (v >= nb && seen.insert(v).second) interior.push_back({interior_signature(m, nb, v), v});
  std::sort(interior.begin(), interior.end());
  std::vector<size_t> group_start;  // first index of each run of equal signatures
  for (size_t i = 0; i < interior.size(); ++i)
    if (i == 0 || interior[i].first != interior[i - 1].first) group_start.push_back(i);
  group_start.push_back(interior.size());
  std::vector<int> order(interior.size());  // order[i]: the label that becomes nb + i
  for (size_t i = 0; i < interior.size(); ++i) order[i] = interior[i].second;
  MeshKey best;
  std::function<void(size_t)> permute = [&](size_t g) {
    if (g + 1 == group_start.size()) {
      std::map<int, int> to;
      for (size_t i = 0; i < order.size(); ++i) to[order[i]] = nb + static_cast<int>(i);
      MeshKey key;
      for (const Hex& h : m) {
        Hex t = h;
        for (int& v : t)
          if (v >= nb) v = to[v];
        key.push_back(smallest_rotation(t));
      }
      std::sort(key.begin(), key.end());
      if (best.empty() || key < best) best = key;
      return;
    }
    auto first = order.begin() + group_start[g], last = order.begin() + group_start[g + 1];
    std::sort(first, last);
    do permute(g + 1);
    while (std::next_permutation(first, last));
  };
  permute(0);
  return best;
}

// ---------------------------------------------------------------------------
// Invariants.

namespace {

int max_label(const Mesh& m) {
  int n = 0;
  for (const Hex& h : m)
    for (int v : h) n = std::max(n, v + 1);
  return n;
}

/// Union-find over 0..n-1.
struct Groups {
  std::vector<int> up;
  explicit Groups(int n) : up(n) { std::iota(up.begin(), up.end(), 0); }
  int find(int a) { return up[a] == a ? a : up[a] = find(up[a]); }
  void join(int a, int b) { up[find(a)] = find(b); }
  int count() {
    int c = 0;
    for (int i = 0; i < static_cast<int>(up.size()); ++i) c += find(i) == i;
    return c;
  }
};

}  // namespace

bool vertex_graph_bipartite(const Mesh& m) {
  const int n = max_label(m);
  std::vector<std::vector<int>> next(n);
  for (const Hex& h : m)
    for (const auto& e : kCube.edges) {
      next[h[e[0]]].push_back(h[e[1]]);
      next[h[e[1]]].push_back(h[e[0]]);
    }
  std::vector<int> colour(n, -1);
  for (int root = 0; root < n; ++root) {
    if (colour[root] >= 0) continue;
    colour[root] = 0;
    std::vector<int> todo{root};
    while (!todo.empty()) {
      const int v = todo.back();
      todo.pop_back();
      for (int w : next[v]) {
        if (colour[w] == colour[v]) return false;
        if (colour[w] < 0) {
          colour[w] = 1 - colour[v];
          todo.push_back(w);
        }
      }
    }
  }
  return true;
}

bool every_2cycle_even(const Mesh& m) {
  std::map<Key, int> quad_id;
  std::map<std::array<int, 2>, std::vector<int>> quads_at_edge;
  for (const Hex& h : m)
    for (int f = 0; f < 6; ++f) {
      const Quad q = face_of(h, f);
      auto [it, fresh] = quad_id.emplace(key_of(q), static_cast<int>(quad_id.size()));
      if (!fresh) continue;
      for (int i = 0; i < 4; ++i) {
        const int a = q[i], b = q[(i + 1) % 4];
        quads_at_edge[{std::min(a, b), std::max(a, b)}].push_back(it->second);
      }
    }
  const size_t words = (quad_id.size() + 63) / 64;
  using Row = std::vector<std::uint64_t>;
  auto lowest = [&](const Row& r) -> int {
    for (size_t w = 0; w < words; ++w)
      if (r[w]) return static_cast<int>(64 * w) + __builtin_ctzll(r[w]);
    return -1;
  };
  auto add = [&](Row& a, const Row& b) {
    for (size_t w = 0; w < words; ++w) a[w] ^= b[w];
  };
  std::map<int, Row> echelon;  // pivot -> reduced row
  auto reduce = [&](Row r) {
    for (int p = lowest(r); p >= 0 && echelon.count(p); p = lowest(r)) add(r, echelon[p]);
    return r;
  };
  for (const auto& [edge, quads] : quads_at_edge) {
    Row r(words, 0);
    for (int q : quads) r[q / 64] |= std::uint64_t{1} << (q % 64);
    r = reduce(r);
    if (lowest(r) >= 0) echelon[lowest(r)] = r;
  }
  Row ones(words, 0);
  for (size_t q = 0; q < quad_id.size(); ++q) ones[q / 64] |= std::uint64_t{1} << (q % 64);
  return lowest(reduce(ones)) < 0;
}

PinchReport pinches(const Mesh& m, int nb) {
  std::map<Key, std::vector<int>> hexes_at_face;
  for (int h = 0; h < static_cast<int>(m.size()); ++h)
    for (int f = 0; f < 6; ++f) hexes_at_face[key_of(face_of(m[h], f))].push_back(h);
  PinchReport r;
  for (int v = 0; v < max_label(m); ++v) {
    std::map<int, int> local;  // hexahedron -> index among those at v
    std::set<std::array<int, 2>> edges;
    for (int h = 0; h < static_cast<int>(m.size()); ++h)
      for (const auto& e : kCube.edges)
        if (m[h][e[0]] == v || m[h][e[1]] == v) {
          local.emplace(h, static_cast<int>(local.size()));
          edges.insert({std::min(m[h][e[0]], m[h][e[1]]), std::max(m[h][e[0]], m[h][e[1]])});
        }
    if (local.empty()) continue;
    Groups g(static_cast<int>(local.size()));
    int faces = 0;
    for (const auto& [k, hs] : hexes_at_face) {
      if (std::find(k.begin(), k.end(), v) == k.end()) continue;
      ++faces;
      for (int h : hs) g.join(local[h], local[hs[0]]);
    }
    const int euler = static_cast<int>(edges.size()) - faces + static_cast<int>(local.size());
    if (g.count() != 1 || euler != (v < nb ? 1 : 2)) r.vertices.push_back(v);
  }
  std::map<std::array<int, 2>, std::vector<int>> hexes_at_edge;
  for (int h = 0; h < static_cast<int>(m.size()); ++h)
    for (const auto& e : kCube.edges)
      hexes_at_edge[{std::min(m[h][e[0]], m[h][e[1]]), std::max(m[h][e[0]], m[h][e[1]])}].push_back(
          h);
  for (const auto& [e, hs] : hexes_at_edge) {
    Groups g(static_cast<int>(hs.size()));
    auto index = [&](int h) {
      return static_cast<int>(std::find(hs.begin(), hs.end(), h) - hs.begin());
    };
    for (const auto& [k, fh] : hexes_at_face) {
      if (fh.size() != 2) continue;
      const int a = index(fh[0]), b = index(fh[1]);
      if (a < static_cast<int>(hs.size()) && b < static_cast<int>(hs.size()) &&
          std::count(k.begin(), k.end(), e[0]) && std::count(k.begin(), k.end(), e[1]))
        g.join(a, b);
    }
    if (g.count() != 1) r.edges.push_back(e);
  }
  return r;
}

}  // namespace hexcp::oracle
