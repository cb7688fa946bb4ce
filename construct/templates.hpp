// hexcp — construct: the templates, one hexahedral mesh per buffer-cell
// type (construct/cell_types.hpp), and each configuration's plan: its
// template mapped onto the configuration's surface and pillowed.
//
// A template is a .mesh file: a boundary (any labelling of a cell type's
// surface) and a valid mesh of it. Loading refuses, naming the file, one
// that does not read, whose boundary is no cell type's, or whose mesh fails
// check_hex_mesh; of several for one type the smallest is kept. The plan of
// configuration X maps the template onto X's surface by an isomorphism
// (mirror images allowed; the hexahedra reordered when it reverses
// orientation): of the isomorphisms, the one that best keeps the cube
// coordinates (up to the 8 symmetries of the square), so the template's
// interior vertices keep their places. Then one layer of hexahedra on every
// cell quad (mesh/pillow.hpp): cells meet only in whole layer hexahedra's
// faces, edges and vertices, and the cell stays valid however its walls
// are glued (thesis 5.3: 37 + 20 = 57 and 40 + 22 = 62 per cell).
// Plans are built once per configuration (32 at most): a cell of the
// construction is then a table lookup and a relabelling.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "construct/buffer_cell.hpp"
#include "construct/cell_types.hpp"
#include "mesh/types.hpp"

namespace hexcp::construct {

struct CellTemplate {
  std::string source;       ///< file name (or "builtin:NAME")
  int type = -1;            ///< CellType::index
  MeshData mesh;            ///< boundary vertices first, then interior ones
  int boundary_vertices = 0;
  bool mirrored = false;    ///< the hexahedra run against the boundary's orientation
};

/// A configuration's cell: hexahedra over local labels, role labels below
/// role::count and interior ones from role::count on.
struct CellPlan {
  const CellTemplate* from = nullptr;
  std::vector<Hex> hexes;
  int interior = 0;               ///< labels role::count .. role::count + interior - 1
  std::vector<Vec3> interior_cube;  ///< their places on the unit cube
  bool pillowed = true;
  bool keeps_roles = false;  ///< the isomorphism used is a symmetry of the square
};

class TemplateSet {
 public:
  /// The templates compiled into hexcp (examples/data/templates/).
  static TemplateSet builtin();
  /// Every .mesh file of `dir`; throws InputError naming a bad one.
  static TemplateSet load_dir(const std::string& dir);
  /// Adds one template; throws InputError naming `data.source` if it fits
  /// no cell type or is no valid mesh of its boundary.
  void add(MeshData data);

  /// The template of cell type t, or null.
  const CellTemplate* of_type(int t) const;
  /// Names the cell types of the family without a template ("" if none).
  std::string missing(CellFamily family) const;
  /// The family with a template for every type and, of those, the smaller
  /// hexahedra per cell (a cell of each type counted once); Erickson if
  /// neither is complete.
  CellFamily smaller_family() const;
  /// The plan of `config` (built on first use, cached: not thread-safe;
  /// add() drops the cache, and with it every reference returned); throws
  /// std::runtime_error if its type has no template.
  const CellPlan& plan(const CellConfig& config, bool pillow = true) const;
  const std::vector<CellTemplate>& all() const { return templates_; }

 private:
  std::vector<CellTemplate> templates_;
  mutable std::array<std::unique_ptr<CellPlan>, 2 * num_config_keys> plans_;
};

}  // namespace hexcp::construct
