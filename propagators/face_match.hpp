// hexcp — propagators: FaceMatch.
//
// Rule (thesis, 4.1.2, rule 3 and "the partial mesh is maintained to be
// oriented"): each face of the hexahedron under construction is either a
// new quad or a quad of the front (a boundary quad not yet covered, or a
// face of exactly one committed hexahedron), and then it is that quad with
// the orientation the front wants: a boundary quad's own outward cycle, an
// interior quad's cycle reversed. Concretely, if one diagonal of a face is
// the diagonal of an existing quad, the face is that quad: the quad must be
// open and the two other vertices are the quad's, in the right order; if a
// diagonal of a face is fixed and is no quad diagonal, the face is new and
// its other diagonal must not be a quad diagonal either. A candidate is
// removed as soon as the vertices that rule it out are fixed: with one end
// of a diagonal fixed, each quad diagonal partner of it is removed unless
// its quad is open and the face's two other vertices can still be the
// quad's.
//
// Sound for every domain: it states that every quad lies in at most two
// hexahedra (one for a boundary quad), that two hexahedra sharing a face
// share the whole 4-cycle, and that the mesh is oriented, which every mesh
// of an orientable domain can be.
//
// State: a QuadTable (mesh/quad_table.hpp) of the boundary quads and the
// faces of committed hexahedra, open or closed, with their wanted cycles,
// copied with the space (one record per quad and one head per label).
#pragma once

#include "mesh/quad_table.hpp"
#include "propagators/slot_propagator.hpp"

namespace hexcp::prop {

class FaceMatch : public SlotPropagator {
 protected:
  QuadTable quads_;
  FaceMatch(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb);
  FaceMatch(Gecode::Space& home, FaceMatch& p);
  Gecode::ExecStatus filter(Gecode::Space& home, Gecode::Int::IntView* v) override;
  Gecode::ExecStatus commit_hex(Gecode::Space& home, const Hex& h) override;

 public:
  static Gecode::ExecStatus post(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb);
  Gecode::Propagator* copy(Gecode::Space& home) override;
  std::size_t dispose(Gecode::Space& home) override;
};

/// Posts FaceMatch on the slot variables x (8 per slot).
void face_match(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb);

/// A QuadTable of the boundary's quads (all open), in memory of `home`,
/// with room for `slots` more hexahedra. Shared by FaceMatch and the front
/// brancher.
QuadTable boundary_quad_table(Gecode::Space& home, const Problem& pb, int slots);
/// A copy of `t` in memory of `home`, with room for `slots_left` more
/// hexahedra.
QuadTable copy_quad_table(Gecode::Space& home, const QuadTable& t, int labels, int slots_left);
/// Folds hexahedron h into t: each face that is an open quad closes it,
/// each other face is added wanting its reversed cycle. Returns false if a
/// face's diagonal belongs to a closed quad (h is then not consistent with t).
bool add_hex_faces(QuadTable& t, const Hex& h);

}  // namespace hexcp::prop
