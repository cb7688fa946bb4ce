// hexcp — the command: info, check and convert.
#include <algorithm>
#include <iostream>

#include "app/commands.hpp"
#include "app/json.hpp"
#include "app/options.hpp"
#include "mesh/error.hpp"
#include "mesh/ball_test.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/io.hpp"
#include "mesh/problem.hpp"
#include "mesh/quad_mesh.hpp"
#include "mesh/links.hpp"
#include "mesh/topology.hpp"
#include "symmetry/automorphisms.hpp"
#include "model/hex_space.hpp"

namespace hexcp::app {

namespace {

/// What can be said about the existence of a hexahedral mesh.
std::string existence(const QuadMesh& m, bool* exists_known, bool* exists) {
  *exists_known = false;
  *exists = false;
  const bool sphere = m.components().size() == 1 && m.components()[0].genus == 0;
  if (m.num_quads() % 2 == 1) {
    *exists_known = true;
    return "no hexahedral mesh exists: the boundary has an odd number of quads, and every set "
           "of hexahedra is bounded by an even number";
  }
  if (sphere) {
    *exists_known = *exists = true;
    return "a hexahedral mesh of the ball exists: a sphere with an even number of quads "
           "(Thurston 1993, Mitchell 1996)";
  }
  if (m.bipartite()) {
    *exists_known = *exists = true;
    return "a hexahedral mesh exists for any domain this surface bounds: its vertex graph is "
           "bipartite, so every cycle is even, and Erickson's condition (2014: every "
           "null-homologous cycle of the boundary has even length) holds";
  }
  return "undecided: by Erickson (2014) a mesh of the domain exists iff every cycle of the "
         "boundary graph that is null-homologous in the domain has even length; this surface "
         "has odd cycles, and whether one bounds depends on the domain";
}

/// Whether a topological rule is posted by default, whether it is sound
/// for the domain this surface bounds (-1: cannot tell), and why.
/// The surface's figures and verdicts, for `hexcp info`.
struct SurfaceInfo {
  bool known = false, exists = false;
  std::string verdict;
  /// The rules whose soundness depends on the boundary, with their verdicts.
  std::vector<std::pair<const RuleDescriptor*, RuleVerdict>> rules;
  std::vector<int> genus, component_quads;
  std::vector<std::string> parity;
  // The automorphism group (symmetry/automorphisms.hpp); order 0: too large to list.
  long group_order = 0, orientation_preserving = 0;
  std::vector<std::vector<long>> vertex_orbits, quad_orbits;  ///< 1-based members
};

/// The group's order and its orbits of vertices and quads, 1-based.
void symmetry_info(const QuadMesh& m, SurfaceInfo* info) {
  std::vector<sym::SurfaceMap> group;
  try {
    group = sym::automorphisms(m);
  } catch (const std::length_error&) {
    return;  // more than a million elements (many isomorphic components)
  }
  info->group_order = static_cast<long>(group.size());
  for (const auto& g : group) info->orientation_preserving += g.preserves_orientation;
  sym::QuadGraph qg;
  if (!qg.build(m.quads())) return;
  const sym::Orbits o = sym::orbits(qg, group);
  info->vertex_orbits.resize(o.num_vertex_orbits);
  info->quad_orbits.resize(o.num_quad_orbits);
  for (std::size_t v = 0; v < o.vertex.size(); ++v)
    if (o.vertex[v] >= 0) info->vertex_orbits[o.vertex[v]].push_back(static_cast<long>(v) + 1);
  for (std::size_t q = 0; q < o.quad.size(); ++q) info->quad_orbits[o.quad[q]].push_back(static_cast<long>(q) + 1);
}

SurfaceInfo surface_info(const QuadMesh& m, const Problem& pb) {
  SurfaceInfo info;
  info.verdict = existence(m, &info.known, &info.exists);
  const RuleSet defaults = resolve_rules(pb, ModelOptions{});
  for (const RuleDescriptor& r : rule_registry())
    if (r.soundness) info.rules.emplace_back(&r, rule_verdict(r, m, defaults.has(r.name)));
  for (auto& c : m.components()) {
    info.genus.push_back(c.genus);
    info.component_quads.push_back(static_cast<int>(c.quads.size()));
    info.parity.push_back(c.quads.size() % 2 ? "odd" : "even");
  }
  symmetry_info(m, &info);
  return info;
}

void sound_json(Json& j, const std::string& k, int s) {
  if (s < 0) j.null(k);
  else j.boolean(k, s == 1);
}

void print_info_json(const std::string& file, const QuadMesh& m, const Problem& pb,
                     const SurfaceInfo& info) {
  Json j;
  j.str("file", file)
      .num("vertices", m.num_vertices())
      .num("edges", m.num_edges())
      .num("quads", m.num_quads())
      .num("components", static_cast<long long>(m.components().size()))
      .nums("genus", info.genus)
      .nums("component_quads", info.component_quads)
      .strs("quad_parity", info.parity)
      .boolean("bipartite", m.bipartite())
      .boolean("bounds_balls", m.bounds_balls())
      .boolean("outward_known", m.outward_known())
      .num("reoriented_quads", m.reoriented_quads());
  if (info.known) j.boolean("mesh_exists", info.exists);
  else j.null("mesh_exists");
  j.str("existence", info.verdict).strs("obstructions", pb.obstructions());
  for (const auto& [r, v] : info.rules) {
    std::string key = r->flag;
    std::replace(key.begin(), key.end(), '-', '_');
    j.boolean(key + "_default", v.on);
    sound_json(j, key + "_sound", v.sound);
    j.str(key + "_reason", v.reason);
  }
  j.num("automorphisms", info.group_order)
      .num("orientation_preserving", info.orientation_preserving)
      .num_lists("vertex_orbits", info.vertex_orbits)
      .num_lists("quad_orbits", info.quad_orbits);
  std::cout << j.dump() << "\n";
}

void print_symmetry_text(const SurfaceInfo& info) {
  if (info.group_order == 0) {
    std::cout << "  automorphisms: more than a million (not listed)\n";
    return;
  }
  std::cout << "  automorphisms: " << info.group_order << " (" << info.orientation_preserving
            << " keep the orientation); orbits of vertices " << info.vertex_orbits.size() << ", of quads "
            << info.quad_orbits.size() << "\n";
  for (const auto& [name, orbits] : {std::pair{"vertex", &info.vertex_orbits}, std::pair{"quad", &info.quad_orbits}})
    for (const auto& o : *orbits) {
      std::cout << "    " << name << " orbit (" << o.size() << "):";
      for (long x : o) std::cout << " " << x;
      std::cout << "\n";
    }
}

void print_info_text(const std::string& file, const QuadMesh& m, const Problem& pb,
                     const SurfaceInfo& info) {
  std::cout << file << ":\n"
            << "  vertices " << m.num_vertices() << ", edges " << m.num_edges() << ", quads "
            << m.num_quads() << "\n"
            << "  components " << m.components().size() << "\n";
  for (size_t c = 0; c < m.components().size(); ++c) {
    const auto& k = m.components()[c];
    std::cout << "    component " << c + 1 << ": " << k.vertices.size() << " vertices, "
              << k.num_edges << " edges, " << k.quads.size() << " quads (" << info.parity[c]
              << "), Euler characteristic " << k.euler << ", genus " << k.genus
              << (k.bipartite ? ", bipartite" : ", not bipartite");
    if (k.nesting > 0) std::cout << ", inside " << k.nesting << " other component(s)";
    std::cout << "\n";
  }
  std::cout << "  vertex graph " << (m.bipartite() ? "bipartite" : "not bipartite") << "\n"
            << "  orientation: "
            << (m.outward_known() ? "outward (from coordinates)"
                                  : "consistent (coordinates too flat to tell outward)")
            << (m.reoriented_quads()
                    ? ", " + std::to_string(m.reoriented_quads()) + " quads reversed"
                    : "")
            << "\n  " << info.verdict << "\n";
  for (auto& o : pb.obstructions()) std::cout << "  no valid combinatorial mesh: " << o << "\n";
  std::cout << "  search rules:\n";
  for (const auto& [r, v] : info.rules) std::cout << "    " << r->name << ": " << v.reason << "\n";
  print_symmetry_text(info);
}

/// What `hexcp check` found in one solution file.
struct CheckedSolution {
  HexMeshReport mesh;
  PinchReport pinches;  ///< of a mesh that passes check_hex_mesh
  TopologyReport topology;
  BallAnswer ball = BallAnswer::Unknown;
  std::string read_error;  ///< the file could not be read (nothing else is set)
  bool valid = false;        ///< readable and a valid mesh of the boundary
  bool topology_ok = true;   ///< --topology: both invariants hold, and not shown a non-ball
  bool bad = false;          ///< counts as a failure (exit 1)
};

CheckedSolution check_solution(const QuadMesh& b, const std::string& file, bool topology) {
  CheckedSolution c;
  try {
    MeshData d = read_mesh(file);
    const int nv = static_cast<int>(d.points.size());
    c.mesh = check_hex_mesh(b, d.hexes, nv);
    if (c.mesh.valid) c.pinches = find_pinches(d.hexes, b.num_vertices());
    if (topology) c.topology = check_topology(b.quads(), d.hexes, nv);
    // A 3-ball? Only meaningful for a valid mesh (shelling, then Regina).
    if (topology && c.mesh.valid)
      c.ball = ball_by_shelling(d.hexes) ? BallAnswer::Ball : regina_is_ball(d.hexes, nv);
  } catch (const InputError& e) {
    c.read_error = e.what();
  }
  // A pinched "mesh" is no mesh of a domain in R^3 (mesh/links.hpp).
  c.valid = c.read_error.empty() && c.mesh.valid && !c.pinches.pinched();
  // On a boundary of balls both invariants are necessary: a mesh that
  // fails one is a mesh of another 3-manifold.
  const TopologyReport& t = c.topology;
  c.topology_ok = !topology || !c.read_error.empty() ||
                  (t.bipartite && t.even_2cycles && c.ball != BallAnswer::NotBall);
  c.bad = !c.valid || (!c.topology_ok && b.bounds_balls());
  return c;
}

std::string topology_line(const CheckedSolution& c, bool balls) {
  const TopologyReport& t = c.topology;
  std::string l = std::string("vertex graph ") + (t.bipartite ? "bipartite" : "NOT bipartite") +
                  "; " +
                  (t.even_2cycles ? "every 2-cycle has an even number of quads"
                                  : "a 2-cycle with an odd number of quads (" +
                                        std::to_string(t.odd_cycle_quads) + ")") +
                  " (" + std::to_string(t.quads) + " quads, 2-cycle space of dimension " +
                  std::to_string(t.cycle_rank) + ")";
  if (!c.topology_ok && balls) l += ": NOT A MESH OF A BALL";
  l += std::string("; a 3-ball: ") +
       (c.ball == BallAnswer::Ball      ? "yes"
        : c.ball == BallAnswer::NotBall ? "NO"
                                        : "cannot tell (no Regina in this build)");
  return l;
}

std::vector<long> one_based(const std::vector<int>& v) {
  std::vector<long> out;
  for (int x : v) out.push_back(x + 1);
  return out;
}

/// Edges as pairs of 1-based vertex numbers.
std::vector<std::vector<long>> one_based_edges(const std::vector<std::array<int, 2>>& e) {
  std::vector<std::vector<long>> out;
  for (auto [a, b] : e) out.push_back({a + 1L, b + 1L});
  return out;
}

/// "pinched at vertices 4 8 and edges 4-8 (not a manifold: ...)", 1-based as in the file.
std::string pinch_line(const PinchReport& p) {
  std::string l = "pinched (two groups of hexahedra meet only at a vertex or along an edge) at";
  if (!p.vertices.empty()) {
    l += p.vertices.size() == 1 ? " vertex" : " vertices";
    for (int v : p.vertices) l += " " + std::to_string(v + 1);
  }
  if (!p.edges.empty()) {
    l += std::string(p.vertices.empty() ? "" : " and") + (p.edges.size() == 1 ? " edge" : " edges");
    for (auto [a, b] : p.edges) l += " " + std::to_string(a + 1) + "-" + std::to_string(b + 1);
  }
  return l;
}

std::vector<std::string> failures_of(const CheckedSolution& c) {
  std::vector<std::string> f = c.mesh.failures;
  if (c.pinches.pinched()) f.push_back(pinch_line(c.pinches));
  return f;
}

void print_check_json(const std::string& file, const CheckedSolution& c, bool topology) {
  Json j;
  j.str("file", file).boolean("valid", c.valid);
  if (!c.read_error.empty()) {
    j.strs("failures", {c.read_error});
  } else {
    const HexMeshReport& r = c.mesh;
    j.num("hexes", r.hexes)
        .num("vertices", r.vertices)
        .num("interior_vertices", r.interior_vertices)
        .num("edges", r.edges)
        .num("faces", r.faces)
        .num("euler", r.euler)
        .boolean("mirrored", r.mirrored)
        .boolean("pinched", c.pinches.pinched())
        .nums("pinched_vertices", one_based(c.pinches.vertices))
        .num_lists("pinched_edges", one_based_edges(c.pinches.edges))
        .strs("failures", failures_of(c));
    if (topology)
      j.boolean("bipartite", c.topology.bipartite)
          .boolean("even_2cycles", c.topology.even_2cycles)
          .num("odd_2cycle_quads", c.topology.odd_cycle_quads)
          .num("z2_cycle_rank", c.topology.cycle_rank)
          .boolean("topology_ok", c.topology_ok)
          .raw("ball", c.ball == BallAnswer::Ball      ? "true"
                       : c.ball == BallAnswer::NotBall ? "false"
                                                       : "null");
  }
  std::cout << j.dump() << "\n";
}

void print_check_text(const std::string& s, const CheckedSolution& c, bool topology, bool balls) {
  const HexMeshReport& r = c.mesh;
  if (!c.read_error.empty()) {
    std::cerr << "hexcp check: " << c.read_error << "\n";
    return;
  }
  if (r.valid && c.pinches.pinched()) {
    std::cout << s << ": INVALID: " << pinch_line(c.pinches) << "\n";
  } else if (c.valid) {
    std::cout << s << ": valid: " << r.hexes << (r.hexes == 1 ? " hexahedron, " : " hexahedra, ")
              << r.interior_vertices
              << (r.interior_vertices == 1 ? " interior vertex" : " interior vertices")
              << ", Euler characteristic " << r.euler
              << (r.mirrored ? " (mirrored: every hexahedron is inverted)" : "") << "\n";
  } else {
    std::cout << s << ": INVALID (" << r.failures.size() << " failure"
              << (r.failures.size() == 1 ? "" : "s") << ")\n";
    for (auto& f : r.failures) std::cout << "  " << s << ": " << f << "\n";
  }
  if (topology) std::cout << "  " << s << ": topology: " << topology_line(c, balls) << "\n";
}

}  // namespace

int cmd_info(const std::vector<std::string>& args) {
  po::options_description desc("options");
  std::string file;
  desc.add_options()("boundary", po::value(&file)->required(), "the quad surface")(
      "json", "print one JSON object");
  po::positional_options_description pos;
  pos.add("boundary", 1);
  po::variables_map vm;
  int status;
  if (!parse("info", "BOUNDARY [--json]", args, desc, pos, vm, &status)) return status;
  try {
    const QuadMesh m = QuadMesh::from_data(read_mesh(file));
    const Problem pb(m, Limits{0, 0});
    const SurfaceInfo info = surface_info(m, pb);
    if (vm.count("json")) print_info_json(file, m, pb, info);
    else print_info_text(file, m, pb, info);
    return 0;
  } catch (const InputError& e) {
    std::cerr << "hexcp info: " << e.what() << "\n";
    return exit_usage;
  }
}

int cmd_check(const std::vector<std::string>& args) {
  po::options_description desc("options");
  std::string file;
  std::vector<std::string> sols;
  desc.add_options()("boundary", po::value(&file)->required(), "the quad surface")(
      "solution", po::value(&sols)->required(), "hexahedral meshes to check")(
      "json", "print one JSON object per solution file")(
      "topology",
      "also check the topological invariants of meshes of balls: a bipartite vertex graph and "
      "no 2-cycle with an odd number of quads (on a boundary of balls, failing one is an error)");
  po::positional_options_description pos;
  pos.add("boundary", 1).add("solution", -1);
  po::variables_map vm;
  int status;
  if (!parse("check", "BOUNDARY SOLUTION... [--json] [--topology]", args, desc, pos, vm, &status))
    return status;
  const bool json = vm.count("json") > 0, topology = vm.count("topology") > 0;
  QuadMesh b;
  try {
    b = QuadMesh::from_data(read_mesh(file));
  } catch (const InputError& e) {
    std::cerr << "hexcp check: " << e.what() << "\n";
    return exit_usage;
  }
  int bad = 0, unreadable = 0;
  for (const auto& s : sols) {
    const CheckedSolution c = check_solution(b, s, topology);
    bad += c.bad;
    unreadable += !c.read_error.empty();
    if (json) print_check_json(s, c, topology);
    else print_check_text(s, c, topology, b.bounds_balls());
  }
  return unreadable ? exit_usage : bad ? 1 : 0;
}

int cmd_convert(const std::vector<std::string>& args) {
  po::options_description desc("options");
  std::string in, out;
  desc.add_options()("input", po::value(&in)->required(), "input file (.mesh, .obj, .off)")(
      "output", po::value(&out)->required(), "output file (.mesh, .vtk, .obj, .off)");
  po::positional_options_description pos;
  pos.add("input", 1).add("output", 1);
  po::variables_map vm;
  int status;
  if (!parse("convert", "IN OUT", args, desc, pos, vm, &status)) return status;
  try {
    const MeshData m = read_mesh(in);
    check_output_file(out);
    write_mesh(out, m);
    return 0;
  } catch (const InputError& e) {
    std::cerr << "hexcp convert: " << e.what() << "\n";
    return exit_usage;
  } catch (const std::exception& e) {
    std::cerr << "hexcp convert: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace hexcp::app
