// The octagonal spindle (tetragonal trapezohedron): 10 vertices, 8 planar
// kites. How many interior vertices and hexahedra does a hexahedral mesh of
// it need at least?
//
// The thesis (4.1.4) proved: at least 29 interior vertices and 21
// hexahedra. This program proves the first levels again, by exhaustive
// search; --interior K and --hexes K go further, --threads T sets the
// threads (0 = all cores).
#include "lower_bound.hpp"

using namespace hexcp::example;

int main(int argc, char** argv) {
  // Proved by default: up to 19 interior vertices and 14 hexahedra (the thesis proved
  // no mesh with fewer than 29 interior vertices or 21 hexahedra).
  return lower_bound_main(
      argc, argv, {"spindle_lower_bound", "spindle.mesh", "the octagonal spindle", 19, 14, 29, 21});
}
