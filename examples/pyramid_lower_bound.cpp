// Schneiders' pyramid: a square pyramid whose base is split into 4 quads and
// each triangular face into 3 (18 vertices, 16 quads). How many interior
// vertices and hexahedra does a hexahedral mesh of it need at least?
//
// The thesis (4.1.4) proved: at least 18 interior vertices and 17
// hexahedra. This program proves the first levels again, by exhaustive
// search; --interior K and --hexes K go further (each level costs 4-8
// times the one before), --threads T sets the threads (0 = all cores).
#include "lower_bound.hpp"

using namespace hexcp;
using namespace hexcp::example;

int main(int argc, char** argv) {
  return guarded("pyramid_lower_bound", [&] {
    const QuadMesh pyramid = bundled("pyramid.mesh", argc, argv);
    const int interior = int_option(argc, argv, "--interior", 10, 0, 1000);
    const int hexes = int_option(argc, argv, "--hexes", 9, 1, 1000);
    const unsigned threads = threads_option(argc, argv);

    std::printf("Schneiders' pyramid: %d vertices, %d quads\n", pyramid.num_vertices(),
                pyramid.num_quads());
    std::printf("by interior vertices (at most 200 hexahedra):\n");
    const int v = prove_levels(pyramid, By::InteriorVertices, 0, interior, threads);
    std::printf("by hexahedra (interior vertices not bounded):\n");
    const int h = prove_levels(pyramid, By::Hexahedra, 1, hexes, threads);

    std::printf("proven here: no mesh with at most %d interior vertices, none with at most %d "
                "hexahedra\n", v, h);
    std::printf("the thesis proved: none with fewer than 18 interior vertices or 17 hexahedra\n");
    return v < -1 || h < -1 ? 1 : 0;  // a mesh found here would contradict the thesis
  });
}
