// hexcp — symmetry: SiblingDominance.
#include "symmetry/sibling_dominance.hpp"

#include <algorithm>
#include <cstdint>

#include "symmetry/automorphisms.hpp"

namespace hexcp::sym {

namespace {

/// VTK order: the 6 faces of a hexahedron.
constexpr int kFaces[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4},
                              {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

/// The corner of h joined by an edge to corner p off the face holding p
/// whose vertex set is `face`.
int off_face_neighbour(const Hex& h, int p, const int face[4]) {
  const int q = p & 3, top = p & 4;
  const int nbr[3] = {top | ((q + 1) & 3), top | ((q + 3) & 3), p ^ 4};
  for (int n : nbr)
    if (std::find(face, face + 4, h[n]) == face + 4) return h[n];
  return -1;
}

/// The faces of the node's hexahedra, sorted by key: (key, hexahedron).
using FaceIndex = std::vector<std::pair<std::uint64_t, int>>;

/// One test: the renaming built for one automorphism, with an undo trail.
/// Reused by the tests of one thread (its vectors keep their capacity).
class Matcher {
 public:
  void prepare(const std::vector<Hex>& hexes, int nb, int labels) {
    hexes_ = &hexes;
    nb_ = nb;
    faces_.clear();
    for (int j = 0; j < static_cast<int>(hexes.size()); ++j) {
      const Hex& h = hexes[j];
      for (const auto& f : kFaces) faces_.push_back({quad_key(h[f[0]], h[f[1]], h[f[2]], h[f[3]]), j});
    }
    std::sort(faces_.begin(), faces_.end());
    sigma_.assign(labels, -1);
    inverse_.assign(labels, -1);
    taken_.assign(hexes.size(), 0);
    trail_.clear();
  }

  /// The renaming of g alone: boundary labels by g, nothing else.
  void reset(const std::vector<int>& g) {
    undo_to(0);
    std::fill(taken_.begin(), taken_.end(), 0);
    for (int b = 0; b < nb_; ++b) {
      sigma_[b] = g[b];
      inverse_[g[b]] = b;
    }
  }

  /// Maps hexahedron h (corners < 0 free; v0..v3 fixed and mapped) onto
  /// the untaken hexahedron on the image of its glued quad; false on a
  /// contradiction (the renaming may be partly extended: undo_to).
  bool map(const Hex& h, int* image_index) {
    int face[4];
    for (int i = 0; i < 4; ++i) {
      if (h[i] < 0 || h[i] >= static_cast<int>(sigma_.size()) || sigma_[h[i]] < 0) return false;
      face[i] = sigma_[h[i]];
    }
    const int t = untaken_on(face);
    if (t < 0) return false;
    const Hex& img = (*hexes_)[t];
    for (int i = 0; i < 4; ++i) {
      if (h[i + 4] < 0) continue;
      const int p = static_cast<int>(std::find(img.begin(), img.end(), face[i]) - img.begin());
      if (p == 8 || !bind(h[i + 4], off_face_neighbour(img, p, face))) return false;
    }
    *image_index = t;
    return true;
  }
  /// Whether sibling s (its fixed corners and corner pos = one of its
  /// values) maps onto the untaken hexahedron on the image of its glued
  /// quad. Leaves the renaming as it was.
  bool sibling_maps(const ExploredSiblings& s) {
    Hex fixed = s.corners;
    fixed[s.pos] = -1;
    const std::size_t m = mark();
    int t = -1;
    bool found = false;
    if (map(fixed, &t)) {
      const Hex& img = (*hexes_)[t];
      int face[4];
      for (int i = 0; i < 4; ++i) face[i] = sigma_[s.corners[i]];
      const int p = static_cast<int>(std::find(img.begin(), img.end(), face[s.pos - 4]) - img.begin());
      const int w = p == 8 ? -1 : off_face_neighbour(img, p, face);
      for (int c : s.values)
        if (can_bind(c, w)) {
          found = true;
          break;
        }
    }
    undo_to(m);
    return found;
  }
  void take(int t) { taken_[t] = 1; }
  std::size_t mark() const { return trail_.size(); }
  /// Forgets the interior labels bound since mark m.
  void undo_to(std::size_t m) {
    while (trail_.size() > m) {
      const int u = trail_.back();
      trail_.pop_back();
      inverse_[sigma_[u]] = -1;
      sigma_[u] = -1;
    }
  }

  std::vector<const ExploredSiblings*> siblings;  ///< scratch of the caller

 private:
  const std::vector<Hex>* hexes_ = nullptr;
  int nb_ = 0;
  FaceIndex faces_;
  std::vector<int> sigma_, inverse_, trail_;
  std::vector<char> taken_;

  int untaken_on(const int face[4]) const {
    const std::uint64_t key = quad_key(face[0], face[1], face[2], face[3]);
    auto it = std::lower_bound(faces_.begin(), faces_.end(), std::pair<std::uint64_t, int>{key, -1});
    for (; it != faces_.end() && it->first == key; ++it)
      if (!taken_[it->second]) return it->second;
    return -1;
  }
  /// Whether sigma(u) = w is possible: boundary labels are mapped already
  /// (by g), interior labels go one-to-one onto interior labels.
  bool can_bind(int u, int w) const {
    const int n = static_cast<int>(sigma_.size());
    if (w < 0 || u >= n || w >= n) return false;
    if (sigma_[u] >= 0) return sigma_[u] == w;
    return u >= nb_ && w >= nb_ && inverse_[w] < 0;
  }
  /// sigma(u) = w if possible.
  bool bind(int u, int w) {
    if (!can_bind(u, w)) return false;
    if (sigma_[u] == w) return true;
    sigma_[u] = w;
    inverse_[w] = u;
    trail_.push_back(u);
    return true;
  }
};

}  // namespace

SiblingDominance::SiblingDominance(const QuadMesh& boundary) : nb_(boundary.num_vertices()) {
  for (const SurfaceMap& g : automorphisms(boundary)) {
    bool identity = true;
    for (int v = 0; v < nb_; ++v) identity = identity && g.image[v] == v;
    if (!identity) images_.push_back(std::vector<int>(g.image.begin(), g.image.begin() + nb_));
  }
}

bool SiblingDominance::dominated(const std::vector<Hex>& hexes, const ExploredSiblings* path) const {
  if (!path || images_.empty()) return false;
  thread_local Matcher m;
  std::vector<const ExploredSiblings*>& siblings = m.siblings;  // root first
  siblings.clear();
  int labels = nb_;
  for (const ExploredSiblings* s = path; s; s = s->parent.get()) {
    siblings.push_back(s);
    for (int c : s->values) labels = std::max(labels, c + 1);
  }
  std::reverse(siblings.begin(), siblings.end());
  for (const Hex& h : hexes)
    for (int v : h) labels = std::max(labels, v + 1);
  m.prepare(hexes, nb_, labels);
  for (const std::vector<int>& g : images_) {
    m.reset(g);
    int matched = 0;  // hexahedra 0..matched-1 have their images
    for (const ExploredSiblings* s : siblings) {
      int t = -1;
      for (; matched < s->hex; ++matched) {
        if (matched >= static_cast<int>(hexes.size()) || !m.map(hexes[matched], &t)) break;
        m.take(t);
      }
      if (matched < s->hex) break;  // g fails on the path's own hexahedra
      if (m.sibling_maps(*s)) return true;
    }
  }
  return false;
}

}  // namespace hexcp::sym
