// hexcp tests: the table of small shellable boundaries (shelling/table.hpp,
// thesis Algorithm 8 and Table 5.1) and the table-assisted search.
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "mesh/ball_test.hpp"
#include "mesh/error.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/topology.hpp"
#include "search_util.hpp"
#include "shelling/mesh_search.hpp"
#include "shelling/table.hpp"
#include "shelling/table_format.hpp"
#include "symmetry/automorphisms.hpp"

using namespace hexcp;
using namespace hexcp::test;

namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("hexcp-test-" + std::to_string(::getpid()) + "-" + name))
      .string();
}

std::string bytes_of(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

/// Files of the test run, removed when it ends.
struct RunFiles {
  std::map<int, std::string> paths;
  ~RunFiles() {
    for (const auto& [n, path] : paths) std::remove(path.c_str());
  }
};

/// A table of n levels, built once per test run and written to a file.
const std::string& table_file(int n) {
  static RunFiles files;
  auto it = files.paths.find(n);
  if (it != files.paths.end()) return it->second;
  shell::TableBuilder b;
  REQUIRE(b.run(n));
  const std::string path = temp_path("table" + std::to_string(n) + ".bin");
  b.write(path);
  return files.paths[n] = path;
}

QuadMesh surface_mesh(const std::vector<Quad>& quads, bool reversed) {
  MeshData d;
  int nv = 0;
  for (const Quad& q : quads)
    for (int v : q) nv = std::max(nv, v + 1);
  d.points.resize(nv);
  for (const Quad& q : quads) d.quads.push_back(reversed ? Quad{q[3], q[2], q[1], q[0]} : q);
  return QuadMesh::from_data(d);
}

void check_damaged(const std::string& good, const std::string& bytes, const std::string& expect) {
  const std::string path = temp_path("damaged.bin");
  {
    std::ofstream f(path, std::ios::binary);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  INFO(expect);
  try {
    (void)shell::ShellTable::open(path);
    FAIL("a damaged table was opened");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find(expect) != std::string::npos);
    CHECK(std::string(e.what()).find(path) != std::string::npos);
  }
  std::remove(path.c_str());
  (void)good;
}

}  // namespace

TEST_CASE("table: Table 5.1's counts up to 7 hexahedra") {
  shell::TableBuilder b;
  REQUIRE(b.run(7));
  const std::uint64_t expected[] = {1, 2, 5, 17, 74, 489, 4192};
  std::uint64_t total = 0;
  for (int k = 0; k < 7; ++k) {
    total += b.level_stats()[k].boundaries;
    CHECK(total == expected[k]);
  }
  const shell::ShellTable t = shell::ShellTable::open(table_file(7));
  CHECK(t.levels() == 7);
  CHECK(t.size() == 4192);
  for (int k = 1; k <= 7; ++k) CHECK(t.up_to_level(k) == expected[k - 1]);
}

TEST_CASE("table: blocks are found at their level, the spindle and the pyramid are not in it") {
  const shell::ShellTable t = shell::ShellTable::open(table_file(7));
  for (auto [name, level] : {std::tuple{"cube.mesh", 1}, std::tuple{"block_2x1x1.mesh", 2},
                             std::tuple{"block_3x1x1.mesh", 3}, std::tuple{"block_2x2x1.mesh", 4}}) {
    INFO(name);
    sym::QuadGraph g;
    REQUIRE(g.build(boundary(name).quads()));
    const std::int64_t e = t.find(g);
    REQUIRE(e >= 0);
    CHECK(t.level(e) == level);
  }
  for (const char* name : {"spindle.mesh", "pyramid.mesh"}) {
    sym::QuadGraph g;
    REQUIRE(g.build(boundary(name).quads()));
    CHECK(t.find(g) < 0);
  }
}

TEST_CASE("table: every stored shelling replays to a valid ball mesh of its boundary") {
  const shell::ShellTable t = shell::ShellTable::open(table_file(6));
  std::uint64_t checked = 0;
  for (int q = t.min_quads(); q <= t.max_quads(); ++q)
    for (std::uint64_t i = 0; i < t.with_quads(q); ++i) {
      const std::int64_t e = shell::table::make_ref(q, i);
      int nv = 0;
      const std::vector<Hex> hexes = t.mesh(e, &nv);
      CHECK(static_cast<int>(hexes.size()) == t.level(e));
      // The surface is oriented into the mesh: its reverse bounds it.
      const QuadMesh b = surface_mesh(t.surface(e), true);
      const HexMeshReport r = check_hex_mesh(b, hexes, nv);
      CHECK(r.valid);
      CHECK_FALSE(r.mirrored);
      CHECK(ball_by_shelling(hexes));
      ++checked;
    }
  CHECK(checked == 489);
}

TEST_CASE("table: restarting from a smaller table gives the same file") {
  const std::string five = temp_path("table5.bin"), seven = temp_path("table7-resumed.bin");
  shell::TableBuilder b;
  REQUIRE(b.run(5));
  b.write(five);
  shell::TableBuilder c;
  c.resume_from(shell::ShellTable::open(five));
  CHECK(c.levels_done() == 5);
  REQUIRE(c.run(7));
  c.write(seven);
  CHECK(bytes_of(seven) == bytes_of(table_file(7)));
  // Going on from the levels just built (their last level's meshes replayed).
  shell::TableBuilder d;
  REQUIRE(d.run(5));
  REQUIRE(d.run(7));
  const std::string again = temp_path("table7-again.bin");
  d.write(again);
  CHECK(bytes_of(again) == bytes_of(table_file(7)));
  for (const auto& p : {five, seven, again}) std::remove(p.c_str());
}

