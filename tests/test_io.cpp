// Tests of mesh/io: MEDIT, OBJ and OFF readers, MEDIT and VTK writers,
// atomic writes.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "mesh/error.hpp"
#include "mesh/io.hpp"

using namespace hexcp;
namespace fs = std::filesystem;

namespace {

MeshData medit(const std::string& text, const std::string& name = "t.mesh") {
  std::istringstream in(text);
  return read_medit(in, name);
}
MeshData obj(const std::string& text) {
  std::istringstream in(text);
  return read_obj(in, "t.obj");
}
MeshData off(const std::string& text) {
  std::istringstream in(text);
  return read_off(in, "t.off");
}

/// The unit cube: 8 vertices, 6 outward quads, and one hexahedron.
MeshData cube() {
  MeshData m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
              {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  m.quads = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  m.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}};
  return m;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fresh, empty directory removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    static int n = 0;
    path = fs::temp_directory_path() /
           ("hexcp_test_io_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  int entries() const { return static_cast<int>(std::distance(fs::directory_iterator(path), {})); }
};

// A MEDIT cube surface with 8 vertices (lines 5..12) and 6 quads (15..20).
const char* const kCube =
    "MeshVersionFormatted 2\n"
    "Dimension 3\n"
    "Vertices\n"
    "8\n"
    "0 0 0 0\n1 0 0 0\n1 1 0 0\n0 1 0 0\n"
    "0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\n"
    "Quadrilaterals\n"
    "6\n"
    "1 4 3 2 0\n5 6 7 8 0\n1 2 6 5 0\n2 3 7 6 0\n3 4 8 7 0\n4 1 5 8 0\n"
    "End\n";

}  // namespace

TEST_CASE("io: format_of by extension, case-insensitive") {
  CHECK(format_of("a/b.mesh") == MeshFormat::Medit);
  CHECK(format_of("B.MESH") == MeshFormat::Medit);
  CHECK(format_of("x.Obj") == MeshFormat::Obj);
  CHECK(format_of("x.off") == MeshFormat::Off);
  CHECK(format_of("x.vtk") == MeshFormat::Vtk);
  CHECK_THROWS_WITH_AS(format_of("x.stl"),
                       "x.stl: unknown file extension '.stl' (expected .mesh, .obj, .off or .vtk)",
                       InputError);
  CHECK_THROWS_WITH_AS(format_of("dir.mesh/x"),
                       "dir.mesh/x: no file extension (expected .mesh, .obj, .off or .vtk)",
                       InputError);
  CHECK_THROWS_AS(format_of("x.meshb"), InputError);
}

TEST_CASE("io: MEDIT reader reads a cube, 0-based, with lines") {
  const MeshData m = medit(kCube);
  CHECK(m.source == "t.mesh");
  REQUIRE(m.points.size() == 8);
  REQUIRE(m.quads.size() == 6);
  CHECK(m.hexes.empty());
  CHECK(m.points[6].x == 1);
  CHECK(m.points[6].y == 1);
  CHECK(m.points[6].z == 1);
  CHECK(m.quads[0] == Quad{0, 3, 2, 1});
  CHECK(m.quads[5] == Quad{3, 0, 4, 7});
  CHECK(m.point_line.front() == 5);
  CHECK(m.point_line.back() == 12);
  CHECK(m.quad_line.front() == 15);
  CHECK(m.quad_line.back() == 20);
}

TEST_CASE("io: MEDIT comments, blank lines, case, tokens across lines, skipped sections") {
  const MeshData m = medit(
      "# a comment\n"
      "\n"
      "meshversionformatted 1 # trailing comment\n"
      "DIMENSION\n"
      "\n"
      "  3\n"
      "vErTiCeS 4\n"
      "0 0 0 1 1 0\n"  // vertex 1 and half of vertex 2 on one line
      "0 2\n"
      "1.5e0 +1 0 0\n"
      "\t-0.25 0.5 1e-3 7\r\n"
      "Edges 2 1 2 0 2 3 0\n"
      "Triangles 1\n1 2 3 0\n"
      "Corners 1 1\n"
      "Normals 1 0 0 1\n"
      "NormalAtVertices 1 1 1\n"
      "Quadrilaterals 1\n"
      "1 2\n3 4 9\n"
      "Hexahedra 0\n"
      "END\n"
      "this is ignored after End\n");
  REQUIRE(m.points.size() == 4);
  CHECK(m.points[1].x == 1);
  CHECK(m.points[2].x == 1.5);
  CHECK(m.points[2].y == 1);
  CHECK(m.points[3].x == -0.25);
  CHECK(m.points[3].z == 1e-3);
  CHECK(m.point_line == std::vector<int>{8, 8, 10, 11});
  REQUIRE(m.quads.size() == 1);
  CHECK(m.quads[0] == Quad{0, 1, 2, 3});
  CHECK(m.quad_line == std::vector<int>{19});
}

