// hexcp tests: the scaled Jacobian (geometry/quality.hpp) on hand-computed
// hexahedra, and one value computed by VTK 9.1's vtkMeshQuality.
#include <doctest/doctest.h>

#include <cmath>

#include "geometry/quality.hpp"

using namespace hexcp;

namespace {

/// The unit cube in VTK order, each point mapped by f.
template <class F>
std::array<Vec3, 8> cube(F f) {
  const std::array<Vec3, 8> c{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                               {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
  std::array<Vec3, 8> p;
  for (int i = 0; i < 8; ++i) p[i] = f(c[i]);
  return p;
}

const auto identity = [](Vec3 v) { return v; };

}  // namespace

TEST_CASE("quality: the unit cube has scaled Jacobian 1") {
  CHECK(hex_scaled_jacobian(cube(identity)) == doctest::Approx(1.0).epsilon(1e-15));
}

TEST_CASE("quality: a stretched cube (a 3 x 0.5 x 7 box, moved) still has 1") {
  const auto box = [](Vec3 v) { return Vec3{3 * v.x - 2, 0.5 * v.y + 10, 7 * v.z}; };
  CHECK(hex_scaled_jacobian(cube(box)) == doctest::Approx(1.0).epsilon(1e-15));
}

TEST_CASE("quality: a cube sheared by s has 1 / sqrt(1 + s^2), the centre frame's value") {
  // x += s z: every corner frame has det 1 and one edge of length
  // sqrt(1 + s^2), and so has the centre's (the principal axes 4x, 4y,
  // 4(s, 0, 1)).
  for (double s : {0.5, 1.0, 3.0}) {
    const auto shear = [s](Vec3 v) { return Vec3{v.x + s * v.z, v.y, v.z}; };
    CHECK(hex_scaled_jacobian(cube(shear)) == doctest::Approx(1 / std::sqrt(1 + s * s)));
  }
}

TEST_CASE("quality: an inverted cube (its two faces swapped, or mirrored) has -1") {
  std::array<Vec3, 8> p = cube(identity), swapped;
  for (int i = 0; i < 4; ++i) {
    swapped[i] = p[i + 4];
    swapped[i + 4] = p[i];
  }
  CHECK(hex_scaled_jacobian(swapped) == doctest::Approx(-1.0));
  const auto mirror = [](Vec3 v) { return Vec3{-v.x, v.y, v.z}; };
  CHECK(hex_scaled_jacobian(cube(mirror)) == doctest::Approx(-1.0));
}

TEST_CASE("quality: a degenerate cube: flattened 0, a collapsed edge Verdict's 1e30") {
  // v4..v7 = v0..v3 + (2, 0, 0): every frame lies in the plane z = 0.
  const auto flat = [](Vec3 v) { return Vec3{v.x + 2 * v.z, v.y, 0}; };
  CHECK(hex_scaled_jacobian(cube(flat)) == 0.0);
  std::array<Vec3, 8> p = cube(identity);
  p[3] = p[2];  // the edge v2 v3 has length 0
  CHECK(hex_scaled_jacobian(p) == verdict_dbl_max);
}

TEST_CASE("quality: a distorted hexahedron matches VTK 9.1's vtkMeshQuality to the last bit") {
  // Computed by bench/vtk_quality.py (python3-vtk9 9.1.0) on this cell.
  const std::array<Vec3, 8> p{{{0, 0, 0}, {1.2, 0.1, 0}, {1, 1, 0.2}, {-0.1, 0.9, 0},
                               {0.1, 0, 1}, {1, 0.2, 1.1}, {1.1, 1.1, 0.9}, {0, 1, 1}}};
  CHECK(hex_scaled_jacobian(p) == 0.8793388910232314);
}

TEST_CASE("quality: a mesh report counts inverted and degenerate cells, takes the median") {
  // Three cubes side by side: the first as is, the second mirrored in
  // place (inverted), the third flattened.
  std::vector<Vec3> pts;
  std::vector<Hex> hexes;
  const auto add = [&](const std::array<Vec3, 8>& p) {
    Hex h;
    for (int i = 0; i < 8; ++i) {
      h[i] = static_cast<int>(pts.size());
      pts.push_back(p[i]);
    }
    hexes.push_back(h);
  };
  add(cube(identity));
  add(cube([](Vec3 v) { return Vec3{3 - v.x, v.y, v.z}; }));
  add(cube([](Vec3 v) { return Vec3{6 + v.x + 2 * v.z, v.y, 0}; }));
  const QualityReport q = mesh_quality(pts, hexes, 2);
  CHECK(q.hexes == 3);
  CHECK(q.min == doctest::Approx(-1.0));
  CHECK(q.max == doctest::Approx(1.0));
  CHECK(q.median == 0.0);
  CHECK(q.inverted == 1);
  CHECK(q.degenerate == 1);
  CHECK_FALSE(q.valid());
  REQUIRE(q.worst.size() == 2);
  CHECK(q.worst[0].hex == 1);
  CHECK(q.worst[1].hex == 2);
  // Only the cube: valid; an even count takes the mean of the middle two.
  hexes.resize(1);
  CHECK(mesh_quality(pts, hexes).valid());
  hexes = {hexes[0], hexes[0]};
  CHECK(mesh_quality(pts, hexes).median == doctest::Approx(1.0));
}
