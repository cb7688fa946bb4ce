// hexcp tests: simplifying a mesh by remeshing cavities (simplify/cavity_simplify.hpp,
// thesis 4.2) and the outside relations the cavity's search starts from.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstring>
#include <optional>
#include <random>
#include <tuple>
#include <set>

#include "mesh/ball_test.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/hex_pattern.hpp"
#include "mesh/pillow.hpp"
#include "mesh/vec3.hpp"
#include "geometry/placement.hpp"
#include "geometry/quality.hpp"
#include "shelling/mesh_search.hpp"
#include "simplify/cavity.hpp"
#include "simplify/cavity_simplify.hpp"
#include "search_util.hpp"

using namespace hexcp;
using namespace hexcp::test;

namespace {

/// Hexahedron k of a valid mesh pillowed: its 8 corners copied (new labels
/// from nv), one hexahedron between each of its faces and the copy, and the
/// copy in its place (6 hexahedra more, 8 interior vertices more).
std::vector<Hex> pillowed(const QuadMesh& b, std::vector<Hex> hexes, int k, int nv) {
  const Hex h = hexes[k];
  auto copy = [&](int v) { return nv + static_cast<int>(std::find(h.begin(), h.end(), v) - h.begin()); };
  for (const Quad& q : hex_faces(h)) hexes.push_back({copy(q[0]), copy(q[1]), copy(q[2]), copy(q[3]), q[0], q[1], q[2], q[3]});
  for (int i = 0; i < 8; ++i) hexes[k][i] = nv + i;
  std::string why;
  if (!valid_ball_mesh(b, hexes, nv + 8, &why))  // the buffer the other way round
    for (std::size_t j = hexes.size() - 6; j < hexes.size(); ++j) {
      const Hex x = hexes[j];
      hexes[j] = {x[4], x[5], x[6], x[7], x[0], x[1], x[2], x[3]};
    }
  REQUIRE(valid_ball_mesh(b, hexes, nv + 8, &why));
  return hexes;
}

/// The one mesh of `name` with at most h hexahedra and no interior vertex.
std::vector<Hex> small_mesh(const QuadMesh& b, int h) {
  const Found f = search(Problem(b, Limits{h, 0}));
  REQUIRE(f.meshes.size() == 1);
  return f.meshes[0];
}

}  // namespace

TEST_CASE("simplify: the pillowed cube loses its buffer layer, and every step is a valid ball") {
  const QuadMesh cube = boundary("cube.mesh");
  const std::vector<Hex> start = pillowed(cube, small_mesh(cube, 1), 0, 8);
  std::string why;
  SimplifyOptions o;
  o.max_cavity = 7;
  o.time_limit_s = 20;
  int steps = 0;
  SimplifyStats st;
  const SimplifyMesh res = simplify_mesh(cube, SimplifyMesh{start, 16, {}}, o, &st, [&](const SimplifyMesh& m, const SimplifyStep&) {
    ++steps;
    std::string w;
    CHECK(valid_ball_mesh(cube, m.hexes, m.num_vertices, &w));
  });
  const std::vector<Hex>& out = res.hexes;
  const int nv = res.num_vertices;
  CHECK(st.hexes_before == 7);
  CHECK(st.hexes_after == static_cast<int>(out.size()));
  CHECK(out.size() < 7);
  CHECK(st.replaced == static_cast<std::uint64_t>(steps));
  CHECK(st.replaced >= 1);
  CHECK(valid_ball_mesh(cube, out, nv, &why));
  CHECK(nv == st.vertices_after);
  // Labels compact: every label below nv is used.
  std::vector<char> used(nv, 0);
  for (const Hex& h : out)
    for (int v : h) used.at(v) = 1;
  CHECK(std::count(used.begin(), used.end(), 1) == nv);
}