TEST_CASE("io: MEDIT without MeshVersionFormatted or Dimension is accepted") {
  const MeshData m = medit("Vertices 1 0 0 0 0\nEnd\n");
  CHECK(m.points.size() == 1);
}

TEST_CASE("io: MEDIT elements before Vertices are range-checked at the end") {
  CHECK(medit("Quadrilaterals 1 1 2 3 4 0\nVertices 4 0 0 0 0 1 0 0 0 1 1 0 0 0 1 0 0\nEnd\n")
            .quads.size() == 1);
  CHECK_THROWS_WITH_AS(
      medit("Quadrilaterals 1\n1 2 3 5 0\nVertices 4 0 0 0 0 1 0 0 0 1 1 0 0 0 1 0 0\n"),
      "t.mesh:2: quad 1: vertex index 5 out of range 1..4", InputError);
}

TEST_CASE("io: MEDIT errors") {
  SUBCASE("Dimension 2") {
    CHECK_THROWS_WITH_AS(medit("MeshVersionFormatted 2\nDimension 2\nVertices 0\nEnd\n", "sq.mesh"),
                         "sq.mesh:2: Dimension 2 is not supported (hexcp needs Dimension 3)",
                         InputError);
  }
  SUBCASE("garbage vertex index") {
    std::string s = kCube;
    s.replace(s.find("2 3 7 6 0"), 1, "abc");
    CHECK_THROWS_WITH_AS(medit(s), "t.mesh:18: expected a vertex index, found 'abc'", InputError);
  }
  SUBCASE("garbage coordinate") {
    CHECK_THROWS_WITH_AS(medit("Dimension 3\nVertices 1\n0 x 0 0\n"),
                         "t.mesh:3: expected a coordinate, found 'x'", InputError);
  }
  SUBCASE("garbage count") {
    CHECK_THROWS_WITH_AS(medit("Vertices\nmany\n"), "t.mesh:2: expected a count, found 'many'",
                         InputError);
  }
  SUBCASE("garbage reference") {
    CHECK_THROWS_WITH_AS(medit("Vertices 1\n0 0 0 0.5\n"),
                         "t.mesh:2: expected a reference number, found '0.5'", InputError);
  }
  SUBCASE("non-finite coordinates") {
    CHECK_THROWS_WITH_AS(medit("Vertices 2\n0 0 0 0\n0 nan 0 0\n"),
                         "t.mesh:3: vertex 2: coordinate 'nan' is not a finite number", InputError);
    CHECK_THROWS_WITH_AS(medit("Vertices 1\n0 0 inf 0\n"),
                         "t.mesh:2: vertex 1: coordinate 'inf' is not a finite number", InputError);
    CHECK_THROWS_WITH_AS(medit("Vertices 1\n1e999 0 0 0\n"),
                         "t.mesh:2: vertex 1: coordinate '1e999' is not a finite number",
                         InputError);
  }
  SUBCASE("truncated element list") {
    CHECK_THROWS_WITH_AS(medit("Vertices 1 0 0 0 0\nQuadrilaterals 16\n1 1 1 1 0\n1 1 1 1 0\n"
                               "1 1 1 1 0\n1 1\n"),
                         "t.mesh:6: unexpected end of file in Quadrilaterals: read 3 of 16",
                         InputError);
    CHECK_THROWS_WITH_AS(medit("Vertices 2\n0 0 0 0\n"),
                         "t.mesh:2: unexpected end of file in Vertices: read 1 of 2", InputError);
  }
  SUBCASE("truncated after a keyword") {
    CHECK_THROWS_WITH_AS(medit("Vertices 1 0 0 0 0\nHexahedra\n"),
                         "t.mesh:2: unexpected end of file after Hexahedra: expected a count",
                         InputError);
  }
  SUBCASE("index out of range") {
    std::string s = kCube;
    s.replace(s.find("2 3 7 6 0"), 1, "19");
    CHECK_THROWS_WITH_AS(medit(s), "t.mesh:18: quad 4: vertex index 19 out of range 1..8",
                         InputError);
    CHECK_THROWS_WITH_AS(medit("Vertices 1 0 0 0 0\nHexahedra 1\n1 1 1 1 1 1 1 0 0\n"),
                         "t.mesh:3: hex 1: vertex index 0 out of range 1..1", InputError);
    CHECK_THROWS_WITH_AS(medit("Vertices 1 0 0 0 0\nQuadrilaterals 1\n1 1 -3 1 0\n"),
                         "t.mesh:3: quad 1: vertex index -3 out of range 1..1", InputError);
  }
  SUBCASE("negative count") {
    CHECK_THROWS_WITH_AS(medit("Vertices -3\n"), "t.mesh:1: Vertices: negative count -3",
                         InputError);
  }
  SUBCASE("no Vertices section") {
    CHECK_THROWS_WITH_AS(medit("MeshVersionFormatted 2\nDimension 3\nEnd\n"),
                         "t.mesh: no Vertices section", InputError);
    CHECK_THROWS_WITH_AS(medit(""), "t.mesh: no Vertices section", InputError);
  }
  SUBCASE("unsupported section and stray numbers") {
    CHECK_THROWS_WITH_AS(medit("Vertices 0\n\nGeometry \"x.geom\"\n"),
                         "t.mesh:3: unsupported section 'Geometry'", InputError);
    CHECK_THROWS_WITH_AS(medit("Vertices 1 0 0 0 0 5\n"),
                         "t.mesh:1: expected a section keyword, found '5'", InputError);
  }
  SUBCASE("duplicate section, bad version") {
    CHECK_THROWS_WITH_AS(medit("Vertices 0\nVertices 0\n"), "t.mesh:2: second Vertices section",
                         InputError);
    CHECK_THROWS_WITH_AS(medit("MeshVersionFormatted 9\n"),
                         "t.mesh:1: MeshVersionFormatted 9 is not supported", InputError);
  }
}

