// hexcp — the command: `hexcp CMD ...`.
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
    "  shell BOUNDARY -H H [-V V]  every shellable mesh (by quad flips), each class up to symmetry once\n"
    "  table build|info            the table of boundaries shellable with at most n hexahedra\n"
    "  mesh BOUNDARY [--table T]   find one mesh by quad flips and the table (thesis 5.2)\n"
    "\n"
    "files: MEDIT .mesh (1-based; VTK hexahedron order), Wavefront .obj, .off; .vtk out.\n";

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
  if (cmd == "info") return hexcp::app::cmd_info(args);
  if (cmd == "check") return hexcp::app::cmd_check(args);
  if (cmd == "convert") return hexcp::app::cmd_convert(args);
  if (cmd == "search") return hexcp::app::cmd_search(args);
  if (cmd == "bound") return hexcp::app::cmd_bound(args);
  if (cmd == "shell") return hexcp::app::cmd_shell(args);
  if (cmd == "table") return hexcp::app::cmd_table(args);
  if (cmd == "mesh") return hexcp::app::cmd_mesh(args);
  std::cerr << "hexcp: unknown command '" << cmd << "'\n\n" << usage;
  return hexcp::app::exit_usage;
}
