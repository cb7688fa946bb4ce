// hexcp tests: untangling (geometry/untangle.hpp): the energy's derivatives,
// tangled starts made valid, the meshes `search` finds for the bundled
// blocks, and meshes with no valid placement reported as such.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "geometry/untangle.hpp"
#include "search_util.hpp"

using namespace hexcp;
using namespace hexcp::test;

namespace {

/// A deterministic value in [0, 1) (a linear congruential generator).
double uniform(unsigned* state) {
  *state = *state * 1103515245u + 12345u;
  return static_cast<double>((*state >> 8) & 0xffffff) / 16777216.0;
}

/// Every boundary point of `r` is the boundary's, to the last bit, and the
/// placement is valid by a fresh measure.
void require_valid_placement(const std::vector<Vec3>& boundary, const std::vector<Hex>& hexes,
                             const UntangleResult& r) {
  REQUIRE(r.points.size() >= boundary.size());
  CHECK(std::memcmp(r.points.data(), boundary.data(), boundary.size() * sizeof(Vec3)) == 0);
  const QualityReport q = mesh_quality(r.points, hexes);
  CHECK(q.valid());
  CHECK(q.min == r.after.min);
  CHECK(q.min > 1e-6);
}

/// The 7-hexahedron mesh of the cube (a cube inside the cube), by search.
std::vector<Hex> cube_in_cube(const Problem& pb) {
  const Found f = search(pb);
  for (const auto& m : f.meshes)
    if (m.size() == 7) return m;
  FAIL("no 7-hexahedron mesh of the cube");
  return {};
}

/// The points of `hexes` with the interior ones scattered in the unit box.
std::vector<Vec3> scattered(const std::vector<Vec3>& boundary, int num_vertices, unsigned seed) {
  std::vector<Vec3> p(boundary);
  p.resize(num_vertices);
  for (std::size_t v = boundary.size(); v < p.size(); ++v)
    p[v] = {uniform(&seed), uniform(&seed), uniform(&seed)};
  return p;
}

}  // namespace

TEST_CASE("untangle: the frame energy's gradient and Hessian match finite differences") {
  unsigned seed = 7;
  for (int trial = 0; trial < 20; ++trial) {
    std::array<double, 9> j;  // column by column
    for (double& x : j) x = 2 * uniform(&seed) - 1;
    const double eps = trial % 2 ? 0.3 : 1e-3;  // j's determinant is of either sign
    std::array<double, 9> g;
    std::array<double, 81> h;
    untangle_detail::frame_energy(j, eps, 0.2, &g, &h);
    double gmax = 0, hmax = 0;
    for (double x : g) gmax = std::max(gmax, std::abs(x));
    for (double x : h) hmax = std::max(hmax, std::abs(x));
    const double step = 1e-6;
    for (int k = 0; k < 9; ++k) {
      std::array<double, 9> a = j, b = j;
      a[k] += step;
      b[k] -= step;
      std::array<double, 9> ga, gb;
      const double fa = untangle_detail::frame_energy(a, eps, 0.2, &ga);
      const double fb = untangle_detail::frame_energy(b, eps, 0.2, &gb);
      CHECK(std::abs((fa - fb) / (2 * step) - g[k]) <= 1e-5 * (1 + gmax));
      for (int i = 0; i < 9; ++i)  // column k of the Hessian
        CHECK(std::abs((ga[i] - gb[i]) / (2 * step) - h[k * 9 + i]) <= 1e-4 * (1 + hmax));
    }
  }
  // chi is positive and continuous through 0, and close to max(D, 0) for small eps.
  CHECK(untangle_detail::chi(-1e3, 1e-2) > 0);
  CHECK(untangle_detail::chi(1e-12, 1) == doctest::Approx(untangle_detail::chi(-1e-12, 1)));
  CHECK(untangle_detail::chi(2, 1e-8) == doctest::Approx(2));
}

TEST_CASE("untangle: the cube-in-cube mesh from scattered interior points becomes valid") {
  const Problem pb(boundary("cube.mesh"), Limits{200, 8});
  const std::vector<Hex> hexes = cube_in_cube(pb);
  const std::vector<Vec3>& b = pb.boundary().points();
  for (unsigned seed : {1u, 2u, 3u}) {
    const std::vector<Vec3> start = scattered(b, 16, seed);
    const UntangleResult r = untangle(b, hexes, 16, {}, &start);
    INFO("seed " << seed << ": " << r.reason);
    CHECK_FALSE(r.before.valid());
    REQUIRE(r.success);
    require_valid_placement(b, hexes, r);
    // Each outer corner's diagonal edge is shared by three hexahedra: the
    // best is along (1, 1, 1), scaled Jacobian 1/sqrt(3).
    CHECK(r.after.min == doctest::Approx(1 / std::sqrt(3.0)).epsilon(1e-3));
    CHECK(r.boundary_bound == 1);
  }
}

