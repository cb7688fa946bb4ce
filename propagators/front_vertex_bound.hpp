// hexcp — propagators: FrontVertexBound, the hexahedra still to come counted
// at the front's vertices (a bound of ours, stronger than the front bound's
// "a hexahedron closes at most 6 front quads", thesis 4.1.4).
//
// Rule: let d(a) be the number of open front quads with corner a. Every open
// quad is closed by a face of exactly one hexahedron still to come, and a
// hexahedron with corner a closes at most c(a) of the quads around a, so at
// least need(a) = ceil(d(a) / c(a)) hexahedra still to come have corner a.
// Each hexahedron has 8 corners, so the mesh can be finished with R more
// hexahedra only if  sum over a of need(a) <= 8 R.
//
// c(a), and why it is sound: the 3 faces of a hexahedron at its corner a
// pairwise share an edge at a (a, u) and no other vertex. A face closes an
// open quad only if it has the quad's cycle, so two open quads closed by one
// hexahedron at a have exactly one neighbour of a in common (their corners
// next to a). Hence the open quads around a that one hexahedron closes are
// a clique of the graph "exactly one common neighbour at a", of at most 3
// quads: c(a) = the size of the largest clique (1, 2 or 3), and a cover of
// the d(a) quads by such cliques has at least ceil(d(a) / c(a)) of them. On a
// front that is a surface near a (the open quads around a form one cycle)
// this is ceil(d / 2) for d != 3, against ceil(d / 3) from "3 faces at a
// corner", and at most 1 for d = 3: a front vertex of valence 5 or 6 needs 3
// hexahedra. With more than 16 quads around a, c(a) = 3 is taken without
// looking (weaker, still sound).
//
// Sound for every domain: only counts of quads and corners, the hexahedra's
// combinatorics (8 distinct corners, 3 faces at each) and FaceMatch's
// closing of a quad by a face with its cycle; nothing about the topology of
// the domain or of the front.
//
// No propagator: the front does not change while a hexahedron is under
// construction, so the rule is a test when the brancher creates hexahedron
// k (R = slots - k hexahedra left, k included); a partial mesh that fails it
// fails at the commit that completed the hexahedron before. `--no-front-
// vertex-bound` switches it off.
//
// State: none of its own; the partial-mesh state keeps each label's need
// and their sum (MeshState::front_need), updated at the 8 corners of each
// hexahedron folded in (only they change their open quads): from the root
// where H is the limit (a bound by hexahedra), else from the first count.
// Cost: nothing while the front has at most 2 R quads (need(a) <= d(a), and
// the d(a) sum to 4 F: the bound cannot fail); the first count walks the
// open quads around each label in use; each update, 8 walks and clique tests
// (at most 16^3 / 6 pair checks, a handful in practice).
#pragma once

#include <gecode/kernel.hh>

#include "state/front.hpp"
#include "state/mesh_state.hpp"

namespace hexcp::prop {

class FrontVertexBound {
 public:
  /// The fewest hexahedra that can close the front: ceil(sum need / 8)
  /// over labels 0..labels-1 (need: state/front_corners.hpp), computed from
  /// scratch (the rule reads the state's running sum, MeshState::front_need).
  static long least_hexes(const Front& front, int labels);
  /// Fails if hexahedra hex..slots-1 cannot close the front of s.
  static Gecode::ExecStatus post(Gecode::Home home, const MeshStateView& s, int hex, int slots);
};

}  // namespace hexcp::prop
