// hexcp — construct: templates and plans.
#include "construct/templates.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "construct/builtin_templates.hpp"
#include "mesh/error.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/io.hpp"
#include "mesh/pillow.hpp"
#include "mesh/quad_mesh.hpp"
#include "symmetry/automorphisms.hpp"
#include "symmetry/quad_graph.hpp"
#include "mesh/vec3.hpp"

namespace hexcp::construct {

namespace {

Hex mirrored(const Hex& h) { return {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]}; }

/// The 8 symmetries of the unit square, acting on (x, y); z is kept.
Vec3 square_symmetry(int g, Vec3 p) {
  double x = p.x - 0.5, y = p.y - 0.5;
  if (g & 4) y = -y;
  for (int r = 0; r < (g & 3); ++r) std::swap(x, y), x = -x;
  return {x + 0.5, y + 0.5, p.z};
}

struct Mapping {
  std::vector<int> image;  ///< template label -> local role label
  bool reverses = false;
  int symmetry = 0;        ///< of the square, carrying the template's coordinates
  double residual = std::numeric_limits<double>::infinity();
};

/// Of the isomorphisms from the template's boundary onto the cell's
/// surface, the one whose images best match the coordinates.
Mapping best_mapping(const CellTemplate& t, const CellSurface& s) {
  sym::QuadGraph gt, gs;
  gt.build(t.mesh.quads);
  gs.build(s.quads);
  Mapping best;
  std::vector<int> local;
  for (int h = 0; h < gs.num_half_edges(); ++h)
    for (int mir = 0; mir < 2; ++mir) {
      if (!sym::extend_from_darts(gt, sym::QuadGraph::dart(0, false), gs, sym::QuadGraph::dart(h, mir), local))
        continue;
      Mapping m;
      m.image.assign(t.boundary_vertices, -1);
      for (int v = 0; v < gt.num_vertices(); ++v) m.image[gt.label(v)] = gs.label(local[v]);
      m.reverses = mir == 1;
      for (int g = 0; g < 8; ++g) {
        double r = 0;
        for (int v = 0; v < t.boundary_vertices; ++v)
          r += dist2(square_symmetry(g, t.mesh.points[v]), s.cube[m.image[v]]);
        if (r < m.residual) m.residual = r, m.symmetry = g;
      }
      if (best.image.empty() || m.residual < best.residual) best = std::move(m);  // the first, then better
    }
  return best;
}

/// Towards the cube's centre: where the pillow layer leaves room.
Vec3 shrink(Vec3 p) {
  constexpr double f = 0.75;
  return {0.5 + f * (p.x - 0.5), 0.5 + f * (p.y - 0.5), 0.5 + f * (p.z - 0.5)};
}

}  // namespace

void TemplateSet::add(MeshData data) {
  CellTemplate t;
  t.source = data.source;
  int nb = 0;  // the boundary's vertices come first
  for (const Quad& q : data.quads)
    for (int v : q) nb = std::max(nb, v + 1);
  MeshData surface = data;
  surface.hexes.clear();
  surface.hex_line.clear();
  if (nb > static_cast<int>(surface.points.size())) nb = static_cast<int>(surface.points.size());
  surface.points.resize(nb);
  if (!surface.point_line.empty()) surface.point_line.resize(nb);
  QuadMesh boundary = QuadMesh::from_data(surface);
  const std::vector<std::uint8_t> code = surface_code(boundary.quads());
  for (const CellType& c : cell_types())
    if (c.code == code) t.type = c.index;
  if (t.type < 0)
    throw InputError(t.source + ": its boundary (" + std::to_string(boundary.num_quads()) +
                     " quads) is no buffer cell's surface (hexcp buffer-cells lists them)");
  const int nv = static_cast<int>(data.points.size());
  const HexMeshReport r = check_hex_mesh(boundary, data.hexes, nv, 1);
  if (!r.valid)
    throw InputError(t.source + ": not a valid mesh of its boundary: " +
                     (r.failures.empty() ? std::string("no hexahedra") : r.failures.front()));
  t.mirrored = r.mirrored;
  t.boundary_vertices = boundary.num_vertices();
  t.mesh = std::move(data);
  t.mesh.quads = boundary.quads();
  for (auto& p : plans_) p.reset();
  for (CellTemplate& old : templates_)
    if (old.type == t.type) {
      if (t.mesh.hexes.size() < old.mesh.hexes.size()) old = std::move(t);
      return;
    }
  templates_.push_back(std::move(t));
}

