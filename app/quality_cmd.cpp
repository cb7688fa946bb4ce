// hexcp — the command: quality. The scaled Jacobian of every hexahedron of
// a mesh file, as VTK's vtkMeshQuality and Verdict compute it
// (geometry/quality.hpp).
#include <iostream>

#include "app/commands.hpp"
#include "app/geometry.hpp"
#include "mesh/error.hpp"
#include "mesh/io.hpp"

namespace hexcp::app {

namespace {

/// Prints one file's report; false if the file could not be read.
bool report_file(const std::string& file, bool json, std::size_t worst, bool* all_valid) {
  QualityReport q;
  try {
    const MeshData d = read_mesh(file);
    if (d.hexes.empty()) throw InputError(where(file, 0) + "no hexahedra");
    q = mesh_quality(d.points, d.hexes, worst);
  } catch (const InputError& e) {
    std::cerr << "hexcp quality: " << e.what() << "\n";
    return false;
  }
  if (!q.valid()) *all_valid = false;
  if (json) {
    Json j;
    j.str("file", file);
    std::cout << add_quality_fields(j, q).dump() << "\n";
    return true;
  }
  std::cout << file << ": " << quality_text(q) << (q.valid() ? "" : ": NOT VALID") << "\n";
  if (!q.worst.empty()) {
    std::cout << "  worst:";
    for (std::size_t i = 0; i < q.worst.size(); ++i)
      std::cout << (i ? "," : "") << " hexahedron " << q.worst[i].hex + 1 << " "
                << q.worst[i].scaled_jacobian;
    std::cout << "\n";
  }
  return true;
}

}  // namespace

int cmd_quality(const std::vector<std::string>& args) {
  po::options_description desc("options");
  std::vector<std::string> files;
  int worst = 5;
  desc.add_options()("mesh", po::value(&files)->required(), "hexahedral meshes (.mesh)")(
      "json", "one JSON object per file")(
      "worst", po::value<std::string>()->default_value("5"), "list the N lowest hexahedra");
  po::positional_options_description pos;
  pos.add("mesh", -1);
  po::variables_map vm;
  int status;
  if (!parse("quality", "MESH... [--json] [--worst N]", args, desc, pos, vm, &status))
    return status;
  if (!integer_in_range(vm, "worst", 0, max_limit, "quality", &worst)) return exit_usage;
  bool all_valid = true, unreadable = false;
  for (const std::string& f : files)
    if (!report_file(f, vm.count("json") > 0, static_cast<std::size_t>(worst), &all_valid))
      unreadable = true;
  return unreadable ? exit_usage : all_valid ? 0 : 1;
}

}  // namespace hexcp::app