TEST_CASE("simplify: a pillowed hexahedron inside a block comes back, compatible with its neighbour") {
  // The cavity that helps is the pillow (7 hexahedra) and not the other
  // hexahedron: its remeshing by one hexahedron must fit the neighbour
  // (the outside relations).
  const QuadMesh block = boundary("block_2x1x1.mesh");
  const std::vector<Hex> start = pillowed(block, small_mesh(block, 2), 0, block.num_vertices());
  REQUIRE(start.size() == 8);
  SimplifyOptions o;
  o.max_cavity = 7;
  o.time_limit_s = 60;
  o.stop_at = 2;  // the block's smallest mesh
  SimplifyStats st;
  const SimplifyMesh res = simplify_mesh(block, SimplifyMesh{start, block.num_vertices() + 8, {}}, o, &st);
  const std::vector<Hex>& out = res.hexes;
  const int nv = res.num_vertices;
  std::string why;
  CHECK(valid_ball_mesh(block, out, nv, &why));
  CHECK(out.size() == 2);
  CHECK(nv == block.num_vertices());
}

TEST_CASE("simplify: a one-hexahedron mesh stays as it is") {
  const QuadMesh cube = boundary("cube.mesh");
  const Found one = search(Problem(cube, Limits{1, 0}));
  REQUIRE(one.meshes.size() == 1);
  SimplifyOptions o;
  o.time_limit_s = 1;
  const SimplifyMesh out = simplify_mesh(cube, SimplifyMesh{one.meshes[0], 8, {}}, o);
  CHECK(out.hexes == one.meshes[0]);
  CHECK(out.num_vertices == 8);
}

TEST_CASE("simplify: the outside relations make the model refuse what the outside forbids") {
  // An edge the boundary has anyway changes nothing; the one hexahedron's
  // interior diagonal (v0, v6) declared a quad diagonal of an outside
  // hexahedron leaves no mesh (a pair is in one relation at most).
  const QuadMesh cube = boundary("cube.mesh");
  const Quad q = cube.quads()[0];
  const Problem pb(cube, Limits{1, 0}, {{q[0], q[1], 0}});  // an edge again: allowed
  CHECK(search(pb).meshes.size() == 1);
  const Hex h = search(Problem(cube, Limits{1, 0})).meshes[0][0];
  // the hexahedron's interior diagonal, a quad diagonal outside
  const Problem clash(cube, Limits{1, 0}, {{h[0], h[6], 1}});
  CHECK(search(clash).meshes.empty());
  CHECK_THROWS_AS(Problem(cube, Limits{1, 0}, {{0, 99, 0}}), std::invalid_argument);
  CHECK_THROWS_AS(Problem(cube, Limits{1, 0}, {{0, 1, 3}}), std::invalid_argument);
}

