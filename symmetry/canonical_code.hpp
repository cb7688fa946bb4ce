// hexcp — symmetry: a canonical code of a connected closed quad surface, a
// complete invariant under isomorphism (orientation-reversing maps
// included): two surfaces are isomorphic iff their codes are equal.
//
// The traversal of symmetry/quad_graph.hpp from a dart labels the vertices
// in the order it meets them (the dart's quad gets 0, 1, 2, 3) and, for
// each quad it discovers across an edge, writes the labels of the quad's
// two corners off that edge: 2(|Q| - 1) bytes that determine the labelled
// surface (decode_code rebuilds it). The canonical code is the smallest of
// these codes over a set of starting darts that does not depend on the
// labels: the darts whose quad's corner invariants (degree, then the sum of
// the squared degrees of the neighbours), read in travel order, are
// lexicographically largest. Each traversal stops at the first byte that
// exceeds the best code so far, so a surface without symmetries costs
// about one traversal, and one with a group G at least |G|. This is the
// equality test of the table of shellable boundaries (thesis 5.2.1, where
// a signature and Algorithm 5 played that part): one memcmp per lookup.
//
// Limits: at most 255 vertices (a byte per label). Plain C++, no Gecode.
#pragma once

#include <cstdint>
#include <vector>

#include "symmetry/quad_graph.hpp"

namespace hexcp::sym {

class Canonizer {
 public:
  static constexpr int max_vertices = 255;
  /// Bytes of the code of a surface with nq quads.
  static int code_size(int nq) { return 2 * (nq - 1); }

  /// Writes the canonical code of g (connected, at most max_vertices
  /// vertices) to code[0 .. code_size). If canon is given, canon[v] becomes
  /// the canonical label of local vertex v (the labelling of decode_code).
  /// Returns the number of starting darts tried.
  int canonical(const QuadGraph& g, std::uint8_t* code, std::vector<int>* canon = nullptr);

 private:
  std::vector<std::uint64_t> inv_;
  std::vector<int> darts_, label_, queue_;
  std::vector<unsigned> label_stamp_, seen_;  // valid when equal to stamp_
  unsigned stamp_ = 0;
  std::vector<std::uint8_t> buf_;
  void starting_darts(const QuadGraph& g);
  bool run(const QuadGraph& g, int dart, std::uint8_t* best, bool have_best);
};

/// Rebuilds the quads of a code of nq quads over labels 0..V-1, in the
/// traversal's order (quad 0 is (0, 1, 2, 3)); *num_vertices gets V. False
/// if the bytes are not the code of a closed surface.
bool decode_code(const std::uint8_t* code, int nq, std::vector<Quad>& quads, int* num_vertices);

}  // namespace hexcp::sym
