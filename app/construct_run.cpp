// hexcp — the command: a construction run.
#include "app/construct_run.hpp"

#include <chrono>
#include <iomanip>
#include <ostream>

#include "app/geometry.hpp"
#include "construct/cell_types.hpp"
#include "geometry/untangle.hpp"
#include "mesh/ball_test.hpp"
#include "mesh/hex_mesh.hpp"

namespace hexcp::app {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The check and, up to the size limit, the ball test.
void check_construction(const QuadMesh& b, const construct::Construction& c, const ConstructRunOptions& o,
                        ConstructRun* r) {
  const HexMeshReport rep = check_hex_mesh(b, c.hexes, c.num_vertices, 3);
  if (!rep.valid) {
    const std::string first = rep.failures.empty() ? std::string() : rep.failures[0];
    r->error = o.pillow ? "the construction failed its check (" + first + "); please report it"
                        : "without the layer on the cells' quads the cells meet badly (" + first +
                              "): leave out --no-pillow";
    return;
  }
  if (static_cast<long>(c.hexes.size()) > o.ball_max_hexes) {
    r->ball = "not tested (over --ball-max-hexes " + std::to_string(o.ball_max_hexes) +
              "; a ball by the construction, docs/construct.md)";
    return;
  }
  if (!regina_available()) {
    r->ball = "not tested (this build has no Regina; a ball by the construction)";
    return;
  }
  std::string why;
  const BallAnswer a = regina_is_ball(c.hexes, c.num_vertices, &why);
  if (a == BallAnswer::Ball) r->ball = "ball (Regina)";
  else if (a == BallAnswer::Unknown) r->ball = "undecided (" + why + "; a ball by the construction)";
  else r->error = "the construction is not a ball (" + why + "); please report it";
}

void place(const QuadMesh& b, construct::Construction& c, const ConstructRunOptions& o, ConstructRun* r) {
  r->placed = mesh_quality(c.points, c.hexes);
  r->final_quality = r->placed;
  r->geometry = "the construction's coordinates";
  if (!o.untangle || o.untangle_time_s <= 0) return;
  if (static_cast<long>(c.hexes.size()) > o.untangle_max_hexes) {
    r->geometry += " (not untangled: over --untangle-max-hexes " + std::to_string(o.untangle_max_hexes) + ")";
    return;
  }
  if (r->placed.valid()) {
    r->geometry += " (every hexahedron valid: nothing to untangle)";
    return;
  }
  UntangleOptions uo;
  uo.time_limit_s = o.untangle_time_s;
  const auto t0 = std::chrono::steady_clock::now();
  const UntangleResult u = untangle(b.points(), c.hexes, c.num_vertices, uo, &c.points);
  r->untangle_s = seconds_since(t0);
  if (u.after.valid() || u.after.min > r->placed.min) {
    c.points = u.points;
    r->final_quality = u.after;
  }
  r->untangled = u.success;
  r->geometry = u.success ? "untangled" : "untangling failed (" + u.reason + "): the best placement kept";
}

}  // namespace

ConstructRun run_construct(const QuadMesh& boundary, const construct::TemplateSet& templates,
                           const ConstructRunOptions& options) {
  ConstructRun r;
  construct::ConstructOptions co;
  co.pillow = options.pillow;
  co.family = options.family;
  auto t0 = std::chrono::steady_clock::now();
  construct::Construction c = construct::erickson_construct(boundary, templates, co);
  r.construct_s = seconds_since(t0);
  r.stats = c.stats;
  t0 = std::chrono::steady_clock::now();
  check_construction(boundary, c, options, &r);
  r.check_s = seconds_since(t0);
  if (!r.error.empty()) return r;
  place(boundary, c, options, &r);
  r.mesh.source = boundary.source();
  r.mesh.points = std::move(c.points);
  r.mesh.quads = boundary.quads();
  r.mesh.hexes = std::move(c.hexes);
  return r;
}

void report_construct(const ConstructRun& r, std::ostream& out) {
  const construct::ConstructStats& s = r.stats;
  out << "construct: " << s.hexes << " hexahedra for " << s.quads << " quads (c = H/n = " << std::fixed
      << std::setprecision(2) << s.constant() << "): " << s.tet_hexes << " in the cone's " << 2 * s.quads
      << " tetrahedra, " << s.cell_hexes << " in the " << s.quads << " buffer cells (";
  const char* sep = "";
  for (std::size_t t = 0; t < s.cells_by_type.size(); ++t)
    if (s.cells_by_type[t]) out << sep << construct::cell_types()[t].name() << " x" << s.cells_by_type[t], sep = ", ";
  out << "); " << s.vertices << " vertices\n";
  out << "  " << s.three_odd_cells << " cells with three odd walls; apex "
      << (s.apex_sees_every_face ? "sees every face" : "does not see every face (the input is not star-shaped from it)")
      << "\n  " << (r.error.empty() ? "check: valid; " + r.ball : "FAILED: " + r.error) << "\n";
  if (r.error.empty())
    out << "  geometry: " << r.geometry << "; " << quality_text(r.final_quality) << "\n";
  out << "  " << std::setprecision(3) << r.construct_s << " s to construct, " << r.check_s << " s to check, "
      << r.untangle_s << " s to untangle\n";
  out.unsetf(std::ios::floatfield);
}

Json construct_json(const ConstructRun& r) {
  const construct::ConstructStats& s = r.stats;
  std::vector<long long> by_type(s.cells_by_type.begin(), s.cells_by_type.end());
  Json j;
  j.boolean("valid", r.error.empty())
      .str("error", r.error)
      .num("quads", s.quads)
      .num("hexes", s.hexes)
      .num("vertices", s.vertices)
      .real("constant", s.constant())
      .num("tet_hexes", s.tet_hexes)
      .num("cell_hexes", s.cell_hexes)
      .nums("cells_by_type", by_type)
      .num("three_odd_cells", s.three_odd_cells)
      .boolean("apex_sees_every_face", s.apex_sees_every_face)
      .str("ball", r.ball)
      .str("geometry", r.geometry)
      .boolean("untangled", r.untangled)
      .real("construct_s", r.construct_s)
      .real("check_s", r.check_s)
      .real("untangle_s", r.untangle_s);
  if (r.error.empty()) j.object("quality", quality_json(r.final_quality));
  return j;
}

}  // namespace hexcp::app
