// hexcp — mesh core: pinched vertices and edges (the mesh is a manifold).
//
// In a mesh of a domain in R^3 the hexahedra around a vertex form one ball:
// joined through their faces at the vertex they are one group, and the
// vertex's link — a triangle per hexahedron (its corner), an edge per quad
// at the vertex, a vertex per edge at it — is a sphere (Euler
// characteristic 2) for an interior vertex, a disc (1) for a boundary
// vertex. The hexahedra around an edge, joined through their faces at the
// edge, are one cycle (one path at a boundary edge). A mesh that breaks
// either is pinched: two groups meet only at a vertex or along an edge. The
// search's rule (propagators/manifold.hpp) checks each vertex and edge when
// its last open quad closes; `hexcp check` and the search's report use the
// whole-mesh check here.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "mesh/types.hpp"

namespace hexcp {

struct VertexLink {
  int components = 0;  ///< groups of hexahedra at the vertex, joined through faces at it
  int euler = 0;       ///< of the link: vertices - edges + triangles
};

/// The link of vertex v in `hexes` (only those containing v count).
VertexLink vertex_link(std::span<const Hex> hexes, int v);
/// Whether v's link is not one sphere (v >= nb) or one disc (v < nb).
bool vertex_pinched(std::span<const Hex> hexes, int v, int nb);

/// Groups of the hexahedra at edge (a, b), joined through faces at the edge.
int edge_fan_components(std::span<const Hex> hexes, int a, int b);

struct PinchReport {
  std::vector<int> vertices;               ///< pinched vertices
  std::vector<std::array<int, 2>> edges;   ///< pinched edges (a < b)
  bool pinched() const { return !vertices.empty() || !edges.empty(); }
};

/// Every pinched vertex and edge of a complete mesh; vertices below nb are
/// on the boundary (their link is a disc).
PinchReport find_pinches(std::span<const Hex> hexes, int nb);

}  // namespace hexcp