TEST_CASE("table: a damaged, cut or foreign file is refused with a message") {
  const std::string good = bytes_of(table_file(6));
  REQUIRE(good.size() > 1000);
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  check_damaged(good, flipped, "checksum of its contents");
  check_damaged(good, good.substr(0, good.size() - 7), "cut short");
  check_damaged(good, good.substr(0, 40), "shorter than its header");
  std::string header = good;
  header[20] ^= 1;
  check_damaged(good, header, "header's checksum");
  std::string version = good;
  version[8] = 9;
  check_damaged(good, version, "version 9");
  check_damaged(good, bytes_of(data("cube.mesh")), "not a hexcp table");
  CHECK_THROWS_AS((void)shell::ShellTable::open(temp_path("no-such-table.bin")), InputError);
}

TEST_CASE("mesh search: the spindle and the pyramid with a small table give valid ball meshes") {
  const shell::ShellTable t = shell::ShellTable::open(table_file(sanitized ? 6 : 7));
  for (const char* name : {"spindle.mesh", "pyramid.mesh", "block_2x2x2.mesh"}) {
    INFO(name);
    const QuadMesh b = boundary(name);
    shell::MeshSearchOptions o;
    o.table = &t;
    o.time_limit_s = 0;  // the first mesh
    const shell::MeshSearchStats st = shell::find_mesh(b, o);
    REQUIRE(st.found.size() == 1);
    const shell::MeshFound& m = st.found[0];
    const HexMeshReport r = check_hex_mesh(b, m.hexes, m.num_vertices);
    CHECK(r.valid);
    CHECK(m.search_hexes + m.buffer_hexes + m.table_hexes == static_cast<int>(m.hexes.size()));
    if (regina_available()) CHECK(regina_is_ball(m.hexes, m.num_vertices) == BallAnswer::Ball);
    else CHECK(ball_by_shelling(m.hexes));
    // The default score (fewest quads first) reaches the thesis's figure of
    // 44 for the spindle (and 36 for the pyramid) with the n <= 7 table
    // already (docs/benchmarks/shelling.md); the n <= 6 table of the sanitizer build
    // gives 50 and 54.
    if (!sanitized && std::string(name) != "block_2x2x2.mesh") CHECK(m.hexes.size() <= 44);
    MESSAGE(std::string(name) << ": " << m.hexes.size() << " hexahedra (" << m.search_hexes << " + "
                 << m.buffer_hexes << " + " << m.table_hexes << ") after " << st.expanded
                 << " expansions");
  }
}

TEST_CASE("mesh search: two scores share the search (each region expanded once), the mesh is valid") {
  const shell::ShellTable t = shell::ShellTable::open(table_file(sanitized ? 6 : 7));
  const QuadMesh b = boundary("spindle.mesh");
  shell::MeshSearchOptions one, two;
  one.table = two.table = &t;
  two.scores = {{0, 1, 0}, {100, 1, 0}};
  const shell::MeshSearchStats a = shell::find_mesh(b, one), c = shell::find_mesh(b, two);
  REQUIRE(a.found.size() == 1);
  REQUIRE(c.found.size() == 1);
  const shell::MeshFound& m = c.found[0];
  CHECK(check_hex_mesh(b, m.hexes, m.num_vertices).valid);
  if (regina_available()) CHECK(regina_is_ball(m.hexes, m.num_vertices) == BallAnswer::Ball);
  else CHECK(ball_by_shelling(m.hexes));
  // Run to exhaustion (5 flips at most, no table) with one score, then with
  // the same score twice: the same regions, each expanded once though both
  // queues hold it (not twice as many expansions).
  shell::MeshSearchOptions small, twice;
  small.max_flips = twice.max_flips = 5;
  small.time_limit_s = twice.time_limit_s = 600;  // keep going: until no region is left
  twice.scores = {{0, 1, 0}, {0, 1, 0}};
  const shell::MeshSearchStats e1 = shell::find_mesh(b, small), e2 = shell::find_mesh(b, twice);
  CHECK(e1.exhausted);
  CHECK(e2.exhausted);
  CHECK(e1.expanded > 100);
  CHECK(e2.expanded == e1.expanded);
  CHECK(e2.nodes == e1.nodes);
  CHECK(e1.restarted_after == -1);
  // A fallback after 100 expansions without a mesh: the search starts again
  // from the boundary with the score twice, so it expands the 100, then
  // exactly the regions of the search with one score (nothing kept from
  // before the restart, nothing lost).
  shell::MeshSearchOptions restart = small;
  restart.later_scores = {{0, 1, 0}};
  restart.later_after = 100;
  const shell::MeshSearchStats e3 = shell::find_mesh(b, restart);
  CHECK(e3.exhausted);
  CHECK(e3.restarted_after == 100);
  CHECK(e3.expanded == 100 + e1.expanded);
  shell::MeshSearchOptions none;
  none.table = &t;
  none.scores.clear();
  CHECK_THROWS_AS((void)shell::find_mesh(b, none), std::invalid_argument);
}
