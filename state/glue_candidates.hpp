// hexcp — mesh core: the free vertices of a hexahedron glued to a front
// quad, before it is built.
//
// A hexahedron glued to front quad q has v0..v3 on q (face (v0, v3, v2, v1)
// is q's wanted cycle) and four free vertices v4..v7. Free vertex v_j can
// take a label used so far or the next fresh one (value precedence), except
// the four labels of q and the labels that the pair relations rule out for
// one of the pairs (v_i, v_j), i < 4 (PairRelations::forbidden_into). These
// counts are what the front look-ahead and the front heuristics read
// (propagators/front_lookahead.hpp, branchers/front_heuristic.hpp). They are
// bounds: the rules may remove more once the hexahedron is built (the
// counts are by the relations alone; docs/model.md, FrontBrancher, says why).
//
// Sound as a look-ahead (a count of 0 means no hexahedron can ever be glued
// to q): the relations only grow, and a label first used later has no
// relation now, so the next fresh label stands for it.
#pragma once

#include <array>

#include "state/partial_mesh.hpp"

namespace hexcp {

/// The labels of v0..v3 of a hexahedron glued to front record i.
std::array<int, 4> glued_labels(const PartialMesh& m, int i);

/// ORs into `out` the labels that free vertex v_j (j = 4..7) of a
/// hexahedron with v0..v3 = g cannot take by the pair relations
/// (PairRelations::forbidden_into over the pairs (v_i, v_j), i < 4).
void glued_relation_forbidden(const PartialMesh& m, const std::array<int, 4>& g, int j, bits::Word* out);

/// Candidates of v4..v7 of a hexahedron glued to front record i.
std::array<int, 4> glue_candidates(const PartialMesh& m, int i);

/// What the front heuristics compare: the fewest candidates of a free
/// vertex, and the product of the four counts (an estimate of the number
/// of ways to complete the hexahedron). Both are 0 exactly when one free
/// vertex has no candidate.
struct GlueScore {
  int fewest = 0;
  std::int64_t product = 0;
};
GlueScore glue_score(const PartialMesh& m, int i);

}  // namespace hexcp