TEST_CASE("io: MEDIT write/read round trip is exact") {
  MeshData m = cube();
  m.points[1] = {0.1, 1.0 / 3.0, -2.5e-300};
  m.points[2] = {1e300, -0.0, 123456789.123456789};
  std::ostringstream out;
  write_medit(out, m);
  const std::string text = out.str();
  CHECK(text.rfind("MeshVersionFormatted 2\n", 0) == 0);
  CHECK(text.find("Dimension 3") != std::string::npos);
  CHECK(text.find("End\n") != std::string::npos);
  const MeshData r = medit(text);
  REQUIRE(r.points.size() == m.points.size());
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    CHECK(r.points[i].x == m.points[i].x);
    CHECK(r.points[i].y == m.points[i].y);
    CHECK(r.points[i].z == m.points[i].z);
  }
  CHECK(r.quads == m.quads);
  CHECK(r.hexes == m.hexes);

  // No quadrilaterals, no hexahedra: those sections are left out.
  MeshData p;
  p.points = {{1, 2, 3}};
  std::ostringstream o2;
  write_medit(o2, p);
  CHECK(o2.str().find("Quadrilaterals") == std::string::npos);
  CHECK(o2.str().find("Hexahedra") == std::string::npos);
  CHECK(medit(o2.str()).points.size() == 1);
}

TEST_CASE("io: VTK output") {
  std::ostringstream out;
  write_vtk(out, cube());
  const std::string s = out.str();
  CHECK(s.rfind("# vtk DataFile Version 3.0\n", 0) == 0);
  CHECK(s.find("\nASCII\n") != std::string::npos);
  CHECK(s.find("\nDATASET UNSTRUCTURED_GRID\n") != std::string::npos);
  CHECK(s.find("\nPOINTS 8 double\n") != std::string::npos);
  CHECK(s.find("\nCELLS 7 39\n") != std::string::npos);
  CHECK(s.find("\n4 0 3 2 1\n") != std::string::npos);
  CHECK(s.find("\n8 0 1 2 3 4 5 6 7\n") != std::string::npos);
  const std::size_t types = s.find("\nCELL_TYPES 7\n");
  REQUIRE(types != std::string::npos);
  CHECK(s.substr(types) == "\nCELL_TYPES 7\n9\n9\n9\n9\n9\n9\n12\n");
}