namespace {

/// Every face-connected set of hexahedra of `hexes` (at most 16), as bit masks.
std::vector<unsigned> connected_subsets(const std::vector<Hex>& hexes, int nv) {
  const MeshIndex index(hexes, nv);
  const int n = static_cast<int>(hexes.size());
  std::vector<unsigned> adj(n, 0);
  for (const auto& [key, ks] : index.face_hexes)
    if (ks.size() == 2) adj[ks[0]] |= 1u << ks[1], adj[ks[1]] |= 1u << ks[0];
  std::vector<unsigned> out;
  for (unsigned m = 1; m < (1u << n); ++m) {
    unsigned reach = m & (~m + 1), last = 0;
    while (reach != last) {
      last = reach;
      for (int k = 0; k < n; ++k)
        if (reach >> k & 1) reach |= adj[k] & m;
    }
    if (reach == m) out.push_back(m);
  }
  return out;
}

/// The remeshings of a cavity the search lists (H <= |C| - 2, V <= the
/// cavity's interior vertices), with or without its context.
std::vector<std::vector<Hex>> remeshings(const std::vector<Hex>& hexes, const MeshIndex& index,
                                         const std::vector<int>& cavity, const CavitySurface& s,
                                         const QuadMesh& sphere, bool context) {
  const Problem::OutsidePairs pairs = context ? cavity_context(hexes, index, cavity, s) : Problem::OutsidePairs{};
  const Problem pb(sphere, Limits{static_cast<int>(cavity.size()) - 2, s.interior}, pairs);
  return search(pb).meshes;
}

/// Calls fn(block, hexes, index, cavity, surface, sphere) for every
/// face-connected cavity of at least 3 hexahedra bounded by one sphere of
/// the block `name`, its mesh of h hexahedra with hexahedron k pillowed.
template <class Fn>
void for_each_cavity(const char* name, int h, int k, Fn&& fn) {
  CAPTURE(name);
  const QuadMesh block = boundary(name);
  const int nb = block.num_vertices();
  const std::vector<Hex> hexes = pillowed(block, small_mesh(block, h), k, nb);
  const MeshIndex index(hexes, nb + 8);
  for (unsigned mask : connected_subsets(hexes, nb + 8)) {
    std::vector<int> cavity;
    for (int j = 0; j < static_cast<int>(hexes.size()); ++j)
      if (mask >> j & 1) cavity.push_back(j);
    const CavitySurface s = cavity_surface(hexes, cavity);
    const std::optional<QuadMesh> sphere = surface_sphere(s);
    if (cavity.size() < 3 || !sphere) continue;
    CAPTURE(mask);
    fn(block, hexes, index, cavity, s, *sphere);
  }
}

/// Whether `inside` (over the sphere's labels and new ones) fits once put
/// in place of the cavity.
bool fits(const QuadMesh& block, const std::vector<Hex>& hexes, const std::vector<int>& cavity,
          const CavitySurface& s, const std::vector<Hex>& inside) {
  int n = 0;
  const std::vector<Hex> mesh = replace_cavity(hexes, cavity, s, inside, block.num_vertices(), &n);
  return check_hex_mesh(block, mesh, n, 1).valid;
}

/// Checks every cavity of the block `name` (its mesh of h hexahedra, k
/// pillowed): with the context the search lists exactly the remeshings that
/// fit once put back. Adds the counts of those that fit and do not.
void check_every_cavity(const char* name, int h, int k, int* fit, int* unfit) {
  for_each_cavity(name, h, k, [&](const QuadMesh& block, const std::vector<Hex>& hexes, const MeshIndex& index,
                                  const std::vector<int>& cavity, const CavitySurface& s, const QuadMesh& sphere) {
    std::set<Canon> fitting;  // up to the names of the new vertices
    for (const std::vector<Hex>& inside : remeshings(hexes, index, cavity, s, sphere, false)) {
      if (fits(block, hexes, cavity, s, inside)) fitting.insert(canonical(inside, sphere.num_vertices()));
      else ++*unfit;
    }
    const std::vector<std::vector<Hex>> listed = remeshings(hexes, index, cavity, s, sphere, true);
    std::set<Canon> got;
    for (const std::vector<Hex>& m : listed) got.insert(canonical(m, sphere.num_vertices()));
    CHECK(got == fitting);
    CHECK(listed.size() == fitting.size());
    *fit += static_cast<int>(fitting.size());
  });
}

}  // namespace

TEST_CASE("simplify: the context lists exactly the remeshings that fit the rest of the mesh") {
  // Every cavity of three pillowed blocks: without the context the search
  // lists remeshings that fail check_hex_mesh once put back (Figure 29's
  // kind); with it, exactly the ones that pass.
  int fit = 0, unfit = 0;
  check_every_cavity("block_2x1x1.mesh", 2, 0, &fit, &unfit);
  check_every_cavity("block_2x2x1.mesh", 4, 0, &fit, &unfit);
  check_every_cavity("block_3x1x1.mesh", 3, 1, &fit, &unfit);
  MESSAGE(fit << " remeshings fit, " << unfit << " do not");
  CHECK(unfit > 0);  // the context has something to do here
  CHECK(fit > 0);
}

