// hexcp tests: the exhaustive shelling search (shelling/shell_search.hpp)
// against the exhaustive model (run_search): every shellable mesh is a
// mesh, every class of shellable meshes within the limits is found, and
// each once.
#include <doctest/doctest.h>

#include <algorithm>

#include "mesh/ball_test.hpp"
#include "mesh/error.hpp"
#include "mesh/topology.hpp"
#include "search_util.hpp"
#include "shelling/shell_search.hpp"
#include "symmetry/automorphisms.hpp"
#include "symmetry/mesh_class.hpp"

using namespace hexcp;
using namespace hexcp::test;

namespace {

/// The class of a mesh by brute force, independently of
/// symmetry/mesh_class: the smallest canonical form of search_util.hpp
/// (every renaming of the interior) over the boundary's automorphisms.
Canon brute_class(const std::vector<Hex>& hexes, int nb, const std::vector<sym::SurfaceMap>& group) {
  Canon best;
  for (std::size_t i = 0; i < group.size(); ++i) {
    std::vector<Hex> image = hexes;
    for (Hex& h : image)
      for (int& v : h)
        if (v < nb) v = group[i].image[v];
    Canon c = canonical(image, nb);
    if (i == 0 || c < best) best = c;
  }
  return best;
}

struct ShellFound {
  shell::ShellStats stats;
  std::vector<std::vector<Hex>> meshes;
  std::vector<int> interior;
};

ShellFound shell_run(const QuadMesh& b, int h, int v, bool symmetry = true) {
  shell::ShellOptions o;
  o.max_hexes = h;
  o.max_interior = v;
  o.symmetry = symmetry;
  ShellFound f;
  f.stats = shell::shell_search(b, o, [&](const std::vector<Hex>& m, int interior) {
    f.meshes.push_back(m);
    f.interior.push_back(interior);
    return true;
  });
  return f;
}

void compare_with_model(const std::string& name, int h, int v) {
  INFO(name << " H <= " << h << " V <= " << v);
  const Problem pb = Problem(boundary(name), Limits{h, v});
  const auto group = sym::automorphisms(pb.boundary());
  const ShellFound sh = shell_run(pb.boundary(), h, v);
  REQUIRE(sh.stats.complete);
  std::set<std::vector<int>> shell_classes;
  for (std::size_t i = 0; i < sh.meshes.size(); ++i) {
    const auto& m = sh.meshes[i];
    const HexMeshReport r = check_hex_mesh(pb.boundary(), m, pb.nb() + sh.interior[i]);
    CHECK(r.valid);
    CHECK(static_cast<int>(m.size()) <= h);
    CHECK(sh.interior[i] <= v);
    CHECK(ball_by_shelling(m));
    if (regina_available()) CHECK(regina_is_ball(m, pb.nb() + sh.interior[i]) == BallAnswer::Ball);
    shell_classes.insert(sym::mesh_class_form(m, pb.nb(), group));
  }
  CHECK(shell_classes.size() == sh.meshes.size());  // each class once
  // The model's meshes, by class; those with a shelling order must be the
  // shelling search's classes exactly.
  const Found model = search(pb);
  REQUIRE(model.stats.complete);
  std::set<std::vector<int>> model_classes, shellable;
  for (const auto& m : model.meshes) {
    const auto c = sym::mesh_class_form(m, pb.nb(), group);
    model_classes.insert(c);
    if (ball_by_shelling(m)) shellable.insert(c);
  }
  for (const auto& c : shell_classes) CHECK(model_classes.count(c) == 1);
  CHECK(shell_classes == shellable);
  MESSAGE(name << " H<=" << h << " V<=" << v << ": " << sh.meshes.size() << " classes, "
               << model.meshes.size() << " model meshes, " << sh.stats.nodes << " nodes, "
               << sh.stats.dominated << " dominated");
}

}  // namespace

TEST_CASE("mesh classes: the canonical form agrees with brute force on the model's meshes") {
  for (auto [name, h, v] : {std::tuple{"block_3x1x1.mesh", 10, 6}, std::tuple{"block_2x2x1.mesh", 10, 6}}) {
    INFO(name);
    const Problem pb = Problem(boundary(name), Limits{h, v});
    const auto group = sym::automorphisms(pb.boundary());
    const Found model = search(pb);
    std::vector<std::vector<int>> forms;
    std::vector<Canon> brute;
    for (const auto& m : model.meshes) {
      forms.push_back(sym::mesh_class_form(m, pb.nb(), group));
      brute.push_back(brute_class(m, pb.nb(), group));
    }
    int classes = 0;
    for (std::size_t i = 0; i < forms.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) CHECK((forms[i] == forms[j]) == (brute[i] == brute[j]));
      classes += std::find(brute.begin(), brute.begin() + i, brute[i]) == brute.begin() + i;
    }
    CHECK(classes < static_cast<int>(forms.size()));  // some meshes are images of others
  }
}

TEST_CASE("shell search: the cube and the 2x1x1 block, against the exhaustive model") {
  compare_with_model("cube.mesh", 8, 8);
  compare_with_model("block_2x1x1.mesh", 8, 8);
}

TEST_CASE("shell search: the 3x1x1 and 2x2x1 blocks, against the exhaustive model") {
  compare_with_model("block_3x1x1.mesh", 10, 8);
  compare_with_model("block_2x2x1.mesh", 10, 8);
}

TEST_CASE("shell search: symmetry breaking keeps every class and prunes") {
  const QuadMesh b = boundary("cube.mesh");
  const ShellFound with = shell_run(b, 8, 8, true), without = shell_run(b, 8, 8, false);
  const auto group = sym::automorphisms(b);
  std::set<std::vector<int>> a, c;
  for (auto& m : with.meshes) a.insert(sym::mesh_class_form(m, 8, group));
  for (auto& m : without.meshes) c.insert(sym::mesh_class_form(m, 8, group));
  CHECK(a == c);
  CHECK(with.stats.dominated > 0);
  CHECK(with.stats.nodes < without.stats.nodes);
  CHECK(with.stats.group_order == 48);
}

TEST_CASE("shell search: bad boundaries are refused") {
  CHECK_THROWS_AS(shell_run(boundary("torus_ring.mesh"), 10, 10), InputError);
}
