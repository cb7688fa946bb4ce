// hexcp — mesh core: the enumeration problem, immutable once built.
//
// The boundary (a validated QuadMesh, oriented away from the domain), the
// limits on hexahedra and interior vertices, and the tables every rule
// reads: the boundary's edges and quad diagonals as rows of bits over the
// vertex labels 0..n-1 (0..nb-1 boundary, nb..n-1 interior). A Problem is
// shared read-only by every space of a search, across threads.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "mesh/pair_bits.hpp"
#include "mesh/quad_mesh.hpp"

namespace hexcp {

struct Limits {
  int max_hexes = 0;             ///< H: at most this many hexahedra
  int max_interior_vertices = 0; ///< V: at most this many interior vertices
};

class Problem {
 public:
  /// The largest number of vertex labels the model supports.
  static constexpr int max_labels = 1024;
  /// The largest number of hexahedron slots the model supports.
  static constexpr int max_slots = 4096;

  /// Throws InputError if the limits are negative or beyond the model.
  /// With `tight_labels` false, labels() is nb + V and slots() min(H,
  /// pair bound of nb + V): the plain universe, for testing the bounds.
  Problem(QuadMesh boundary, Limits limits, bool tight_labels = true);

  /// Pairs of boundary labels that hexahedra outside the boundary relate
  /// (the rest of a mesh around a cavity: simplify/cavity.hpp), as (u, w,
  /// kind) with kind 0 an edge, 1 a quad diagonal, 2 an interior diagonal.
  using OutsidePairs = std::vector<std::array<int, 3>>;
  /// The boundary with the context of a cavity (thesis 4.2.2, Figure 29):
  /// an outside pair that is not one of the boundary's own edges or quad
  /// diagonals is set in both rows below (as an interior diagonal is), so
  /// that no new hexahedron relates it at all. That is exactly what the rest
  /// of the mesh asks: a pair related inside and outside the cavity would be
  /// an edge or a face the two sides share, hence on the cavity's surface.
  /// Throws std::invalid_argument for a pair that is not two distinct
  /// boundary labels with a kind 0..2, or that contradicts the boundary (a
  /// boundary edge called a diagonal, or the reverse).
  Problem(QuadMesh boundary, Limits limits, const OutsidePairs& outside);

  const QuadMesh& boundary() const { return boundary_; }
  Limits limits() const { return limits_; }
  int nb() const { return nb_; }       ///< boundary vertices
  /// The label universe: nb + interior_bound(); no mesh within the limits
  /// uses a label outside 0..labels()-1.
  int labels() const { return n_; }
  int words() const { return w_; }     ///< words per row of bits over labels()
  /// At most this many interior vertices in a mesh within the limits:
  /// min(V, 4 (slots() - 1)) (0 without slots), see label_bound_proof().
  int interior_bound() const { return n_ - nb_; }
  /// Why interior_bound() is sound, for reports and docs.
  static const char* label_bound_proof();
  int num_boundary_quads() const { return boundary_.num_quads(); }

  /// At most this many hexahedra in a mesh within the limits:
  /// min(H, pair_bound()).
  int slots() const { return slots_; }
  /// A sound upper bound on the number of hexahedra of any valid mesh with
  /// at most labels() vertices. Edges, quad diagonals and interior diagonals
  /// are pairwise disjoint sets of vertex pairs; a mesh with h hexahedra has
  /// 4h interior diagonals, (6h + Fb)/2 quads with 2 diagonals each, and at
  /// least the Eb boundary edges, so 10h + Fb + Eb <= n(n-1)/2.
  int pair_bound() const { return pair_bound_; }

  /// Boundary edges and boundary quad diagonals, rows of words() words.
  const bits::Word* boundary_edges() const { return bedge_.data(); }
  const bits::Word* boundary_diagonals() const { return bdiag_.data(); }

  /// Reasons why no valid mesh can exist that are visible on the boundary
  /// alone (two quads with the same diagonal, a diagonal that is also an
  /// edge, an odd number of quads on a sphere component). Empty if none.
  const std::vector<std::string>& obstructions() const { return obstructions_; }

 private:
  void set_universe(bool tight_labels);
  void set_boundary_rows();
  void relate_outside(const OutsidePairs& pairs);

  QuadMesh boundary_;
  Limits limits_;
  int nb_ = 0, n_ = 0, w_ = 1, slots_ = 0, pair_bound_ = 0;
  std::vector<bits::Word> bedge_, bdiag_;
  std::vector<std::string> obstructions_;
};

}  // namespace hexcp
