// hexcp — the command: a construction run (construct/erickson.hpp) as
// `hexcp construct` and the fallback of `hexcp mesh` make it: construct,
// check (check_hex_mesh; the ball test up to a size), quality, untangling
// up to a size, and the report.
#pragma once

#include <iosfwd>
#include <string>

#include "app/json.hpp"
#include "construct/erickson.hpp"
#include "geometry/quality.hpp"
#include "mesh/quad_mesh.hpp"

namespace hexcp::app {

struct ConstructRunOptions {
  construct::CellFamily family = construct::CellFamily::Erickson;
  bool pillow = true;
  bool untangle = true;
  double untangle_time_s = 10;
  int untangle_max_hexes = 20000;
  int ball_max_hexes = 500;
};

struct ConstructRun {
  construct::ConstructStats stats;
  MeshData mesh;       ///< boundary points first, quads, hexahedra: ready to write
  std::string error;   ///< why the result is not written ("" if it is)
  std::string ball;    ///< "ball" / "not tested: ..." / the failure
  QualityReport placed, final_quality;
  std::string geometry;  ///< what was done to the coordinates, in words
  bool untangled = false;
  double construct_s = 0, check_s = 0, untangle_s = 0;
};

ConstructRun run_construct(const QuadMesh& boundary, const construct::TemplateSet& templates,
                           const ConstructRunOptions& options);

/// The human report, a few lines.
void report_construct(const ConstructRun& r, std::ostream& out);

/// The figures as JSON (the caller adds what is its own).
Json construct_json(const ConstructRun& r);

}  // namespace hexcp::app