TEST_CASE("io: OBJ reader") {
  const MeshData m =
      obj("# cube-ish\n"
          "mtllib x.mtl\n"
          "o thing\n"
          "v 0 0 0\n"
          "v 1 0 0 1.0\n"
          "\n"
          "v 1 1 0\r\n"
          "vn 0 0 1\n"
          "vt 0 0\n"
          "v 0 1 0  # comment\n"
          "g group\n"
          "usemtl m\n"
          "s off\n"
          "f 1 2 3 4\n"
          "f 1/1 2/2/2 3//3 4/4/4\n"
          "f -4 -3 -2 -1\n"
          "f 5 1 2 3\n"  // forward reference to a later vertex
          "v 2 2 2\n");
  REQUIRE(m.points.size() == 5);
  CHECK(m.points[1].x == 1);
  CHECK(m.point_line == std::vector<int>{4, 5, 7, 10, 18});
  REQUIRE(m.quads.size() == 4);
  CHECK(m.quads[0] == Quad{0, 1, 2, 3});
  CHECK(m.quads[1] == Quad{0, 1, 2, 3});
  CHECK(m.quads[2] == Quad{0, 1, 2, 3});
  CHECK(m.quads[3] == Quad{4, 0, 1, 2});
  CHECK(m.quad_line == std::vector<int>{14, 15, 16, 17});
}

TEST_CASE("io: OBJ errors") {
  CHECK_THROWS_WITH_AS(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
                       "t.obj:4: face with 3 vertices: hexcp reads quadrilateral surfaces only",
                       InputError);
  CHECK_THROWS_WITH_AS(obj("v 0 0\n"), "t.obj:1: expected 3 coordinates, found 2", InputError);
  CHECK_THROWS_WITH_AS(obj("v 0 a 0\n"), "t.obj:1: expected a coordinate, found 'a'", InputError);
  CHECK_THROWS_WITH_AS(obj("v 0 nan 0\n"), "t.obj:1: coordinate 'nan' is not a finite number",
                       InputError);
  CHECK_THROWS_WITH_AS(obj("v 0 0 0\nf 1 x 1 1\n"), "t.obj:2: expected a vertex index, found 'x'",
                       InputError);
  CHECK_THROWS_WITH_AS(obj("v 0 0 0\nf 1 1 1 1\nf 1 1 1 2\n"),
                       "t.obj:3: face 2: vertex index 2 out of range 1..1", InputError);
  CHECK_THROWS_WITH_AS(obj("v 0 0 0\nf 1 1 0 1\n"),
                       "t.obj:2: face 1: vertex index 0 out of range 1..1", InputError);
  CHECK_THROWS_WITH_AS(obj("v 0 0 0\nv 0 0 0\nf 1 1 -3 1\n"),
                       "t.obj:3: face 1: vertex index -3 out of range -2..-1", InputError);
  CHECK_THROWS_WITH_AS(obj("# nothing\n"), "t.obj: no vertices ('v' lines)", InputError);
}

TEST_CASE("io: OFF reader") {
  SUBCASE("counts on their own line, comments, blank lines") {
    const MeshData m =
        off("OFF\n"
            "# a comment\n"
            "\n"
            "5 2 0\n"
            "0 0 0\n1 0 0\n1 1 0\n0 1 0 # c\n"
            "\n"
            "2 2 2 255 0 0\n"  // extra colour values are ignored
            "4 0 1 2 3\n"
            "4 4 3 2 1 0.5 0.5 0.5\n");
    REQUIRE(m.points.size() == 5);
    CHECK(m.points[4].z == 2);
    CHECK(m.point_line == std::vector<int>{5, 6, 7, 8, 10});
    REQUIRE(m.quads.size() == 2);
    CHECK(m.quads[0] == Quad{0, 1, 2, 3});
    CHECK(m.quads[1] == Quad{4, 3, 2, 1});
    CHECK(m.quad_line == std::vector<int>{11, 12});
  }
  SUBCASE("counts on the header line") {
    const MeshData m = off("off 4 1 4\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 3 2 1 0\n");
    CHECK(m.points.size() == 4);
    CHECK(m.quads[0] == Quad{3, 2, 1, 0});
  }
}

