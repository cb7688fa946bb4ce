// hexcp tests: automorphism groups and isomorphism of quad surfaces
// (symmetry/automorphisms.hpp, thesis Algorithm 5) and canonical codes.
#include <doctest/doctest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "polycube.hpp"
#include "search_util.hpp"
#include "symmetry/automorphisms.hpp"
#include "symmetry/canonical_code.hpp"

using namespace hexcp;
using namespace hexcp::test;

namespace {

QuadMesh surface_of(const std::vector<Cell>& cells) { return QuadMesh::from_data(polycube_surface(cells, "polycube")); }

/// Whether map m sends every quad of s to a quad of s (as vertex cycles,
/// reversed when m reverses orientation) — checked independently.
bool preserves_quads(const QuadMesh& s, const sym::SurfaceMap& m) {
  std::set<std::vector<int>> cycles;
  auto canon = [](std::vector<int> c) {
    auto it = std::min_element(c.begin(), c.end());
    std::rotate(c.begin(), it, c.end());
    return c;
  };
  for (const Quad& q : s.quads()) cycles.insert(canon({q[0], q[1], q[2], q[3]}));
  for (const Quad& q : s.quads()) {
    std::vector<int> c{m.image[q[0]], m.image[q[1]], m.image[q[2]], m.image[q[3]]};
    if (!m.preserves_orientation) std::reverse(c.begin(), c.end());
    if (!cycles.count(canon(c))) return false;
  }
  return true;
}

QuadMesh relabelled_mirror(const QuadMesh& s, unsigned seed) {
  MeshData d = s.to_data();
  std::vector<int> perm(s.num_vertices());
  std::iota(perm.begin(), perm.end(), 0);
  std::mt19937 rng(seed);
  std::shuffle(perm.begin(), perm.end(), rng);
  std::vector<Vec3> pts(d.points.size());
  for (int v = 0; v < s.num_vertices(); ++v) pts[perm[v]] = d.points[v];
  d.points = pts;
  for (Quad& q : d.quads) {
    for (int& v : q) v = perm[v];
    std::reverse(q.begin(), q.end());
  }
  std::shuffle(d.quads.begin(), d.quads.end(), rng);
  return QuadMesh::from_data(d);
}

std::vector<int> degrees(const QuadMesh& s) {
  std::vector<int> d(s.num_vertices(), 0);
  for (const Quad& q : s.quads())
    for (int v : q) ++d[v];
  std::sort(d.begin(), d.end());
  return d;
}

}  // namespace

TEST_CASE("automorphisms: group orders of the bundled boundaries") {
  for (auto [name, order, preserving] : {std::tuple{"cube.mesh", 48, 24}, std::tuple{"block_2x1x1.mesh", 16, 8},
                                         std::tuple{"pyramid.mesh", 16, 8}, std::tuple{"spindle.mesh", 16, 8},
                                         std::tuple{"block_3x1x1.mesh", 16, 8}, std::tuple{"block_2x2x2.mesh", 48, 24}}) {
    INFO(name);
    const QuadMesh s = boundary(name);
    const auto group = sym::automorphisms(s);
    CHECK(static_cast<int>(group.size()) == order);
    CHECK(std::count_if(group.begin(), group.end(), [](auto& m) { return m.preserves_orientation; }) ==
          preserving);
    // The identity first; every element a permutation that keeps the quads; all distinct.
    std::vector<int> id(s.num_vertices());
    std::iota(id.begin(), id.end(), 0);
    CHECK(group[0].image == id);
    std::set<std::vector<int>> distinct;
    for (auto& m : group) {
      CHECK(preserves_quads(s, m));
      distinct.insert(m.image);
    }
    CHECK(static_cast<int>(distinct.size()) == order);
  }
}

