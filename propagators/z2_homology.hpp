// hexcp — propagators: Z2Homology.
//
// Rule (thesis, 4.1.2, "Using topological properties during the search",
// the homology groups over Z2): every 2-cycle over Z2 of the quad complex
// of the partial mesh — the boundary's quads and the quads of the
// committed hexahedra, each quad once (a face on an existing quad is that
// quad) — contains an even number of quads. Every set of hexahedra is
// bounded by an even number of quads (6 per hexahedron, shared ones
// counted twice), and in a mesh of a ball every 2-cycle bounds a set of
// hexahedra; quads are never removed, so a 2-cycle with an odd number of
// quads can never be completed into a mesh.
//
// Maintained incrementally by Gaussian elimination over GF(2): each quad is
// a row of bits over edge ids (vertex pairs numbered as they appear, the
// boundary's edges first); the reduced rows are kept in echelon form, each
// with its pivot (its lowest bit) and the parity of the set of quads it is
// the sum of. A new quad is reduced against them: if it becomes zero it
// closes a 2-cycle (itself plus the quads of the rows used), of parity
// 1 + the parities carried, and an odd one fails; otherwise it joins the
// rows with its new pivot. Every 2-cycle of the complex is a sum of the
// cycles so closed, so checking each is enough. The check runs on each
// hexahedron when it is complete, and earlier: whenever a face of the
// hexahedron under construction has its 4 vertices fixed and is a new quad
// (its vertices are not those of an existing quad), the fixed new faces of
// that hexahedron are reduced together, tentatively (nothing is
// committed), and an odd 2-cycle among them fails the node (sound: those
// faces will be quads of every completion). The rule never prunes a
// domain; it reads assigned vertices only (woken by PC_INT_VAL).
//
// Soundness: needs H2(domain; Z2) = 0, so that every 2-cycle bounds: balls,
// handlebodies, and in fact every domain embedded in R^3 none of whose
// boundary components encloses another (Alexander duality). Unsound for
// nested boundaries: in a hollow ball the outer sphere is a 2-cycle that
// bounds no hexahedra (only outer and inner sphere together do), so
// components with odd numbers of quads would be rejected although the
// shell may be meshable. The model posts it by default only on boundaries
// of balls (QuadMesh::bounds_balls()); elsewhere only on request.
//
// State (space memory, copied with the space): the quads (a QuadTable),
// the edge ids (a list of edges around each label), the reduced rows
// (ceil(E/64) words each, E = min(boundary edges + 12 * slots, n(n-1)/2))
// with their parities, and the row of each pivot. Cost per new quad:
// O(r * E/64) word operations for r reduced rows (at most one xor per row);
// the early check costs as much per fixed new face, once per set of fixed
// faces of the hexahedron under construction.
#pragma once

#include "mesh/quad_table.hpp"
#include "propagators/slot_propagator.hpp"

namespace hexcp::prop {

class Z2Homology : public SlotPropagator {
 protected:
  QuadTable quads_;
  // Edges: ids 0..ne_-1, at most ecap_; half-edge 2e+s leaves end s of e.
  int ne_, ecap_;
  int* ehead_;  ///< per label: first half-edge around it, or -1
  int* enext_;  ///< per half-edge: next half-edge around the same label
  int* eto_;    ///< per half-edge: the label at its other end
  // Reduced rows.
  int ew_;              ///< words per row: words_for(ecap_)
  int rank_, rcap_;
  bits::Word* rows_;    ///< rcap_ rows of ew_ words
  unsigned char* par_;  ///< parity of the quads summed by each row
  int* piv_;            ///< per edge id < ne_: the row with that pivot, or -1
  /// Work space for reductions (7 rows; not copied): a Region would take
  /// a lock on Gecode's global pool at every call.
  bits::Word* scratch_;
  int checked_;         ///< faces of the slot under construction checked so far (bits)

  Z2Homology(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb);
  Z2Homology(Gecode::Space& home, Z2Homology& p);
  Gecode::ExecStatus filter(Gecode::Space& home, Gecode::Int::IntView* v) override;
  Gecode::ExecStatus commit_hex(Gecode::Space& home, const Hex& h) override;

  int edge(int a, int b) const;
  int add_edge(int a, int b);
  bool is_quad(int a, int b, int c, int d) const;
  /// Adds quad (a, b, c, d) as a row; false if it closes an odd 2-cycle.
  bool add_quad(const Quad& q);

 public:
  /// Fails (ES_FAILED) if the boundary itself has an odd 2-cycle (a
  /// component with an odd number of quads).
  static Gecode::ExecStatus post(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  Gecode::PropCost cost(const Gecode::Space& home, const Gecode::ModEventDelta& med) const override;
  std::size_t dispose(Gecode::Space& home) override;
  /// Dimension of the row space and number of edges (for tests).
  int rank() const { return rank_; }
  int num_edges() const { return ne_; }
};

/// Posts Z2Homology on the slot variables x (8 per slot).
void z2_homology(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb);

}  // namespace hexcp::prop
