// hexcp examples: proving lower bounds level by level (thesis 4.1.4).
//
// prove_levels() runs the exhaustive search at k = from, from + 1, ... and
// stops at the first level with a mesh, or after `to`. A level with no mesh
// is a proof: "no hexahedral mesh with at most k interior vertices" (or
// hexahedra). Used by pyramid_lower_bound.cpp and spindle_lower_bound.cpp.
#pragma once

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "mesh/io.hpp"
#include "mesh/topology.hpp"
#include "search/driver.hpp"

namespace hexcp::example {

enum class By { InteriorVertices, Hexahedra };

/// The largest level proven empty (from - 1 if none), or -(level + 2) if a
/// combinatorial mesh was found at `level` (`hexcp bound` then tells
/// whether it is a ball).
inline int prove_levels(const QuadMesh& boundary, By by, int from, int to, unsigned threads) {
  const char* what = by == By::InteriorVertices ? "interior vertices" : "hexahedra";
  const char* one = by == By::InteriorVertices ? "interior vertex" : "hexahedron";
  int proven = from - 1;
  for (int k = from; k <= to; ++k) {
    // H <= 200 does not bind a search by interior vertices; 8 interior
    // vertices per hexahedron do not bind a search by hexahedra.
    const Problem pb(boundary, by == By::InteriorVertices ? Limits{200, k} : Limits{k, 8 * k});
    SearchOptions so;
    so.threads = threads;
    so.limit = 1;
    ModelOptions mo;
    mo.symmetry = Symmetry::Boundary;  // one mesh per class: a level is empty or not all the same
    const SearchStats st = run_search(pb, mo, so);
    std::printf("  at most %2d %-17s %-6s %12llu nodes %9.2f s\n", k, k == 1 ? one : what,
                st.solutions ? "MESH" : "none", static_cast<unsigned long long>(st.nodes),
                st.time_s);
    std::fflush(stdout);
    if (st.solutions) return -(k + 2);
    if (!st.complete) break;
    proven = k;
  }
  return proven;
}

/// The bundled boundary `name`, from the source tree or from the folder
/// given as argv[1].
inline QuadMesh bundled(const char* name, int argc, char** argv) {
  std::string dir = HEXCP_DATA_DIR;
  for (int i = 1; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], "--data")) dir = argv[i + 1];
  return QuadMesh::from_data(read_mesh(dir + "/" + name));
}

/// The value of option `flag`, an integer from lo to hi, or `fallback`.
/// Throws std::invalid_argument for anything else.
inline int int_option(int argc, char** argv, const char* flag, int fallback, int lo, int hi) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], flag)) continue;
    char* end = nullptr;
    errno = 0;
    const long v = i + 1 < argc ? std::strtol(argv[i + 1], &end, 10) : 0;
    if (i + 1 == argc || end == argv[i + 1] || *end || errno || v < lo || v > hi)
      throw std::invalid_argument(std::string(flag) + " wants an integer from " +
                                  std::to_string(lo) + " to " + std::to_string(hi));
    return static_cast<int>(v);
  }
  return fallback;
}

/// --threads T: 0 (all cores) up to max_threads().
inline unsigned threads_option(int argc, char** argv) {
  return static_cast<unsigned>(
      int_option(argc, argv, "--threads", 0, 0, static_cast<int>(max_threads())));
}

/// Whether the arguments ask for --help (-h). Throws std::invalid_argument
/// for an argument that is not one of the options (each with its value,
/// which the option's reader checks).
inline bool wants_help(int argc, char** argv) {
  static const char* const flags[] = {"--interior", "--hexes", "--threads", "--data"};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) return true;
    bool known = false;
    for (const char* f : flags) known = known || !std::strcmp(argv[i], f);
    if (!known)
      throw std::invalid_argument(std::string("unknown argument '") + argv[i] +
                                  "' (options: --interior K, --hexes K, --threads T, --data DIR; --help)");
    if (++i == argc) throw std::invalid_argument(std::string(argv[i - 1]) + " wants a value");
  }
  return false;
}

/// Runs an example's body; an error (a missing data file, a bad option)
/// ends it with a message and status 2.
template <class Body>
int guarded(const char* program, Body&& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 2;
  }
}

/// An example program: a bundled boundary proved level by level, by
/// interior vertices then by hexahedra, against what the thesis proved.
struct LowerBoundExample {
  const char* program;  ///< for messages
  const char* file;     ///< in examples/data/
  const char* title;
  int interior, hexes;                ///< the levels proved by default
  int thesis_interior, thesis_hexes;  ///< the thesis: none with fewer
};

/// The whole program: `--interior K`, `--hexes K`, `--threads T`, `--data DIR`.
/// Exit status 0, 1 if a mesh is found below the thesis's bounds (which
/// would contradict it), 2 on an error.
inline int lower_bound_main(int argc, char** argv, const LowerBoundExample& e) {
  return guarded(e.program, [&] {
    if (wants_help(argc, argv)) {
      std::printf("usage: %s [--interior K] [--hexes K] [--threads T] [--data DIR]\n"
                  "proves that %s has no hexahedral mesh with at most K interior vertices (default %d)\n"
                  "and none with at most K hexahedra (default %d), level by level; T threads (0 = all\n"
                  "cores); DIR holds %s. Exit 1 if a mesh is found below the thesis's bounds.\n",
                  e.program, e.title, e.interior, e.hexes, e.file);
      return 0;
    }
    const QuadMesh boundary = bundled(e.file, argc, argv);
    const int interior = int_option(argc, argv, "--interior", e.interior, 0, 1000);
    const int hexes = int_option(argc, argv, "--hexes", e.hexes, 1, 1000);
    const unsigned threads = threads_option(argc, argv);
    std::printf("%s: %d vertices, %d quads\n", e.title, boundary.num_vertices(),
                boundary.num_quads());
    std::printf("by interior vertices (at most 200 hexahedra):\n");
    const int v = prove_levels(boundary, By::InteriorVertices, 0, interior, threads);
    std::printf("by hexahedra (interior vertices not bounded):\n");
    const int h = prove_levels(boundary, By::Hexahedra, 1, hexes, threads);
    std::printf("proven here: no mesh with at most %d interior vertices, none with at most %d "
                "hexahedra\n", v, h);
    std::printf("the thesis proved: none with fewer than %d interior vertices or %d hexahedra\n",
                e.thesis_interior, e.thesis_hexes);
    return v < -1 || h < -1 ? 1 : 0;  // a mesh found here would contradict the thesis
  });
}

}  // namespace hexcp::example
