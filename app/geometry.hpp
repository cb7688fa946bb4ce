// hexcp — the command: geometry of the meshes written, shared by `quality`,
// `untangle`, and the `--untangle` option of the commands that write
// solutions (`search`, `bound`).
//
// A solution is written with Laplacian coordinates for its interior
// vertices (geometry/placement.hpp), or, with --untangle, with the coordinates
// geometry/untangle.hpp finds. Either way its quality (scaled Jacobian as VTK
// measures it, geometry/quality.hpp) is reported on its line and tallied for
// the run's summary ("quality" in --json).
#pragma once

#include <string>
#include <vector>

#include "app/json.hpp"
#include "app/options.hpp"
#include "mesh/quad_mesh.hpp"
#include "geometry/quality.hpp"
#include "geometry/untangle.hpp"

namespace hexcp::app {

/// "min 0.312, max 1, median 0.75; 0 inverted, 0 degenerate of 12 hexahedra"
std::string quality_text(const QualityReport& q);
/// {"hexes":..,"min":..,"max":..,"median":..,"inverted":..,"degenerate":..,
///  "valid":..,"worst":[{"hex":1-based,"scaled_jacobian":..},...]}
Json quality_json(const QualityReport& q);
/// The same fields, added to `j`.
Json& add_quality_fields(Json& j, const QualityReport& q);

/// --untangle, --untangle-time-limit.
void add_untangle_options(po::options_description& desc);

/// The meshes a run writes: placed (and untangled with --untangle), their
/// quality tallied.
class SolutionGeometry {
 public:
  /// Reads the options above; prints "hexcp CMD: ..." and returns false on
  /// a bad value.
  bool read(const po::variables_map& vm, const std::string& cmd);

  /// The mesh to write for `hexes` (boundary vertices first, num_vertices
  /// in all); `line` (if not null) gets its quality, e.g. "untangled: min
  /// 0.31, ..." or "NOT VALID (untangling failed: ...): min -0.2, ...".
  MeshData place(const QuadMesh& boundary, const std::vector<Hex>& hexes, int num_vertices,
                 std::string* line = nullptr);

  /// "  quality: 5 meshes written, 5 valid (untangled, 0.2 s); their
  /// minimum scaled Jacobians from 0.31 to 1.000" (with its newline), or ""
  /// if none was placed.
  std::string summary() const;
  /// The tally as a JSON object (null if no mesh was placed).
  std::string json() const;
  /// With --untangle, some mesh had no valid placement found.
  bool failed() const { return untangle_ && placed_ > valid_; }

 private:
  bool untangle_ = false;
  UntangleOptions options_;
  long placed_ = 0, valid_ = 0;
  double lowest_min_ = 0, highest_min_ = 0, untangle_s_ = 0;
};

}  // namespace hexcp::app
