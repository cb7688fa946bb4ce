// hexcp — the command: quality lines and the --untangle option.
#include "app/geometry.hpp"

#include <charconv>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "geometry/placement.hpp"

namespace hexcp::app {

namespace {

/// The shortest decimal form that reads back as `x` (JSON: null if not finite).
std::string exact(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

std::string fixed3(double x) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(3) << x;
  return o.str();
}

}  // namespace

std::string quality_text(const QualityReport& q) {
  if (q.hexes == 0) return "no hexahedra";
  return "scaled Jacobian min " + fixed3(q.min) + ", max " + fixed3(q.max) + ", median " +
         fixed3(q.median) + "; " + std::to_string(q.inverted) + " inverted, " +
         std::to_string(q.degenerate) + " degenerate of " + std::to_string(q.hexes) +
         (q.hexes == 1 ? " hexahedron" : " hexahedra");
}

Json& add_quality_fields(Json& j, const QualityReport& q) {
  std::string worst = "[";
  for (std::size_t i = 0; i < q.worst.size(); ++i) {
    Json w;
    w.num("hex", q.worst[i].hex + 1).raw("scaled_jacobian", exact(q.worst[i].scaled_jacobian));
    if (i) worst += ',';
    worst += w.dump();
  }
  j.num("hexes", q.hexes);
  if (q.hexes > 0) j.raw("min", exact(q.min)).raw("max", exact(q.max)).raw("median", exact(q.median));
  else j.null("min").null("max").null("median");
  j.num("inverted", q.inverted)
      .num("degenerate", q.degenerate)
      .boolean("valid", q.valid())
      .raw("worst", worst + "]");
  return j;
}

Json quality_json(const QualityReport& q) {
  Json j;
  return add_quality_fields(j, q);
}

void add_untangle_options(po::options_description& desc) {
  desc.add_options()("untangle",
                     "move the interior vertices of each mesh written until every hexahedron is "
                     "valid (a positive scaled Jacobian, as VTK measures it), then raise the "
                     "minimum; see hexcp untangle")(
      "untangle-time-limit", po::value<std::string>()->default_value("10"),
      "with --untangle: at most S seconds per mesh");
}

bool SolutionGeometry::read(const po::variables_map& vm, const std::string& cmd) {
  untangle_ = vm.count("untangle") > 0;
  return seconds_option(vm, "untangle-time-limit", cmd, &options_.time_limit_s,
                        "only check the placement");
}

MeshData SolutionGeometry::place(const QuadMesh& boundary, const std::vector<Hex>& hexes,
                                 int num_vertices, std::string* line) {
  MeshData m = solution_mesh(boundary.points(), boundary.quads(), hexes, num_vertices);
  QualityReport q;
  std::string what;
  bool ok;
  if (untangle_) {
    const UntangleResult r = untangle(boundary.points(), hexes, num_vertices, options_);
    m.points = r.points;
    q = r.after;
    untangle_s_ += r.time_s;
    ok = r.success;
    what = ok ? "untangled: " : "NOT VALID (untangling failed: " + r.reason + "): ";
  } else {
    q = mesh_quality(m.points, hexes);
    ok = q.valid();
    what = ok ? "" : "not valid as placed (hexcp untangle, or --untangle): ";
  }
  lowest_min_ = placed_ == 0 ? q.min : std::min(lowest_min_, q.min);
  highest_min_ = placed_ == 0 ? q.min : std::max(highest_min_, q.min);
  ++placed_;
  if (ok) ++valid_;
  if (line) *line = what + quality_text(q);
  return m;
}

std::string SolutionGeometry::summary() const {
  if (placed_ == 0) return "";
  std::ostringstream o;
  o << "  quality: " << placed_ << (placed_ == 1 ? " mesh" : " meshes") << " written, " << valid_
    << " valid" << (untangle_ ? " (untangled, " + fixed3(untangle_s_) + " s)" : " as placed")
    << "; their minimum scaled Jacobians from " << fixed3(lowest_min_) << " to "
    << fixed3(highest_min_) << "\n";
  return o.str();
}

std::string SolutionGeometry::json() const {
  if (placed_ == 0) return "null";
  Json j;
  j.boolean("untangle", untangle_)
      .num("meshes", placed_)
      .num("valid", valid_)
      .real("lowest_min", lowest_min_)
      .real("highest_min", highest_min_)
      .real("untangle_time_s", untangle_s_);
  return j.dump();
}

}  // namespace hexcp::app
