// hexcp — construct: the cell types.
#include "construct/cell_types.hpp"

#include <algorithm>

#include "symmetry/canonical_code.hpp"
#include "symmetry/quad_graph.hpp"

namespace hexcp::construct {

std::vector<std::uint8_t> surface_code(const std::vector<Quad>& quads) {
  sym::QuadGraph g;
  if (!g.build(quads) || g.num_vertices() > sym::Canonizer::max_vertices) return {};
  std::vector<std::uint8_t> code(sym::Canonizer::code_size(g.num_quads()));
  sym::Canonizer c;
  c.canonical(g, code.data());
  return code;
}

std::string CellType::describe() const {
  const int s = representative.odd_count();
  return std::string(family_name(representative.family)) + ", " + std::to_string(quads) + " quads, " + std::to_string(vertices) + " vertices, " +
         std::to_string(s) + (s == 1 ? " odd wall" : " odd walls") + ", the diagonal joining corners of colour " +
         std::to_string(representative.colour(representative.diagonal));
}

namespace {

std::vector<CellType> make_types() {
  std::vector<CellType> types;
  for (CellFamily f : {CellFamily::Erickson, CellFamily::Eppstein})
  for (const CellConfig& c : all_configs(f)) {
    const CellSurface s = cell_surface(c);
    const std::vector<std::uint8_t> code = surface_code(s.quads);
    auto it = std::find_if(types.begin(), types.end(), [&](const CellType& t) { return t.code == code; });
    if (it != types.end()) {
      it->config_keys.push_back(c.key());
      continue;
    }
    CellType t;
    t.index = static_cast<int>(types.size());
    t.representative = c;
    t.config_keys = {c.key()};
    t.code = code;
    t.quads = static_cast<int>(s.quads.size());
    t.vertices = static_cast<int>(s.labels.size());
    sym::QuadGraph g;
    g.build(s.quads);
    std::vector<std::uint8_t> buf(code.size());
    std::vector<int> canon;
    sym::Canonizer().canonical(g, buf.data(), &canon);
    t.canon_of_local.assign(role::count, -1);
    for (int v = 0; v < g.num_vertices(); ++v) t.canon_of_local[g.label(v)] = canon[v];
    types.push_back(std::move(t));
  }
  return types;
}

}  // namespace

const std::vector<CellType>& cell_types() {
  static const std::vector<CellType> types = make_types();
  return types;
}

const CellType& type_of(int config_key) {
  for (const CellType& t : cell_types())
    if (std::find(t.config_keys.begin(), t.config_keys.end(), config_key) != t.config_keys.end()) return t;
  return cell_types().front();  // an even configuration: none is asked for
}

MeshData canonical_cell_mesh(const CellType& t) {
  const CellSurface s = cell_surface(t.representative);
  MeshData m;
  m.source = t.name();
  m.points.resize(t.vertices);
  for (int l : s.labels) m.points[t.canon_of_local[l]] = s.cube[l];
  for (const Quad& q : s.quads)
    m.quads.push_back({t.canon_of_local[q[0]], t.canon_of_local[q[1]], t.canon_of_local[q[2]],
                       t.canon_of_local[q[3]]});
  return m;
}

}  // namespace hexcp::construct