TEST_CASE("automorphisms: a polycube without symmetry has the trivial group; orbits") {
  // A row of three cells with a bump in y on the first and in z on the second.
  const QuadMesh s = surface_of({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 0, 1}});
  const auto group = sym::automorphisms(s);
  CHECK(group.size() == 1);
  sym::QuadGraph g;
  REQUIRE(g.build(s.quads()));
  const sym::Orbits o = sym::orbits(g, group);
  CHECK(o.num_vertex_orbits == s.num_vertices());
  CHECK(o.num_quad_orbits == s.num_quads());
  // The cube: one orbit of vertices, one of quads.
  const QuadMesh cube = boundary("cube.mesh");
  sym::QuadGraph gc;
  REQUIRE(gc.build(cube.quads()));
  const sym::Orbits oc = sym::orbits(gc, sym::automorphisms(cube));
  CHECK(oc.num_vertex_orbits == 1);
  CHECK(oc.num_quad_orbits == 1);
  // The spindle: the two poles, the 8 other vertices, the 8 kites.
  const QuadMesh sp = boundary("spindle.mesh");
  sym::QuadGraph gs;
  REQUIRE(gs.build(sp.quads()));
  const sym::Orbits os = sym::orbits(gs, sym::automorphisms(sp));
  CHECK(os.num_vertex_orbits == 2);
  CHECK(os.num_quad_orbits == 1);
}

TEST_CASE("isomorphism: a relabelled mirrored copy is isomorphic; same degrees are not enough") {
  for (const char* name : {"pyramid.mesh", "spindle.mesh", "block_3x1x1.mesh"}) {
    INFO(name);
    const QuadMesh a = boundary(name);
    const QuadMesh b = relabelled_mirror(a, 7);
    const auto m = sym::isomorphism(a, b);
    REQUIRE(m.has_value());
    // Checked independently: the image of every quad is a quad of b.
    std::set<std::uint64_t> keys;
    auto key = [](std::array<int, 4> q) {
      std::sort(q.begin(), q.end());
      return (std::uint64_t(q[0]) << 48) | (std::uint64_t(q[1]) << 32) | (std::uint64_t(q[2]) << 16) | q[3];
    };
    for (const Quad& q : b.quads()) keys.insert(key(q));
    for (const Quad& q : a.quads())
      CHECK(keys.count(key({m->image[q[0]], m->image[q[1]], m->image[q[2]], m->image[q[3]]})));
  }
  // The T and S tetromino slabs: 18 quads each, the same vertex degrees.
  const QuadMesh t = surface_of({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}});
  const QuadMesh s = surface_of({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 0}});
  REQUIRE(degrees(t) == degrees(s));
  CHECK_FALSE(sym::isomorphism(t, s).has_value());
  CHECK(sym::isomorphism(t, relabelled_mirror(t, 3)).has_value());
}

TEST_CASE("canonical code: equal exactly for isomorphic surfaces, and it decodes to the surface") {
  sym::Canonizer c;
  auto code_of = [&](const QuadMesh& m) {
    sym::QuadGraph g;
    REQUIRE(g.build(m.quads()));
    std::vector<std::uint8_t> code(sym::Canonizer::code_size(m.num_quads()));
    c.canonical(g, code.data());
    return code;
  };
  const std::vector<QuadMesh> surfaces{boundary("pyramid.mesh"), boundary("spindle.mesh"),
                                       boundary("block_3x1x1.mesh"),
                                       surface_of({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}}),
                                       surface_of({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {2, 1, 0}})};
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const auto code = code_of(surfaces[i]);
    CHECK(code == code_of(relabelled_mirror(surfaces[i], 11 + i)));
    for (std::size_t j = 0; j < i; ++j)
      if (surfaces[j].num_quads() == surfaces[i].num_quads()) CHECK(code != code_of(surfaces[j]));
    std::vector<Quad> quads;
    int nv = 0;
    REQUIRE(sym::decode_code(code.data(), surfaces[i].num_quads(), quads, &nv));
    CHECK(nv == surfaces[i].num_vertices());
    MeshData d;
    d.points.resize(nv);
    d.quads = quads;
    sym::QuadGraph g;
    REQUIRE(g.build(quads));
    CHECK(sym::isomorphism(surfaces[i], QuadMesh::from_data(d)).has_value());
    // A damaged code does not decode into a closed surface.
    auto bad = code;
    bad.back() = 200;
    CHECK_FALSE(sym::decode_code(bad.data(), surfaces[i].num_quads(), quads, &nv));
  }
}