namespace {

/// A geometric mesh of `name`: its mesh of h hexahedra and v interior
/// vertices (placed), pillowed, the inner copy shrunk towards the centroid.
SimplifyMesh geometric_pillowed(const QuadMesh& b, int h, int v) {
  const Found f = search(Problem(b, Limits{h, v}));
  REQUIRE(!f.meshes.empty());
  const int nv = b.num_vertices() + f.interior[0];
  std::vector<Vec3> points = place_interior_vertices(b.points(), f.meshes[0], nv);
  const Pillowed p = pillow_boundary(b.quads(), f.meshes[0], nv);
  Vec3 c{0, 0, 0};
  for (const Vec3& x : b.points()) c = c + (1.0 / b.num_vertices()) * x;
  points.resize(p.num_vertices);
  for (int u = 0; u < b.num_vertices(); ++u) points[p.copy_of[u]] = c + 0.6 * (b.points()[u] - c);
  for (int u = b.num_vertices(); u < nv; ++u) points[u] = c + 0.6 * (points[u] - c);
  SimplifyMesh m{p.hexes, p.num_vertices, points};
  REQUIRE(mesh_quality(m.points, m.hexes).valid());
  return m;
}

bool face_connected(const std::vector<Hex>& hexes, const std::vector<int>& cavity) {
  const MeshIndex index(hexes, 1 + [&] { int m = 0; for (const Hex& h : hexes) for (int v : h) m = std::max(m, v); return m; }());
  std::set<int> in(cavity.begin(), cavity.end()), reached{cavity[0]};
  std::vector<int> todo{cavity[0]};
  while (!todo.empty()) {
    const int k = todo.back();
    todo.pop_back();
    for (const Quad& q : hex_faces(hexes[k]))
      for (int o : index.face_hexes.at(quad_key(q)))
        if (in.count(o) && reached.insert(o).second) todo.push_back(o);
  }
  return reached.size() == in.size();
}

}  // namespace

TEST_CASE("simplify: cavities are face-connected, of the size asked, and fixed by the seed") {
  const QuadMesh b = boundary("block_2x2x2.mesh");
  const SimplifyMesh m = geometric_pillowed(b, 8, 1);  // 8 + 24 hexahedra
  const MeshIndex index(m.hexes, m.num_vertices);
  for (bool compact : {false, true})
    for (int n = 1; n <= 20; ++n)
      for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        CAPTURE(n);
        CAPTURE(seed);
        std::mt19937_64 r1(seed), r2(seed);
        const int start = static_cast<int>(seed % m.hexes.size());
        const std::vector<int> c = grow_cavity(m.hexes, index, {start}, n, r1, compact);
        CHECK(c == grow_cavity(m.hexes, index, {start}, n, r2, compact));
        CHECK(static_cast<int>(c.size()) == n);
        CHECK(std::set<int>(c.begin(), c.end()).size() == c.size());
        CHECK(face_connected(m.hexes, c));
      }
  // The stars: every hexahedron around the vertex, or along the edge.
  const int centre = b.num_vertices();  // the block's interior vertex, inside the pillow
  CHECK(vertex_star(index, centre).size() == 8);
  const Hex& h = m.hexes[vertex_star(index, centre)[0]];
  int other = -1;
  for (const auto& e : cube::edges)
    if (h[e[0]] == centre) other = h[e[1]];
    else if (h[e[1]] == centre) other = h[e[0]];
  REQUIRE(other >= 0);
  CHECK(edge_star(m.hexes, index, centre, other).size() == 4);
}

TEST_CASE("simplify: the whole mesh as a cavity takes the pillowed cube to 1 and the pillowed block to 2") {
  for (const auto& [name, h, want] : {std::tuple{"cube.mesh", 1, 1}, std::tuple{"block_2x1x1.mesh", 2, 2}}) {
    CAPTURE(name);
    const QuadMesh b = boundary(name);
    const SimplifyMesh in = geometric_pillowed(b, h, 0);
    CHECK(in.hexes.size() == static_cast<std::size_t>(h + b.num_quads()));  // 7 and 12
    SimplifyOptions o;
    o.cavity.resize(in.hexes.size());
    for (std::size_t k = 0; k < in.hexes.size(); ++k) o.cavity[k] = static_cast<int>(k);
    o.cavity_time_s = 30;
    SimplifyStats st;
    const SimplifyMesh out = simplify_mesh(b, in, o, &st);
    CHECK(static_cast<int>(out.hexes.size()) == want);
    CHECK(out.num_vertices == b.num_vertices());
    REQUIRE(st.steps.size() == 1);
    CHECK(st.steps[0].cavity_hexes == static_cast<int>(in.hexes.size()));
    CHECK(st.steps[0].cavity_quads == b.num_quads());
    CHECK(st.steps[0].remeshed_hexes == want);
    std::string why;
    CHECK(valid_ball_mesh(b, out.hexes, out.num_vertices, &why));
  }
}

