// Schneiders' pyramid: a square pyramid whose base is split into 4 quads and
// each triangular face into 3 (18 vertices, 16 quads). How many interior
// vertices and hexahedra does a hexahedral mesh of it need at least?
//
// The thesis (4.1.4) proved: at least 18 interior vertices and 17
// hexahedra. This program proves the first levels again, by exhaustive
// search; --interior K and --hexes K go further (each level costs 4-8
// times the one before), --threads T sets the threads (0 = all cores).
#include "lower_bound.hpp"

using namespace hexcp::example;

int main(int argc, char** argv) {
  // Proved by default: up to 10 interior vertices and 9 hexahedra (the thesis proved
  // no mesh with fewer than 18 interior vertices or 17 hexahedra).
  return lower_bound_main(
      argc, argv, {"pyramid_lower_bound", "pyramid.mesh", "Schneiders' pyramid", 10, 9, 18, 17});
}