TemplateSet TemplateSet::builtin() {
  TemplateSet s;
  for (const BuiltinTemplateFile* f = builtin_template_files; f->name; ++f) {
    std::istringstream in(f->text);
    s.add(read_medit(in, std::string("builtin:") + f->name));
  }
  return s;
}

TemplateSet TemplateSet::load_dir(const std::string& dir) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir + ": not a directory of templates");
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".mesh") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  TemplateSet s;
  for (const std::string& f : files) s.add(read_mesh(f));
  if (s.templates_.empty()) throw InputError(dir + ": no .mesh template in it");
  return s;
}

const CellTemplate* TemplateSet::of_type(int t) const {
  for (const CellTemplate& c : templates_)
    if (c.type == t) return &c;
  return nullptr;
}

std::string TemplateSet::missing(CellFamily family) const {
  std::string s;
  for (const CellType& t : cell_types())
    if (t.representative.family == family && !of_type(t.index)) s += (s.empty() ? "" : ", ") + t.name() + " (" + t.describe() + ")";
  return s;
}

CellFamily TemplateSet::smaller_family() const {
  double best = std::numeric_limits<double>::infinity();
  CellFamily pick = CellFamily::Erickson;
  for (CellFamily f : {CellFamily::Erickson, CellFamily::Eppstein}) {
    if (!missing(f).empty()) continue;
    double sum = 0;
    int n = 0;
    for (const CellType& t : cell_types())
      if (t.representative.family == f) sum += static_cast<double>(of_type(t.index)->mesh.hexes.size() + t.quads), ++n;
    if (n && sum / n < best) best = sum / n, pick = f;
  }
  return pick;
}

const CellPlan& TemplateSet::plan(const CellConfig& config, bool pillow) const {
  auto& slot = plans_[config.key() * 2 + (pillow ? 1 : 0)];
  if (slot) return *slot;
  const CellType& type = type_of(config.key());
  const CellTemplate* t = of_type(type.index);
  if (!t) throw std::runtime_error("no template for " + type.name() + " (" + type.describe() + ")");
  const CellSurface s = cell_surface(config);
  const Mapping m = best_mapping(*t, s);
  if (m.image.empty()) throw std::logic_error(t->source + ": no isomorphism onto " + type.name() + "'s surface");
  auto p = std::make_unique<CellPlan>();
  p->from = t;
  p->keeps_roles = m.residual < 1e-9;
  const int nb = t->boundary_vertices, nv = static_cast<int>(t->mesh.points.size());
  for (Hex h : t->mesh.hexes) {
    for (int& v : h) v = v < nb ? m.image[v] : role::count + (v - nb);
    p->hexes.push_back(t->mirrored != m.reverses ? mirrored(h) : h);
  }
  for (int v = nb; v < nv; ++v) p->interior_cube.push_back(square_symmetry(m.symmetry, t->mesh.points[v]));
  p->interior = nv - nb;
  p->pillowed = pillow;
  if (pillow) {
    for (Vec3& c : p->interior_cube) c = shrink(c);
    const Pillowed pl = pillow_boundary(s.quads, p->hexes, role::count + p->interior);
    p->hexes = pl.hexes;
    for (int l : s.labels) p->interior_cube.push_back(shrink(s.cube[l]));  // copies, in label order
    p->interior = pl.num_vertices - role::count;
  }
  slot = std::move(p);
  return *slot;
}

}  // namespace hexcp::construct
