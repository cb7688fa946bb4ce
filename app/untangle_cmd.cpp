// hexcp — the command: untangle. Coordinates for the interior vertices of a
// combinatorial mesh that make every hexahedron valid, the boundary fixed
// (geometry/untangle.hpp). The output is written only if every hexahedron is
// valid; otherwise the command says why and exits 1.
#include <iomanip>
#include <iostream>

#include "app/commands.hpp"
#include "app/geometry.hpp"
#include "mesh/error.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/io.hpp"

namespace hexcp::app {

namespace {

struct UntangleInput {
  QuadMesh boundary;
  MeshData mesh;
  bool mirrored = false;  ///< the hexahedra were listed inside out; reordered
};

/// Reads and checks the boundary and the mesh; prints the error and
/// returns false on bad input.
bool read_input(const std::string& bfile, const std::string& mfile, UntangleInput* in) {
  try {
    in->boundary = QuadMesh::from_data(read_mesh(bfile));
    in->mesh = read_mesh(mfile);
  } catch (const InputError& e) {
    std::cerr << "hexcp untangle: " << e.what() << "\n";
    return false;
  }
  const int nv = static_cast<int>(in->mesh.points.size());
  const HexMeshReport r = check_hex_mesh(in->boundary, in->mesh.hexes, nv, 1);
  if (!r.valid) {
    std::cerr << "hexcp untangle: " << mfile << ": not a valid mesh of " << bfile << ": "
              << (r.failures.empty() ? "no hexahedra" : r.failures.front())
              << " (hexcp check lists every failure)\n";
    return false;
  }
  // A mirrored mesh lists every hexahedron inside out: swap the two faces
  // v0..v3 and v4..v7 (the same cells) so that positive means valid.
  in->mirrored = r.mirrored;
  if (r.mirrored)
    for (Hex& h : in->mesh.hexes) h = {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]};
  return true;
}

void report_text(const UntangleResult& r, const std::string& out, bool mirrored) {
  if (mirrored)
    std::cout << "the mesh is mirrored: every hexahedron reordered (v5..v8, v1..v4) to face "
                 "the boundary's way\n";
  std::cout << "before: " << quality_text(r.before) << "\n"
            << "after:  " << quality_text(r.after) << "\n";
  if (!r.boundary_bound_at.empty() && r.boundary_bound > quality_tolerance &&
      r.boundary_bound < 1 - 1e-9)
    std::cout << "bound:  no placement has a minimum above " << r.boundary_bound << ", that of "
              << r.boundary_bound_at << "\n";
  std::cout << (r.success ? "untangled" : "FAILED: " + r.reason) << " (" << r.iterations
            << " Newton steps, " << std::fixed << std::setprecision(3) << r.time_s << " s)"
            << (r.success ? " -> " + out : ": nothing written") << "\n";
  std::cout.unsetf(std::ios::floatfield);
}

void report_json(const UntangleResult& r, const std::string& out, bool mirrored) {
  Json j;
  j.boolean("success", r.success)
      .str("reason", r.reason)
      .str("output", r.success ? out : "")
      .boolean("mirrored", mirrored)
      .num("iterations", r.iterations)
      .real("time_s", r.time_s)
      .real("boundary_bound", r.boundary_bound)
      .str("boundary_bound_at", r.boundary_bound_at)
      .object("before", quality_json(r.before))
      .object("after", quality_json(r.after));
  std::cout << j.dump() << std::endl;
}

}  // namespace

int cmd_untangle(const std::vector<std::string>& args) {
  po::options_description desc("options");
  std::string bfile, mfile, out;
  UntangleOptions opt;
  desc.add_options()("boundary", po::value(&bfile)->required(), "the quad surface")(
      "mesh", po::value(&mfile)->required(), "a hexahedral mesh of it (.mesh)")(
      "output,o", po::value(&out)->required(), "the untangled mesh (.mesh or .vtk)")(
      "time-limit", po::value<std::string>()->default_value("10"),
      "stop after S seconds (0: only check the placement)")(
      "min-quality", po::value<std::string>()->default_value("1e-6"),
      "success: every scaled Jacobian above this (-1..1)")(
      "start", po::value<std::string>()->default_value("laplacian"),
      "laplacian (each interior vertex the mean of its neighbours) or file (the mesh's own)")(
      "json", "print one JSON object");
  po::positional_options_description pos;
  pos.add("boundary", 1).add("mesh", 1);
  po::variables_map vm;
  int status;
  if (!parse("untangle", "BOUNDARY MESH -o OUT [--time-limit S] [--json]", args, desc, pos, vm,
             &status))
    return status;
  if (!seconds_option(vm, "time-limit", "untangle", &opt.time_limit_s, "only check the placement") ||
      !real_in_range(vm, "min-quality", -1, 1, "untangle", &opt.min_quality,
                     "a scaled Jacobian"))
    return exit_usage;
  const std::string start = vm["start"].as<std::string>();
  if (start != "laplacian" && start != "file") {
    std::cerr << "hexcp untangle: --start is laplacian or file, not '" << start << "'\n";
    return exit_usage;
  }
  UntangleInput in;
  if (!read_input(bfile, mfile, &in)) return exit_usage;
  const int nv = static_cast<int>(in.mesh.points.size());
  const UntangleResult r = untangle(in.boundary.points(), in.mesh.hexes, nv, opt,
                                    start == "file" ? &in.mesh.points : nullptr);
  if (r.success) {
    MeshData m{mfile, r.points, in.boundary.quads(), in.mesh.hexes, {}, {}, {}};
    try {
      write_mesh(out, m);
    } catch (const std::exception& e) {
      std::cerr << "hexcp untangle: " << e.what() << "\n";
      return 1;
    }
  }
  if (vm.count("json")) report_json(r, out, in.mirrored);
  else report_text(r, out, in.mirrored);
  return r.success ? 0 : 1;
}

}  // namespace hexcp::app
