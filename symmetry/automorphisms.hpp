// hexcp — symmetry: the combinatorial automorphisms of a quad surface and
// the isomorphism of two surfaces (thesis, 5.1.4.1, Algorithm 5).
//
// A symmetry is a permutation of the vertices that maps quads onto quads
// (orientation may be reversed). It is found from one assumption: quad q0,
// read from a dart, is the image of the quad read from another dart (8
// choices per quad: 4 rotations, 2 directions). The traversal of
// symmetry/quad_graph.hpp then walks both surfaces in lockstep, breadth-
// first across edges, extending the map at each new quad; it stops at the
// first contradiction (a vertex with two images, two vertices with one) or
// at a vertex mapped onto one of another degree. Trying the 8|Q| darts of
// the target for one fixed dart of the source gives the whole group (each
// automorphism maps the fixed quad somewhere); the first success between
// two surfaces is an isomorphism. Cost: O(|Q|) per assumption, O(|Q|^2)
// for the group; degree pruning rejects most assumptions at once.
//
// Surfaces with several components: a symmetry maps each component onto an
// isomorphic one; the group is enumerated as the product of the component
// maps (it can be large: `max_elements` bounds it). Plain C++, no Gecode.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "mesh/quad_mesh.hpp"
#include "symmetry/quad_graph.hpp"

namespace hexcp::sym {

/// A vertex map between two surfaces (or of one onto itself), by label:
/// image[v] is the image of label v (-1 for labels not in the surface).
struct SurfaceMap {
  std::vector<int> image;
  /// True if every quad keeps its orientation (on every component).
  bool preserves_orientation = true;
};

/// Algorithm 5 for one assumption: extends the map sending dart `da` of a
/// to dart `db` of b over da's component. On success `local_map` (sized
/// a.num_vertices(), -1 outside the component) holds local a -> local b.
/// False on a contradiction or a degree mismatch.
bool extend_from_darts(const QuadGraph& a, int da, const QuadGraph& b, int db,
                       std::vector<int>& local_map);

/// Every automorphism of g, the identity first; throws std::length_error
/// if there are more than max_elements.
std::vector<SurfaceMap> automorphisms(const QuadGraph& g, std::size_t max_elements = 1u << 20);
/// Of a validated surface (its vertices 0..n-1).
std::vector<SurfaceMap> automorphisms(const QuadMesh& m, std::size_t max_elements = 1u << 20);

/// An isomorphism from a onto b (a map of labels of a to labels of b), or
/// none.
std::optional<SurfaceMap> isomorphism(const QuadGraph& a, const QuadGraph& b);
std::optional<SurfaceMap> isomorphism(const QuadMesh& a, const QuadMesh& b);

struct Orbits {
  std::vector<int> vertex;  ///< orbit number of each vertex label (-1: unused label)
  std::vector<int> quad;    ///< orbit number of each quad
  int num_vertex_orbits = 0, num_quad_orbits = 0;
};

/// Orbits of vertices and quads of g under `group` (maps of g onto itself).
/// Orbits are numbered in order of their smallest member.
Orbits orbits(const QuadGraph& g, const std::vector<SurfaceMap>& group);

/// The quad of g that quad q is mapped onto by `map` (an automorphism), or -1.
int image_quad(const QuadGraph& g, const SurfaceMap& map, int q);

}  // namespace hexcp::sym
