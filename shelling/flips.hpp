// hexcp — shelling: quad flips (thesis, 5.1.2–5.1.3, Figure 32).
//
// A hexahedron of a shelling meets the ones before it in a disk of 1 to 5
// of its faces. Read on the surface of the region still to fill, inserting
// it is a quad flip: a disk of k surface quads laid out like k faces of a
// cube (the glued faces) is replaced by the 6 - k other faces. Six
// patterns: 1 face (4 new vertices), 2 adjacent faces (2 new), 3 around a
// vertex of degree 3 (1 new), 3 in a row, 4 faces (the complement of 2
// adjacent ones), 5 faces; a surface of 6 quads bounding a cube is closed
// by its hexahedron. The inserted hexahedron is the union of the pattern
// before and after the flip.
//
// Conventions. The surface is oriented away from the side where the
// hexahedron goes (the region to fill is behind it): each glued quad, as
// oriented on the surface, is an outward face of the hexahedron (VTK
// order, mesh/hex_pattern.hpp), and the new quads are the hexahedron's
// other faces reversed. The table of small shellable boundaries grows
// meshes outwards, so its surfaces are oriented into the mesh.
//
// Occurrences (find_flips) are embeddings of the glued faces into the
// surface: one face is anchored at a half-edge and the others are found
// across edges, as in Algorithm 5; they must be distinct quads with the
// cube's adjacencies, the vertices distinct, and a vertex whose three cube
// faces are all glued must have degree 3 on the surface (its star is in the
// disk). Each occurrence is listed once, in a fixed order.
//
// Compatibility (compatible): the hexahedron may join the partial mesh if
//  1. every pair of its vertices passes PairRelations::forbidden_into (E, D_Q and
//     D_H stay disjoint, no interior diagonal twice): the rule and the
//     relations of the exhaustive model (mesh/pair_relations.hpp);
//  2. no new face has a diagonal that is already a quad's diagonal;
//  3. no edge of it outside its glued faces is already an edge of the
//     complex. Only the patterns "3 in a row" and "4 faces" create an edge
//     between two existing vertices; if that edge were a surface edge the
//     surface would stop being a manifold, and if it were an edge inside
//     the mesh the mesh would be pinched along it (not a ball). With 3, the
//     region left stays a ball and the mesh built is a shelling.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "mesh/pair_relations.hpp"
#include "mesh/types.hpp"
#include "symmetry/quad_graph.hpp"

namespace hexcp::shell {

using sym::QuadGraph;

enum class Pattern : std::uint8_t {
  OneFace = 0,
  TwoFaces = 1,
  Corner = 2,
  Strip = 3,
  FourFaces = 4,
  FiveFaces = 5,
  Close = 6,
};
inline constexpr int num_patterns = 7;
const char* pattern_name(Pattern p);

struct Flip {
  Hex hex{};                      ///< labels; new vertices numbered from first_fresh
  std::array<int, 6> quad{};      ///< the surface quad of each glued face, -1 for new faces
  std::uint8_t glued = 0;         ///< bit f: cube face f (cube::faces) is a surface quad
  std::uint8_t fresh = 0;         ///< how many new vertices
  Pattern pattern = Pattern::OneFace;
  int anchor = -1;                ///< the half-edge the occurrence was found from
  bool is_glued(int f) const { return glued >> f & 1u; }
  /// Position i of the hexahedron is a vertex of the surface (not new).
  bool old_vertex(int i) const;
};

/// Every occurrence of the six patterns on g (and, if g has 6 quads and
/// bounds a cube, the closing hexahedron, listed last). New vertices get
/// labels first_fresh, first_fresh + 1, ...
void find_flips(const QuadGraph& g, int first_fresh, std::vector<Flip>& out);

/// Whether g has 6 quads bounding a cube; if so, *f is its hexahedron.
bool find_closing(const QuadGraph& g, Flip* f);

/// The flip that inserts hexahedron `h` on g, if there is one: the faces
/// of h that are quads of g (as oriented) must form a pattern, and the
/// other vertices of h must be new (`is_new(label)`).
bool flip_for_hex(const QuadGraph& g, const Hex& h, const std::function<bool(int)>& is_new,
                  Flip* f);

/// Rules 1–3 above against the relations of the partial mesh (over every
/// label of f.hex).
bool compatible(const Flip& f, const PairRelations& rel);

/// Rules 1 and 2, and of rule 3 only what keeps the surface g a manifold
/// (the new edge is not an edge of g): pinched meshes pass. Not a shelling
/// rule; for measuring what rule 3 changes (the table's counts).
bool compatible_allowing_pinches(const Flip& f, const PairRelations& rel, const QuadGraph& g);

/// The quads of the surface after the flip: g's quads but the glued ones,
/// in order, then the new faces, reversed, in cube::faces order.
void apply_flip(const QuadGraph& g, const Flip& f, std::vector<Quad>& out);

}  // namespace hexcp::shell
