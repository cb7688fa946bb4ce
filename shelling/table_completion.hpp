// hexcp — shelling: finishing a region from the table (thesis, 5.2.2,
// Figure 37).
//
// When the surface of the region still to fill is a boundary of the table,
// its stored shelling fills it. Put straight in, the stored hexahedra may
// clash with the partial mesh around the region (two hexahedra sharing two
// faces, Figure 37): so each is first tried as a flip from the state, in
// the reverse of the stored order (the outermost first), with the same
// compatibility rules as the search. If one is refused, other shellings
// that the table knows are tried (a descent: flips from the state, each
// compatible with the partial mesh and leaving a region the table can
// finish within the hexahedra left, down to a cube; a few more than the
// stored shelling, a bounded number of regions: CompletionOptions). Failing both, a
// buffer layer is used: a copy of the surface with new vertices, one
// hexahedron between each quad and its copy, and the stored shelling
// inside the copy.
// The buffer's hexahedra touch the partial mesh only in the surface's own
// quads, and the stored mesh touches only the copy, so the result is
// always a valid mesh of the 3-ball (a ball glued to a thickened sphere
// glued to a ball, along whole spheres).
#pragma once

#include <vector>

#include "shelling/state.hpp"
#include "shelling/table.hpp"

namespace hexcp::shell {

struct Completion {
  std::vector<Hex> hexes;  ///< the whole mesh: the state's, then the completion's
  int num_vertices = 0;    ///< labels 0..num_vertices-1
  int table_hexes = 0;     ///< from the stored shelling
  int buffer_hexes = 0;    ///< of the buffer layer (0: direct)
};

/// How a table hit is finished when the stored shelling is refused.
struct CompletionOptions {
  int descent_budget = 200;  ///< regions a descent may visit
  int descent_slack = 2;     ///< hexahedra a descent may use beyond the stored shelling's
};

/// Completes the region of `state` (whose surface is table entry `entry`,
/// canon = the canonical label of each local vertex of state.graph())
/// with fewer than `bound` hexahedra in all (0: any); no hexahedra if it
/// cannot. The state is left as it was.
Completion complete_from_table(ShellState& state, const ShellTable& table, std::int64_t entry,
                               const std::vector<int>& canon, int bound = 0,
                               const CompletionOptions& how = {});

}  // namespace hexcp::shell