TEST_CASE("untangle: a time or iteration limit too short is a failure, and says so") {
  const Problem pb(boundary("cube.mesh"), Limits{200, 8});
  const std::vector<Hex> hexes = cube_in_cube(pb);
  const std::vector<Vec3>& b = pb.boundary().points();
  const std::vector<Vec3> start = scattered(b, 16, 1);
  UntangleOptions opt;
  opt.time_limit_s = 0;
  UntangleResult r = untangle(b, hexes, 16, opt, &start);
  CHECK_FALSE(r.success);
  CHECK_FALSE(r.after.valid());
  CHECK(r.reason.find("time limit") != std::string::npos);
  opt.time_limit_s = 10;
  opt.max_iterations = 1;
  r = untangle(b, hexes, 16, opt, &start);
  CHECK_FALSE(r.success);
  CHECK(r.reason.find("iteration limit") != std::string::npos);
}

TEST_CASE("untangle: the bundled blocks' meshes: valid, or shown to have no valid placement") {
  // Within the grids' limits plus 4 interior vertices (8 for the cube and
  // the 2x1x1 block, whose grids have no interior vertex and few meshes).
  // A mesh that is not made valid must have a corner of boundary vertices
  // only that is flat: two of its boundary quads lie in one face of the block.
  struct Case {
    const char* file;
    int hexes, interior, valid, no_placement;
  };
  for (const Case c : {Case{"cube.mesh", 200, 8, 2, 0}, Case{"block_2x1x1.mesh", 200, 8, 3, 1},
                       Case{"block_3x1x1.mesh", 200, 4, 1, 3},
                       Case{"block_2x2x1.mesh", 200, 4, 1, 4}}) {
    const Problem pb(boundary(c.file), Limits{c.hexes, c.interior});
    const Found f = search(pb);
    int valid = 0, no_placement = 0;
    for (std::size_t i = 0; i < f.meshes.size(); ++i) {
      const int nv = pb.nb() + f.interior[i];
      const UntangleResult r = untangle(pb.boundary().points(), f.meshes[i], nv);
      INFO(c.file << " solution " << i + 1 << ": " << r.reason);
      if (r.success) {
        ++valid;
        require_valid_placement(pb.boundary().points(), f.meshes[i], r);
      } else {
        CHECK(r.boundary_bound <= quality_tolerance);
        CHECK(r.reason.find("flat") != std::string::npos);
        CHECK(r.iterations == 0);
        ++no_placement;
      }
    }
    CHECK(valid == c.valid);
    CHECK(no_placement == c.no_placement);
  }
}

TEST_CASE("untangle: a failure never claims a valid mesh (3x1x1 block, 6 interior vertices)") {
  // 100 meshes: most have a flat corner of boundary vertices; for a few
  // the minimisation finds no valid placement within its iterations.
  // (Pinched ones included: 96 of the 100.)
  const Problem pb(boundary("block_3x1x1.mesh"), Limits{200, 6});
  ModelOptions mo;
  mo.set("manifold", false);
  const Found f = search(pb, mo);
  REQUIRE(f.meshes.size() == 100);
  UntangleOptions opt;
  opt.max_iterations = sanitized ? 40 : 200;
  int succeeded = 0, failed_after_trying = 0;
  for (std::size_t i = 0; i < f.meshes.size(); ++i) {
    const UntangleResult r =
        untangle(pb.boundary().points(), f.meshes[i], pb.nb() + f.interior[i], opt);
    const QualityReport q = mesh_quality(r.points, f.meshes[i]);
    CHECK(r.success == (q.valid() && q.min > opt.min_quality));
    if (r.success) ++succeeded;
    else if (r.iterations > 0) ++failed_after_trying;
  }
  CHECK(succeeded >= 1);
  CHECK(failed_after_trying >= 1);
}

TEST_CASE("untangle: a mesh whose fixed corner is inverted by the boundary fails at once") {
  // The 2x1x1 block's boundary with its middle ring of vertices pulled
  // past the far end (x = 2.5): the second hexahedron of its only mesh
  // (no interior vertex) is inside out, whatever the interior does.
  MeshData d = read_mesh(data("block_2x1x1.mesh"));
  for (Vec3& p : d.points)
    if (p.x == 1) p.x = 2.5;
  const Problem pb(QuadMesh::from_data(d), Limits{2, 0});
  const Found f = search(pb);
  REQUIRE(f.meshes.size() == 1);
  const UntangleResult r = untangle(pb.boundary().points(), f.meshes[0], pb.nb());
  CHECK_FALSE(r.success);
  CHECK(r.reason.find("inverted") != std::string::npos);
  CHECK(r.after.inverted > 0);
}
