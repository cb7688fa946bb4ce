// hexcp — the command: `hexcp CMD ...`.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "search/driver.hpp"

namespace {

const char* usage =
    "hexcp: enumerate the combinatorial hexahedral meshes bounded by a quad surface\n"
    "\n"
    "usage: hexcp COMMAND [options]   (hexcp COMMAND --help for its options)\n"
    "\n"
    "commands:\n"
    "  info BOUNDARY               the surface's figures, topology and whether a mesh can exist\n"
    "  check BOUNDARY SOLUTION...  validate hexahedral meshes against a boundary\n"
    "  convert IN OUT              convert between .mesh, .obj, .off (in) and .mesh, .vtk (out)\n"
    "  search BOUNDARY -H H -V V   list every mesh with at most H hexahedra and V interior vertices\n"
    "  bound BOUNDARY --by interior-vertices|hexes --to B\n"
    "                              exhaust levels A..B: \"no mesh with at most k ...\" (thesis 4.1.4)\n"
    "  quality MESH...             scaled Jacobian of the hexahedra (as VTK's vtkMeshQuality)\n"
    "  untangle BOUNDARY MESH -o OUT\n"
    "                              move the interior vertices until every hexahedron is valid\n"
    "  shell BOUNDARY -H H [-V V]  every shellable mesh (by quad flips), each class up to symmetry once\n"
    "  table build|info            the table of boundaries shellable with at most n hexahedra\n"
    "  mesh BOUNDARY [--table T]   find one mesh by quad flips and the table (thesis 5.2)\n"
    "  simplify BOUNDARY MESH -o OUT\n"
    "                              a smaller mesh with the same boundary, by remeshing cavities (4.2)\n"
    "  buffer-cells -o DIR         the buffer cells of Erickson's construction, as surfaces\n"
    "  construct BOUNDARY -o OUT   a mesh of any even sphere at once, by Erickson's construction (5.3)\n"
    "\n"
    "files: MEDIT .mesh (1-based; VTK hexahedron order), Wavefront .obj, .off; .vtk out.\n";

/// The command `cmd` with `args`; every error it lets through (an exception
/// of the standard library, the system refusing a thread) ends it with a
/// message and status 2, never with an abort.
int run_command(const std::string& cmd, const std::vector<std::string>& args) {
  try {
    if (cmd == "info") return hexcp::app::cmd_info(args);
    if (cmd == "check") return hexcp::app::cmd_check(args);
    if (cmd == "convert") return hexcp::app::cmd_convert(args);
    if (cmd == "search") return hexcp::app::cmd_search(args);
    if (cmd == "bound") return hexcp::app::cmd_bound(args);
    if (cmd == "quality") return hexcp::app::cmd_quality(args);
    if (cmd == "untangle") return hexcp::app::cmd_untangle(args);
    if (cmd == "shell") return hexcp::app::cmd_shell(args);
    if (cmd == "table") return hexcp::app::cmd_table(args);
    if (cmd == "mesh") return hexcp::app::cmd_mesh(args);
    if (cmd == "simplify") return hexcp::app::cmd_simplify(args);
    if (cmd == "buffer-cells") return hexcp::app::cmd_buffer_cells(args);
    if (cmd == "construct") return hexcp::app::cmd_construct(args);
  } catch (const std::exception& e) {
    std::cerr << "hexcp " << cmd << ": " << e.what() << "\n";
    return hexcp::app::exit_usage;
  } catch (...) {
    std::cerr << "hexcp " << cmd << ": an unexpected error\n";
    return hexcp::app::exit_usage;
  }
  std::cerr << "hexcp: unknown command '" << cmd << "'\n\n" << usage;
  return hexcp::app::exit_usage;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << usage;
    return args.empty() ? hexcp::app::exit_usage : 0;
  }
  if (args[0] == "--version") {
    std::cout << "hexcp " << HEXCP_VERSION << "\n"
              << "MPI search (search --mpi): " << (hexcp::mpi_available() ? "on" : "off") << "\n";
    return 0;
  }
  const std::string cmd = args[0];
  args.erase(args.begin());
  return run_command(cmd, args);
}
