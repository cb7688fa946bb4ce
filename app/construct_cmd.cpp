// hexcp — the command: construct. A hexahedral mesh of any even
// quadrangulated sphere at once, by Erickson's construction with the
// buffer-cell templates (construct/erickson.hpp): parse, read, construct,
// check (and the ball test where the size allows), place, write, report.
// Nothing is written unless the check passes.
#include <chrono>
#include <iomanip>
#include <iostream>

#include "app/commands.hpp"
#include "app/construct_run.hpp"
#include "app/json.hpp"
#include "app/options.hpp"
#include "mesh/error.hpp"
#include "mesh/io.hpp"

namespace hexcp::app {

namespace {

struct ConstructArgs {
  std::string boundary, out, templates, cells;
  ConstructRunOptions run;
  bool json = false;
};

bool parse_construct(const std::vector<std::string>& args, ConstructArgs* a, int* status) {
  po::options_description desc("options");
  std::string geometry, cells;
  desc.add_options()("boundary", po::value(&a->boundary)->required(), "the quad surface (an even sphere)")(
      "output,o", po::value(&a->out)->required(), "the mesh (.mesh or .vtk)")(
      "templates", po::value(&a->templates),
      "a directory of cell templates (.mesh; default: the ones built in, examples/data/templates/)")(
      "cells", po::value(&cells)->default_value("auto"),
      "erickson (verticals in 2 and 3 segments: cells of 20 and 22 quads, thesis 5.3), eppstein (1 and 2: 16 "
      "and 18 quads) or auto (the family whose templates are smaller)")(
      "no-pillow", "put the templates in without the layer of hexahedra on each cell's quads (checked: "
                   "refused if the cells then meet badly)")(
      "geometry", po::value(&geometry)->default_value("untangle"),
      "untangle (the interior vertices moved until every hexahedron is valid, if the size allows) or place "
      "(the construction's coordinates only)")(
      "untangle-time", po::value<std::string>()->default_value("10"), "seconds of untangling at most")(
      "untangle-max-hexes", po::value<std::string>()->default_value("20000"),
      "untangle only meshes of at most this many hexahedra")(
      "ball-max-hexes", po::value<std::string>()->default_value("500"),
      "run the ball test (Regina; slow beyond a few hundred hexahedra) only up to this many hexahedra")(
      "json", "last stdout line: one JSON object with the figures");
  po::positional_options_description pos;
  pos.add("boundary", 1);
  po::variables_map vm;
  if (!parse("construct", "BOUNDARY -o OUT [--templates DIR] [--json]", args, desc, pos, vm, status))
    return false;
  *status = exit_usage;
  if (geometry != "untangle" && geometry != "place") {
    std::cerr << "hexcp construct: --geometry is untangle or place, not '" << geometry << "'\n";
    return false;
  }
  if (cells != "auto" && cells != "erickson" && cells != "eppstein") {
    std::cerr << "hexcp construct: --cells is erickson, eppstein or auto, not '" << cells << "'\n";
    return false;
  }
  a->cells = cells;
  a->run.untangle = geometry == "untangle";
  a->run.pillow = vm.count("no-pillow") == 0;
  a->json = vm.count("json") > 0;
  return seconds_option(vm, "untangle-time", "construct", &a->run.untangle_time_s, "no untangling") &&
         integer_in_range(vm, "untangle-max-hexes", 0, max_limit, "construct", &a->run.untangle_max_hexes) &&
         integer_in_range(vm, "ball-max-hexes", 0, max_limit, "construct", &a->run.ball_max_hexes);
}

}  // namespace

int cmd_construct(const std::vector<std::string>& args) {
  ConstructArgs a;
  int status = 0;
  if (!parse_construct(args, &a, &status)) return status;
  QuadMesh boundary;
  std::unique_ptr<construct::TemplateSet> templates;
  try {
    check_output_file(a.out);
    if (const MeshFormat f = format_of(a.out); f != MeshFormat::Medit && f != MeshFormat::Vtk)
      throw InputError(a.out + ": construct writes .mesh or .vtk");
    boundary = QuadMesh::from_data(read_mesh(a.boundary));
    if (const std::string why = construct::construct_refusal(boundary); !why.empty())
      throw InputError(a.boundary + ": " + why);
    templates = std::make_unique<construct::TemplateSet>(
        a.templates.empty() ? construct::TemplateSet::builtin() : construct::TemplateSet::load_dir(a.templates));
    a.run.family = a.cells == "erickson"   ? construct::CellFamily::Erickson
                   : a.cells == "eppstein" ? construct::CellFamily::Eppstein
                                           : templates->smaller_family();
    if (const std::string m = templates->missing(a.run.family); !m.empty())
      throw InputError((a.templates.empty() ? std::string("the built-in templates") : a.templates) +
                       ": no template for " + m);
  } catch (const std::exception& e) {
    std::cerr << "hexcp construct: " << e.what() << "\n";
    return exit_usage;
  }
  std::ostream& human = a.json ? std::cerr : std::cout;
  const ConstructRun r = run_construct(boundary, *templates, a.run);
  report_construct(r, human);
  if (r.error.empty()) {
    try {
      write_mesh(a.out, r.mesh);
      human << "written: " << a.out << "\n";
    } catch (const std::exception& e) {
      std::cerr << "hexcp construct: " << e.what() << "\n";
      return 1;
    }
  } else {
    std::cerr << "hexcp construct: " << r.error << "; nothing written\n";
  }
  if (a.json) std::cout << construct_json(r).str("output", r.error.empty() ? a.out : "").dump() << std::endl;
  return r.error.empty() ? 0 : 1;
}

}  // namespace hexcp::app
