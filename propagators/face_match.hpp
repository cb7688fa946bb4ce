// hexcp — propagators: FaceMatch.
//
// Rule (thesis, 4.1.2, rule 3 and "the partial mesh is maintained to be
// oriented"): each face of the hexahedron under construction is either a new
// quad or a quad of the front (a boundary quad not yet covered, or a face of
// exactly one committed hexahedron), and then it is that quad with the
// orientation the front wants (state/front.hpp). So:
//  - a face diagonal (a, c) that is the diagonal of an open quad q makes the
//    face q: its two other vertices are q's, in q's wanted order;
//  - a face diagonal that is the diagonal of a closed quad fails (a quad lies
//    in at most two hexahedra, a boundary quad in one);
//  - a face whose diagonal is no quad diagonal is new: its other diagonal is
//    no quad diagonal either.
// Candidates go as soon as the vertices that rule them out are fixed: with
// one end a of a face diagonal fixed, the other end loses the partners of a
// through closed quads (D_Q(a) minus O(a)) and each partner c through an open
// quad q unless the face's two side vertices can still be q's.
//
// Sound for every domain: every quad lies in at most two hexahedra (one for a
// boundary quad), two hexahedra sharing a face share the whole 4-cycle, and
// the mesh is oriented, which every mesh of an orientable domain can be.
//
// State: the front and D_Q are the space's partial-mesh state; the rule keeps
// the faces it has settled, the directed face diagonals whose closed partners
// it has removed and those it has checked, and the 8 domain sizes it last saw
// (a directed diagonal is checked again only when a domain of its face
// changed). It reads
// domains, so it wakes on domain changes and returns ES_NOFIX when it changed
// something. Cost: 24 directed face diagonals, a front look-up per open-quad
// partner left in a domain.
#pragma once

#include "propagators/hex_rule.hpp"

namespace hexcp::prop {

class FaceMatch : public HexRule {
 protected:
  unsigned done_ = 0;      ///< directed diagonals (4 * face + d) whose closed partners are gone
  unsigned resolved_ = 0;  ///< faces settled: an open quad with its 4 vertices set, or a new face checked
  unsigned new_sides_ = 0; ///< (2 * face + side): a new face's other diagonal handled from that side
  unsigned checked_ = 0;   ///< directed diagonals checked against the domain sizes below
  std::uint16_t size_[8] = {};  ///< domain sizes at the start of the last run
  FaceMatch(Gecode::Home home, const HexVars& x, const MeshStateView& s, int hex);
  FaceMatch(Gecode::Space& home, FaceMatch& p);
  Gecode::ExecStatus filter(Gecode::Space& home) override;
  /// Diagonal d (0 or 1) of face f, both ends fixed.
  Gecode::ExecStatus fixed_diagonal(Gecode::Space& home, int f, int d, bool* changed);
  /// Face diagonal (u, w) with u fixed and w free.
  Gecode::ExecStatus half_diagonal(Gecode::Space& home, int bit, int u, int s1, int w, int s3, bool* changed);

 public:
  /// The free vertex opposite a glued one in a side face loses the glued
  /// vertex's partners through closed quads, and those through open quads
  /// whose side at the face's other glued vertex is another label: ORed
  /// into `forb`.
  static void glued(const PartialMesh& m, const Glued& g, GluedRows forb);
  static Gecode::ExecStatus post(Gecode::Home home, const HexVars& x, const MeshStateView& s, int hex);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  Gecode::PropCost cost(const Gecode::Space& home, const Gecode::ModEventDelta& med) const override;
};

}  // namespace hexcp::prop
