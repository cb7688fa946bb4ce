// hexcp — symmetry: SiblingDominance.
#include "symmetry/sibling_dominance.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>

#include "symmetry/automorphisms.hpp"

namespace hexcp::sym {

namespace {

/// VTK order: the 6 faces of a hexahedron.
constexpr int kFaces[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4},
                              {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

/// kAcross[f][k]: the corner joined by an edge to corner kFaces[f][k] and
/// not on face f (VTK order: v(i) and v(i+4) are joined, and the cycles
/// 0123 and 4567).
constexpr auto kAcross = [] {
  std::array<std::array<int, 4>, 6> a{};
  for (int f = 0; f < 6; ++f)
    for (int k = 0; k < 4; ++k) {
      const int p = kFaces[f][k], q = p & 3, top = p & 4;
      for (int n : {top | ((q + 1) & 3), top | ((q + 3) & 3), p ^ 4}) {
        bool on_face = false;
        for (int c : kFaces[f]) on_face = on_face || c == n;
        if (!on_face) a[f][k] = n;
      }
    }
  return a;
}();

/// The faces of the node's hexahedra, sorted by key: (key, 8 * hexahedron +
/// face number).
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
      for (int f = 0; f < 6; ++f) {
        const int* c = kFaces[f];
        faces_.push_back({quad_key(h[c[0]], h[c[1]], h[c[2]], h[c[3]]), 8 * j + f});
      }
    }
    std::sort(faces_.begin(), faces_.end());
    sigma_.assign(labels, -1);
    inverse_.assign(labels, -1);
    taken_.assign(hexes.size(), 0);
    trail_.clear();
    in_newest_.assign(labels, 0);
    for (int v : hexes.back()) in_newest_[v] = 1;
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
  bool map(const Hex& h, int* image_index, int* face_index) {
    int face[4];
    for (int i = 0; i < 4; ++i)
      if ((face[i] = image(h[i])) < 0) return false;
    const int tf = untaken_on(face);
    if (tf < 0) return false;
    const int t = tf >> 3, f = tf & 7;
    const Hex& img = (*hexes_)[t];
    for (int i = 0; i < 4; ++i) {
      if (h[i + 4] < 0) continue;
      const int k = corner_on_face(img, f, face[i]);
      if (k < 0 || !bind(h[i + 4], img[kAcross[f][k]])) return false;
    }
    *image_index = t;
    *face_index = f;
    return true;
  }
  /// Whether sibling s (its fixed corners and corner pos = one of its
  /// values) maps onto the untaken hexahedron on the image of its glued
  /// quad. Leaves the renaming as it was.
  bool sibling_maps(const ExploredSiblings& s, int must_be) {
    if (must_be >= 0 && !glued_image_on_newest(s.corners)) return false;
    Hex fixed = s.corners;
    fixed[s.pos] = -1;
    const std::size_t m = mark();
    int t = -1;
    bool found = false;
    int f = -1;
    if (map(fixed, &t, &f) && (must_be < 0 || t == must_be)) {
      const Hex& img = (*hexes_)[t];
      const int k = corner_on_face(img, f, sigma_[s.corners[s.pos - 4]]);
      const int w = k < 0 ? -1 : img[kAcross[f][k]];
      for (int c : s.values)
        if (can_bind(c, w)) {
          found = true;
          break;
        }
    }
    undo_to(m);
    return found;
  }
  /// Whether the image of h's glued quad v0..v3 (all mapped) lies on the
  /// newest hexahedron.
  bool glued_image_on_newest(const Hex& h) const {
    for (int i = 0; i < 4; ++i)
      if (image(h[i]) < 0 || !in_newest_[image(h[i])]) return false;
    return true;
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
  std::vector<char> taken_, in_newest_;

  /// The label u is renamed to, or -1 (u free or not renamed yet).
  int image(int u) const { return u < 0 || u >= static_cast<int>(sigma_.size()) ? -1 : sigma_[u]; }
  /// The position k on face f of img (kFaces[f][k]) of label v, or -1.
  static int corner_on_face(const Hex& img, int f, int v) {
    for (int k = 0; k < 4; ++k)
      if (img[kFaces[f][k]] == v) return k;
    return -1;
  }
  /// The untaken hexahedron on face `face` (8 * index + face number), or -1.
  int untaken_on(const int face[4]) const {
    const std::uint64_t key = quad_key(face[0], face[1], face[2], face[3]);
    auto it = std::lower_bound(faces_.begin(), faces_.end(), std::pair<std::uint64_t, int>{key, -1});
    for (; it != faces_.end() && it->first == key; ++it)
      if (!taken_[it->second >> 3]) return it->second;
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

/// The necessary condition of the newest hexahedron (see the header): g can
/// dominate only if it maps the boundary corners of an earlier hexahedron
/// onto exactly those of the newest one, or the fixed boundary corners of a
/// sibling's hexahedron into them. Boundary labels as bits of a word: off
/// (everything passes) on a boundary of more than 64 vertices, and for the
/// full test.
class NewestFilter {
 public:
  void prepare(const std::vector<Hex>& hexes, const std::vector<const ExploredSiblings*>& siblings, int nb,
               bool on) {
    on_ = on && nb <= 64;
    if (!on_) return;
    newest_ = mask(hexes.back(), -1, nb);
    exact_.clear();
    subset_.clear();
    for (std::size_t i = 0; i + 1 < hexes.size(); ++i) exact_.push_back(mask(hexes[i], -1, nb));
    for (const ExploredSiblings* s : siblings) subset_.push_back(mask(s->corners, s->pos, nb));
  }
  /// What g (given by its inverse on the boundary labels) can map onto the
  /// newest hexahedron: pre, the boundary labels it maps onto the newest
  /// one's, and the first earlier hexahedron with exactly those.
  struct Preimage {
    std::uint64_t pre = 0;
    int first_exact = 0;
  };
  Preimage preimage(const std::vector<int>& inverse) const {
    Preimage p;
    for (std::uint64_t m = newest_; m; m &= m - 1) p.pre |= std::uint64_t{1} << inverse[std::countr_zero(m)];
    p.first_exact = static_cast<int>(exact_.size());
    for (int i = 0; i < p.first_exact; ++i)
      if (exact_[i] == p.pre) p.first_exact = i;
    return p;
  }
  /// Whether sibling j (hexahedron hex) may have an image through the
  /// newest hexahedron: one of its prefix's, or its own.
  bool candidate(const Preimage& p, int j, int hex) const {
    return !on_ || hex > p.first_exact || (subset_[j] & ~p.pre) == 0;
  }
  /// Whether some sibling of `siblings` (the root first) is a candidate:
  /// candidate() for each, with its first two cases at once (the last
  /// sibling has the largest hexahedron).
  bool any(const Preimage& p, const std::vector<const ExploredSiblings*>& siblings) const {
    if (!on_ || siblings.back()->hex > p.first_exact) return true;
    for (std::uint64_t e : subset_)
      if ((e & ~p.pre) == 0) return true;
    return false;
  }

 private:
  bool on_ = false;
  std::uint64_t newest_ = 0;
  std::vector<std::uint64_t> exact_, subset_;  ///< earlier hexahedra; siblings' fixed corners

  static std::uint64_t mask(const Hex& h, int skip, int nb) {
    std::uint64_t m = 0;
    for (int i = 0; i < 8; ++i)
      if (i != skip && h[i] >= 0 && h[i] < nb) m |= std::uint64_t{1} << h[i];
    return m;
  }
};

/// One more than the largest label of the hexahedra and the siblings' values.
int label_count(const std::vector<Hex>& hexes, const std::vector<const ExploredSiblings*>& siblings) {
  int labels = 0;
  for (const ExploredSiblings* s : siblings)
    for (int c : s->values) labels = std::max(labels, c + 1);
  for (const Hex& h : hexes)
    for (int v : h) labels = std::max(labels, v + 1);
  return labels;
}

}  // namespace

SiblingDominance::SiblingDominance(const QuadMesh& boundary, bool through_newest)
    : nb_(boundary.num_vertices()), through_newest_(through_newest) {
  for (const SurfaceMap& g : automorphisms(boundary)) {
    bool identity = true;
    for (int v = 0; v < nb_; ++v) identity = identity && g.image[v] == v;
    if (identity) continue;
    images_.push_back(std::vector<int>(g.image.begin(), g.image.begin() + nb_));
    inverses_.emplace_back(nb_);
    for (int v = 0; v < nb_; ++v) inverses_.back()[g.image[v]] = v;
  }
}

bool SiblingDominance::dominated(const std::vector<Hex>& hexes, const ExploredSiblings* path) const {
  if (!path || images_.empty() || hexes.empty()) return false;
  thread_local Matcher m;
  thread_local NewestFilter filter;
  const int newest = through_newest_ ? static_cast<int>(hexes.size()) - 1 : -1;
  std::vector<const ExploredSiblings*>& siblings = m.siblings;  // root first
  siblings.clear();
  for (const ExploredSiblings* s = path; s; s = s->parent.get()) siblings.push_back(s);
  std::reverse(siblings.begin(), siblings.end());
  filter.prepare(hexes, siblings, nb_, through_newest_);
  bool prepared = false;
  for (std::size_t k = 0; k < images_.size(); ++k) {
    const NewestFilter::Preimage p = filter.preimage(inverses_[k]);
    if (!filter.any(p, siblings)) continue;
    if (!prepared) m.prepare(hexes, nb_, std::max(nb_, label_count(hexes, siblings))), prepared = true;
    m.reset(images_[k]);
    int matched = 0;  // hexahedra 0..matched-1 have their images
    bool newest_taken = false;  // whether one of them is the newest hexahedron
    for (int j = 0; j < static_cast<int>(siblings.size()); ++j) {
      const ExploredSiblings& s = *siblings[j];
      if (!filter.candidate(p, j, s.hex)) continue;
      int t = -1;
      for (; matched < s.hex; ++matched) {
        int f = -1;
        if (matched >= static_cast<int>(hexes.size()) || !m.map(hexes[matched], &t, &f)) break;
        m.take(t);
        newest_taken = newest_taken || t == newest;
      }
      if (matched < s.hex) break;  // g fails on the path's own hexahedra
      if (m.sibling_maps(s, newest_taken ? -1 : newest)) return true;
    }
  }
  return false;
}

}  // namespace hexcp::sym
