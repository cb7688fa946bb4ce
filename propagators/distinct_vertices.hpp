// hexcp — propagators: DistinctVertices.
//
// Rule (thesis 4.1, "all eight vertices must be different"): once a vertex
// of the hexahedron under construction is fixed, its label is removed from
// the other seven (value consistency, as Gecode's distinct(IPL_VAL)).
//
// Sound for every domain: a hexahedron with a repeated vertex is no
// hexahedron.
//
// Why not Gecode's distinct: its value propagator takes a Gecode Region at
// every propagation, and Regions come from one pool guarded by one global
// mutex, which two search threads in one process contend for (docs/model.md).
// It prunes exactly what distinct(IPL_VAL) prunes (--gecode-distinct posts
// Gecode's instead; the node counts are the same, tested).
//
// State: the positions already applied (one byte); wakes on assignments.
// Cost: at most 7 value removals per newly fixed vertex.
#pragma once

#include "propagators/hex_rule.hpp"

namespace hexcp::prop {

class DistinctVertices : public HexRule {
 protected:
  unsigned done_ = glued_mask;
  using HexRule::HexRule;
  DistinctVertices(Gecode::Space& home, DistinctVertices& p);
  Gecode::ExecStatus filter(Gecode::Space& home) override;

 public:
  /// v4..v7 cannot take the labels of v0..v3 = g: ORed into `forb`.
  static void glued(const PartialMesh& m, const Glued& g, GluedRows forb);
  static Gecode::ExecStatus post(Gecode::Home home, const HexVars& x, const MeshStateView& s, int hex);
  Gecode::Propagator* copy(Gecode::Space& home) override;
};

}  // namespace hexcp::prop
