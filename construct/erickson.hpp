// hexcp — construct: Erickson's construction (thesis 5.3; Eppstein 1999,
// Erickson 2014): a hexahedral mesh of any quadrangulated sphere with an
// even number n of quads, at once, with at most c n hexahedra.
//
//  1. Each quad is split by a diagonal (construct/diagonals.hpp): a
//     simplicial sphere of 2n triangles.
//  2. An inner copy of that sphere (each vertex pulled towards an apex) is
//     coned to the apex: 2n tetrahedra, a simplicial ball; each tetrahedron
//     is cut into 4 hexahedra (corner, edge midpoints, face centres,
//     centre), so the inner surface is every triangle cut into 3 quads.
//  3. Between the input and the inner surface, one buffer cell per input
//     quad (construct/buffer_cell.hpp), the odd walls a T-join
//     (construct/t_join.hpp) or its complement, each cell meshed by its
//     type's template, pillowed (construct/templates.hpp); the T-join or its
//     complement and each quad's diagonal are chosen for the smaller cells.
// The cells' meshes agree on the walls (each wall's quads depend only on
// its edge), the tetrahedra's on the inner surface; the cells fill the
// thickened sphere between the two surfaces, the cone the ball inside, so
// the union is a mesh of the ball (docs/construct.md has the argument).
// H = 8n + sum over the cells of the template's hexahedra plus the cell's
// quads (pillowing): at most (8 + (a1 + a3) / 2) n, a1 and a3 the smallest
// pillowed cells for one and for three odd walls.
// Linear time and memory; the boundary's vertices keep labels 0..nb-1.
//
// Coordinates: the apex where it sees every triangle if the input allows
// (found by raising the smallest distance to the triangles' planes from
// the centroid), the inner surface the input scaled by `inner_scale`
// about it, every split point the barycentre of what it splits, the
// verticals cut evenly, the templates' interior vertices mapped from their
// cube by the trilinear map of the cell's 8 corners. The result is valid
// combinatorially; geometrically it may be tangled (geometry/untangle).
#pragma once

#include <string>
#include <vector>

#include "construct/templates.hpp"
#include "mesh/quad_mesh.hpp"
#include "mesh/types.hpp"

namespace hexcp::construct {

struct ConstructOptions {
  CellFamily family = CellFamily::Erickson;
  bool pillow = true;
  double inner_scale = 0.5;  ///< the inner surface: the input scaled about the apex
};

struct ConstructStats {
  long quads = 0, input_vertices = 0;
  long tet_hexes = 0, cell_hexes = 0, hexes = 0, vertices = 0;
  std::vector<long> cells_by_type;  ///< by CellType::index
  long three_odd_cells = 0;         ///< cells with three odd walls
  Vec3 apex;
  bool apex_sees_every_face = false;
  double constant() const { return quads ? static_cast<double>(hexes) / static_cast<double>(quads) : 0; }
};

struct Construction {
  std::vector<Hex> hexes;
  std::vector<Vec3> points;  ///< the first input_vertices are the input's
  int num_vertices = 0;
  ConstructStats stats;
};

/// Why the construction does not apply to `b` ("" if it does): what the
/// surface is instead of a sphere, or "no mesh exists: " an odd number of
/// quads or two quads with one diagonal (construct/diagonals.hpp).
std::string construct_refusal(const QuadMesh& b);

/// The construction; throws InputError with construct_refusal() if it does
/// not apply, std::runtime_error if a cell type has no template.
Construction erickson_construct(const QuadMesh& b, const TemplateSet& templates,
                                const ConstructOptions& options = {});

/// A point that sees every triangle (a, b, c) of `tris` (outward) from
/// inside, if the search finds one: *sees says whether it does.
Vec3 kernel_point(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& tris, bool* sees);

}  // namespace hexcp::construct
