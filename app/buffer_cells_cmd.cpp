// hexcp — the command: buffer-cells. Writes every buffer-cell type of
// Erickson's construction (construct/cell_types.hpp) as a quad surface in
// canonical labels on the unit cube, DIR/cell-K.mesh, and DIR/cells.json
// with each type's figures, configurations and the role of every vertex
// and quad (top, bottom, wall, vertical edge).
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/commands.hpp"
#include "app/json.hpp"
#include "app/options.hpp"
#include "construct/cell_types.hpp"
#include "mesh/io.hpp"

namespace hexcp::app {

namespace {

/// The role of each canonical label, and of each quad, of type t.
Json type_json(const construct::CellType& t) {
  using namespace construct;
  const CellSurface s = cell_surface(t.representative);
  std::vector<std::string> vroles(t.vertices), qroles;
  for (int l : s.labels) {
    std::string r = role::kind(l);
    if (l >= role::vertical(0, 0) && l < role::wall(0))
      r += " of corner " + std::to_string((l - role::vertical(0, 0)) / 2);
    vroles[t.canon_of_local[l]] = r;
  }
  int at = 1;
  qroles.push_back("top");
  for (int i = 0; i < 4; ++i)
    for (std::size_t k = 0; k < wall_quads(t.representative, i).size(); ++k, ++at)
      qroles.push_back(s.wall_name(i));
  for (; at < t.quads; ++at) qroles.push_back("bottom");
  std::vector<long long> keys(t.config_keys.begin(), t.config_keys.end());
  Json j;
  j.str("name", t.name())
      .str("file", t.name() + ".mesh")
      .str("family", family_name(t.representative.family))
      .num("quads", t.quads)
      .num("vertices", t.vertices)
      .num("odd_walls", t.representative.odd_count())
      .num("diagonal_colour", t.representative.colour(t.representative.diagonal))
      .nums("configurations", keys)
      .strs("vertex_roles", vroles)
      .strs("quad_roles", qroles);
  return j;
}

}  // namespace

int cmd_buffer_cells(const std::vector<std::string>& args) {
  po::options_description desc("options");
  std::string out;
  desc.add_options()("output,o", po::value(&out)->required(), "the directory to write the cells to")(
      "json", "last stdout line: one JSON object listing the types");
  po::variables_map vm;
  int status;
  if (!parse("buffer-cells", "-o DIR [--json]", args, desc, {}, vm, &status)) return status;
  try {
    check_output_dir(out);
    std::filesystem::create_directories(out);
    std::vector<std::string> types;
    for (const construct::CellType& t : construct::cell_types()) {
      write_mesh((std::filesystem::path(out) / (t.name() + ".mesh")).string(), construct::canonical_cell_mesh(t));
      types.push_back(type_json(t).dump());
      if (!vm.count("json")) std::cout << t.name() << ": " << t.describe() << ", " << t.config_keys.size() << " configurations\n";
    }
    std::string list = "[";
    for (std::size_t i = 0; i < types.size(); ++i) list += (i ? ",\n" : "\n") + types[i];
    list += "\n]\n";
    write_atomically((std::filesystem::path(out) / "cells.json").string(), [&](std::ostream& o) { o << list; });
    if (vm.count("json")) {
      Json j;
      j.num("types", static_cast<long long>(types.size())).str("output", out);
      std::cout << j.dump() << std::endl;
    }
  } catch (const std::exception& e) {
    std::cerr << "hexcp buffer-cells: " << e.what() << "\n";
    return exit_usage;
  }
  return 0;
}

}  // namespace hexcp::app
