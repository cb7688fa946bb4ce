// hexcp — propagators: FrontBound, the hexahedron limit and the front bound.
//
// Rule (the limit of Algorithm 1, thesis 4.1.1: at most H hexahedra; and a
// bound of ours): let F be the number of front quads before the hexahedron
// under construction (the k-th, counted from 0) and R = slots - k - 1 the
// hexahedra that may follow it. Each of its 6 faces either closes a front
// quad or opens a new one, so after it the front has F' = F + 6 - 2c quads,
// where c >= 1 is the number of faces that close one. The mesh can still be
// finished only if
//  - limit: F' = 0 when R = 0 (the last hexahedron closes the front);
//  - front bound: F' <= 6 R (each later hexahedron closes at most 6 quads).
// Both give a least number c_min of closing faces. A face is known to close
// when a diagonal of it is fixed on an open quad's diagonal, known to be new
// when a diagonal is fixed on no quad diagonal. With n faces known new, the
// node fails when 6 - n < c_min; when 6 - n = c_min every face not yet known
// must close: the free end w of a face diagonal whose other end is fixed at a
// must then be an open-quad partner of a (w in O(a), state/front.hpp). At the
// last hexahedron this forces every vertex onto the front: no fresh label.
//
// Sound for every domain: both are counts of quads, whatever the topology.
// Not posted on a hexahedron for which one closing face (face 0, glued to the
// front) is already enough.
// The limit is always on (it is the limit H); `--no-front-bound` keeps only
// the limit.
//
// State: the front size is the partial-mesh state's; no state of its own.
// Wakes on assignments. Cost: 6 faces x 2 diagonals, and at most 24 domain
// intersections when faces are forced to close.
#pragma once

#include "propagators/hex_rule.hpp"

namespace hexcp::prop {

class FrontBound : public HexRule {
 protected:
  bool bound_;  ///< the front bound too (else only the limit)
  int slots_;
  FrontBound(Gecode::Home home, const HexVars& x, const MeshStateView& s, int hex, int slots, bool bound);
  FrontBound(Gecode::Space& home, FrontBound& p);
  Gecode::ExecStatus filter(Gecode::Space& home) override;
  /// Whether face f is known to close a front quad (1), to be new (0), or
  /// not known yet (-1).
  int face_status(int f) const;
  /// Every face not known yet must close a front quad.
  Gecode::ExecStatus force_closing(Gecode::Space& home, const int* status);

 public:
  /// The least number of faces of a hexahedron that must close a front
  /// quad, for a front of `front` quads and `after` hexahedra after it.
  static long least_closing(int front, int after, bool bound);
  /// `slots`: the most hexahedra a mesh may have; `bound`: the front bound
  /// as well as the limit.
  static Gecode::ExecStatus post(Gecode::Home home, const HexVars& x, const MeshStateView& s, int hex,
                                 int slots, bool bound);
  Gecode::Propagator* copy(Gecode::Space& home) override;
};

}  // namespace hexcp::prop
