// hexcp — construct: the cell types, the isomorphism classes of the 32
// buffer-cell configurations (construct/buffer_cell.hpp), mirror images
// identified, each with a canonical labelling (symmetry/canonical_code.hpp).
// `hexcp buffer-cells` writes them; a template is a mesh of one of them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "construct/buffer_cell.hpp"
#include "mesh/types.hpp"

namespace hexcp::construct {

struct CellType {
  int index = 0;                  ///< 0.. in order of the first configuration's key
  CellConfig representative;      ///< the configuration of smallest key in the class
  std::vector<int> config_keys;   ///< every configuration of the class
  std::vector<std::uint8_t> code; ///< the canonical code
  int quads = 0, vertices = 0;
  /// canon_of_local[l]: the canonical label (0..vertices-1) of the
  /// representative's local label l (-1: unused).
  std::vector<int> canon_of_local;
  std::string name() const { return "cell-" + std::to_string(index); }
  /// "20 quads, 22 vertices, 1 wall of 4 quads, diagonal joins colour-0 corners"
  std::string describe() const;
};

/// The classes, in order of their smallest key.
const std::vector<CellType>& cell_types();

/// The type of configuration key k.
const CellType& type_of(int config_key);

/// The canonical code of a closed quad surface (empty if not connected or
/// over 255 vertices).
std::vector<std::uint8_t> surface_code(const std::vector<Quad>& quads);

/// The representative as a surface in canonical labels: points on the unit
/// cube, quads outward (the top one among them), no hexahedra.
MeshData canonical_cell_mesh(const CellType& t);

}  // namespace hexcp::construct