TEST_CASE("simplify: after every step the mesh is valid, a ball, geometric, with the same boundary and fewer hexahedra") {
  const QuadMesh b = boundary("block_2x2x2.mesh");
  const SimplifyMesh in = geometric_pillowed(b, 8, 1);
  SimplifyOptions o;
  o.geometry = SimplifyGeometry::Keep;
  o.time_limit_s = 30;
  o.stop_at = 8;
  std::size_t last = in.hexes.size();
  int steps = 0;
  SimplifyStats st;
  const SimplifyMesh out = simplify_mesh(b, in, o, &st, [&](const SimplifyMesh& m, const SimplifyStep& s) {
    ++steps;
    CHECK(m.hexes.size() < last);
    CHECK(static_cast<std::size_t>(s.mesh_hexes) == last);
    CHECK(s.mesh_hexes - s.cavity_hexes + s.remeshed_hexes == static_cast<int>(m.hexes.size()));
    last = m.hexes.size();
    std::string why;
    CHECK(valid_ball_mesh(b, m.hexes, m.num_vertices, &why));
    for (int v = 0; v < b.num_vertices(); ++v)  // to the bit
      CHECK(std::memcmp(&m.points[v], &b.points()[v], sizeof(Vec3)) == 0);
    CHECK(mesh_quality(m.points, m.hexes).valid());
  });
  CHECK(steps >= 1);
  CHECK(out.hexes.size() < in.hexes.size());
  CHECK(st.context_failures == 0);
  CHECK(st.geometry_valid);
}

TEST_CASE("simplify: a step whose geometry cannot be kept is undone") {
  // No mesh reaches a scaled Jacobian of 2: every remeshing found is undone.
  const QuadMesh b = boundary("cube.mesh");
  const SimplifyMesh in = geometric_pillowed(b, 1, 0);
  SimplifyOptions o;
  o.geometry = SimplifyGeometry::Keep;
  o.min_quality = 2;
  o.time_limit_s = 5;
  SimplifyStats st;
  const SimplifyMesh out = simplify_mesh(b, in, o, &st);
  CHECK(st.undone >= 1);
  CHECK(st.replaced == 0);
  CHECK(out.hexes == in.hexes);
  CHECK(out.num_vertices == in.num_vertices);
  CHECK(std::memcmp(out.points.data(), in.points.data(), in.points.size() * sizeof(Vec3)) == 0);
}

TEST_CASE("simplify: the shelling search with the context finds only remeshings that fit") {
  // Every cavity of the pillowed blocks, meshed by quad flips (no table):
  // with the context each mesh found fits once put back; without it, some
  // do not (the context has something to do).
  int fit = 0, unfit_without = 0;
  for (const auto& [name, h, k] : {std::tuple{"block_2x1x1.mesh", 2, 0}, std::tuple{"block_2x2x1.mesh", 4, 0},
                                   std::tuple{"block_3x1x1.mesh", 3, 1}})
    for_each_cavity(name, h, k, [&](const QuadMesh& block, const std::vector<Hex>& hexes, const MeshIndex& index,
                                    const std::vector<int>& cavity, const CavitySurface& s, const QuadMesh& sphere) {
      for (bool context : {true, false}) {
        shell::MeshSearchOptions o;
        o.max_flips = 12;
        o.time_limit_s = 0.05;  // every improvement within it
        if (context) o.context = cavity_context(hexes, index, cavity, s);
        for (const shell::MeshFound& m : shell::find_mesh(sphere, o).found) {
          const bool ok = fits(block, hexes, cavity, s, m.hexes);
          if (context) CHECK(ok);
          (context ? fit : unfit_without) += context ? ok : !ok;
        }
      }
    });
  MESSAGE(fit << " meshes found with the context, all fit; " << unfit_without << " without it do not");
  CHECK(fit > 0);
  CHECK(unfit_without > 0);
}
