// The octagonal spindle (tetragonal trapezohedron): 10 vertices, 8 planar
// kites. How many interior vertices and hexahedra does a hexahedral mesh of
// it need at least?
//
// The thesis (4.1.4) proved: at least 29 interior vertices and 21
// hexahedra. This program proves the first levels again, by exhaustive
// search; --interior K and --hexes K go further, --threads T sets the
// threads (0 = all cores).
#include "lower_bound.hpp"

using namespace hexcp;
using namespace hexcp::example;

int main(int argc, char** argv) {
  return guarded("spindle_lower_bound", [&] {
    const QuadMesh spindle = bundled("spindle.mesh", argc, argv);
    const int interior = int_option(argc, argv, "--interior", 19, 0, 1000);
    const int hexes = int_option(argc, argv, "--hexes", 14, 1, 1000);
    const unsigned threads = threads_option(argc, argv);

    std::printf("the octagonal spindle: %d vertices, %d quads\n", spindle.num_vertices(),
                spindle.num_quads());
    std::printf("by interior vertices (at most 200 hexahedra):\n");
    const int v = prove_levels(spindle, By::InteriorVertices, 0, interior, threads);
    std::printf("by hexahedra (interior vertices not bounded):\n");
    const int h = prove_levels(spindle, By::Hexahedra, 1, hexes, threads);

    std::printf("proven here: no mesh with at most %d interior vertices, none with at most %d "
                "hexahedra\n", v, h);
    std::printf("the thesis proved: none with fewer than 29 interior vertices or 21 hexahedra\n");
    return v < -1 || h < -1 ? 1 : 0;  // a mesh found here would contradict the thesis
  });
}
