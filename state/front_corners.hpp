// hexcp — mesh core: the hexahedra a front's labels still need (the count
// of FrontVertexBound, propagators/front_vertex_bound.hpp, where the proof
// is).
//
// For a label a with d(a) open quads around it: need(a) = ceil(d(a) / c(a)),
// c(a) the largest set (at most 3) of those quads that pairwise have exactly
// one neighbour of a in common (the quads one hexahedron can close at its
// corner a); c(a) = 3 unexamined beyond 16 quads around a. 0 off the front.
// Plain C++, no Gecode. Cost: the walk of the quads around a and at most
// 16^3 / 6 pair checks.
#pragma once

#include "state/front.hpp"

namespace hexcp {

/// need(a) for label a of the front (0 if no open quad has corner a).
int corner_need(const Front& front, int a);

}  // namespace hexcp