TEST_CASE("io: OFF errors") {
  CHECK_THROWS_WITH_AS(off("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n"),
                       "t.off:7: face with 3 vertices: hexcp reads quadrilateral surfaces only",
                       InputError);
  CHECK_THROWS_WITH_AS(off("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 4\n"),
                       "t.off:7: face 1: vertex index 4 out of range 0..3", InputError);
  CHECK_THROWS_WITH_AS(off("OFF\n4 1 0\n0 0 0\n1 0 0\n"),
                       "t.off:4: unexpected end of file: read 2 of 4 vertices", InputError);
  CHECK_THROWS_WITH_AS(off("OFF\n1 2 0\n0 0 0\n4 0 0 0 0\n"),
                       "t.off:4: unexpected end of file: read 1 of 2 faces", InputError);
  CHECK_THROWS_WITH_AS(off("OFF\n-1 2 0\n"), "t.off:2: negative count -1", InputError);
  CHECK_THROWS_WITH_AS(off("PLY\n"), "t.off:1: expected an 'OFF' header, found 'PLY'", InputError);
  CHECK_THROWS_WITH_AS(off("4OFF\n"), "t.off:1: OFF variant '4OFF' is not supported", InputError);
  CHECK_THROWS_WITH_AS(off(""), "t.off: empty file (expected an 'OFF' header)", InputError);
  CHECK_THROWS_WITH_AS(off("OFF\n1 0 0\n0 x 0\n"), "t.off:3: expected a coordinate, found 'x'",
                       InputError);
  CHECK_THROWS_WITH_AS(off("OFF\n1 1 0\n0 0 0\n4 0 0 0\n"),
                       "t.off:4: expected 4 vertex indices, found 3", InputError);
}

TEST_CASE("io: read_mesh and write_mesh through files") {
  TempDir dir;
  const std::string mesh = (dir.path / "cube.mesh").string();
  write_mesh(mesh, cube());
  const MeshData r = read_mesh(mesh);
  CHECK(r.source == mesh);
  CHECK(r.quads == cube().quads);
  CHECK(r.hexes == cube().hexes);

  const std::string vtk = (dir.path / "cube.VTK").string();
  write_mesh(vtk, cube());
  CHECK(slurp(vtk).rfind("# vtk DataFile Version 3.0\n", 0) == 0);
  CHECK_THROWS_WITH_AS(
      read_mesh(vtk),
      (vtk + ": reading .vtk files is not supported (use .mesh, .obj or .off)").c_str(),
      InputError);

  MeshData surface = cube();
  surface.hexes.clear();
  for (const char* name : {"cube.obj", "cube.off"}) {
    const std::string p = (dir.path / name).string();
    CHECK_THROWS_AS(write_mesh(p, cube()), InputError);  // hexahedra do not fit
    write_mesh(p, surface);
    const MeshData s = read_mesh(p);
    CHECK(s.quads == surface.quads);
    CHECK(s.points.size() == 8);
  }
  CHECK(dir.entries() == 4);  // no temporary files left behind

  const std::string missing = (dir.path / "missing.mesh").string();
  CHECK_THROWS_WITH_AS(read_mesh(missing),
                       (missing + ": cannot open: No such file or directory").c_str(), InputError);
}

TEST_CASE("io: write_atomically") {
  TempDir dir;
  const std::string target = (dir.path / "out.txt").string();
  write_atomically(target, [](std::ostream& o) { o << "first\n"; });
  CHECK(slurp(target) == "first\n");
  write_atomically(target, [](std::ostream& o) { o << "second\n"; });
  CHECK(slurp(target) == "second\n");
  CHECK(dir.entries() == 1);

  SUBCASE("a failing fill leaves the target intact and no temporary file") {
    CHECK_THROWS_WITH_AS(write_atomically(target,
                                          [](std::ostream& o) {
                                            o << "half of a file";
                                            throw std::logic_error("boom");
                                          }),
                         "boom", std::logic_error);
    CHECK(slurp(target) == "second\n");
    CHECK(dir.entries() == 1);
  }
  SUBCASE("a missing directory is an error, not created") {
    const std::string bad = (dir.path / "nodir" / "out.txt").string();
    CHECK_THROWS_WITH_AS(write_atomically(bad, [](std::ostream& o) { o << "x"; }),
                         (bad + ": cannot write: No such file or directory").c_str(),
                         std::runtime_error);
    CHECK(!fs::exists(dir.path / "nodir"));
    CHECK(dir.entries() == 1);
  }
  SUBCASE("renaming over a directory fails and cleans up") {
    fs::create_directory(dir.path / "sub");
    const std::string bad = (dir.path / "sub").string();
    CHECK_THROWS_AS(write_atomically(bad, [](std::ostream& o) { o << "x"; }), std::runtime_error);
    CHECK(dir.entries() == 2);
    CHECK(fs::is_directory(dir.path / "sub"));
  }
}
