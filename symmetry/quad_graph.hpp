// hexcp — symmetry: a closed quad surface as half-edges, and the darts of
// the traversal that the automorphism search (thesis, Algorithm 5), the
// isomorphism test and the canonical code all walk.
//
// Plain C++ (no Gecode). Vertices are compacted to local indices 0..V-1
// (label(v) gives the caller's label back); half-edge 4q+i runs from corner
// i of quad q to corner i+1, twin(h) is the half-edge of the other quad on
// that edge, running the other way. A dart is a half-edge with a direction
// of travel: 2h (along the quad's orientation) or 2h+1 (against it, i.e.
// in the mirror image). The corners of the quad of dart d, in travel order,
// are corner(d, 0..3); neighbour(d, k) is the dart of the quad across the
// edge from corner k to corner k+1 that lists that edge's ends as its
// corners 1 and 0 (so it travels in the same direction).
//
// Cost: build O(F): up to 64 vertices through a 64 x 64 table of
// half-edges kept between builds (only the entries used are reset), beyond
// that by scanning the half-edges listed per vertex (O(F * max degree));
// every query O(1) but half_edge beyond 64 vertices, O(degree).
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/types.hpp"

namespace hexcp::sym {

class QuadGraph {
 public:
  QuadGraph() = default;
  /// Builds the graph of `nq` quads over labels >= 0, consistently
  /// oriented. Returns false (and leaves an empty graph) unless every
  /// directed edge occurs once and has its reverse: a closed, oriented
  /// surface.
  bool build(const Quad* quads, int nq);
  bool build(const std::vector<Quad>& quads) {
    return build(quads.data(), static_cast<int>(quads.size()));
  }

  int num_quads() const { return nq_; }
  int num_vertices() const { return static_cast<int>(label_.size()); }
  int num_half_edges() const { return 4 * nq_; }
  /// Local vertex at the origin of half-edge h.
  int origin(int h) const { return corner_[h]; }
  /// The origins and twins of all half-edges (for tight loops).
  const int* origins() const { return corner_.data(); }
  const int* twins() const { return twin_.data(); }
  int twin(int h) const { return twin_[h]; }
  static int next(int h) { return (h & ~3) | ((h + 1) & 3); }
  static int prev(int h) { return (h & ~3) | ((h + 3) & 3); }
  static int quad_of(int h) { return h >> 2; }
  /// The caller's label of local vertex v, and the local index of a label
  /// (-1 if absent).
  int label(int v) const { return label_[v]; }
  int local(int lbl) const;
  const std::vector<int>& labels() const { return label_; }
  /// Number of quads (= edges) at local vertex v, and one half-edge leaving it.
  int degree(int v) const { return degree_[v]; }
  int out_edge(int v) const { return out_[v]; }
  /// The next half-edge leaving origin(h), around that vertex.
  int around(int h) const { return twin_[prev(h)]; }
  /// Half-edge from local a to local b, or -1.
  int half_edge(int a, int b) const;
  /// Quad q's corners as labels.
  Quad quad_labels(int q) const {
    return {label_[corner_[4 * q]], label_[corner_[4 * q + 1]], label_[corner_[4 * q + 2]],
            label_[corner_[4 * q + 3]]};
  }

  // Darts.
  static int dart(int h, bool mirrored) { return 2 * h + (mirrored ? 1 : 0); }
  static bool mirrored(int d) { return d & 1; }
  static int half_edge_of(int d) { return d >> 1; }
  /// Half-edge of corner k of dart d's quad (its origin is that corner).
  static int corner_edge(int d, int k) {
    const int h = d >> 1;
    return (h & ~3) | ((mirrored(d) ? h - k : h + k) & 3);
  }
  int corner(int d, int k) const { return corner_[corner_edge(d, k)]; }
  int neighbour(int d, int k) const {
    const int hk = corner_edge(d, k);
    return mirrored(d) ? 2 * next(twin_[prev(hk)]) + 1 : 2 * twin_[hk];
  }

 private:
  int nq_ = 0;
  static constexpr int small = 64;
  std::vector<int> corner_, twin_, label_, degree_, out_;
  std::vector<int> out_begin_, out_list_, out_end_, fill_;  // half-edges by origin, V > 64
  std::vector<int> local_of_;         // label -> local (-1), sized max label + 1
  std::vector<std::int16_t> dense_;   // a * 64 + b -> half-edge + 1, V <= 64
  bool link_twins_small();
  bool link_twins_large();
  void clear_dense();
};

}  // namespace hexcp::sym
