// hexcp — mesh core: closed quadrilateral surfaces.
//
// A QuadMesh is a validated boundary: every quad has 4 distinct vertices,
// every edge lies in exactly two quads, the link of every vertex is one
// cycle, every vertex is used, and the surface is orientable. After
// construction its quads are oriented consistently; where the coordinates
// allow it, each component is oriented with its normals pointing away from
// the domain (an outer component outward, a component nested inside another
// one towards the hole it bounds).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "mesh/types.hpp"

namespace hexcp {

class QuadMesh {
 public:
  struct Component {
    std::vector<int> vertices;  ///< 0-based, sorted
    std::vector<int> quads;     ///< 0-based, sorted
    int num_edges = 0;
    int euler = 0;  ///< V - E + F
    int genus = 0;  ///< (2 - euler) / 2
    bool bipartite = false;
    int nesting = 0;  ///< how many other components enclose this one (-1: unknown)
  };

  /// Validates `data` as a closed oriented 2-manifold (its hexahedra, if
  /// any, are ignored). Throws InputError naming the file, line and element.
  static QuadMesh from_data(const MeshData& data);

  int num_vertices() const { return static_cast<int>(points_.size()); }
  int num_quads() const { return static_cast<int>(quads_.size()); }
  int num_edges() const { return static_cast<int>(edges_.size()); }
  const std::vector<Vec3>& points() const { return points_; }
  /// Consistently oriented quads, in input order.
  const std::vector<Quad>& quads() const { return quads_; }
  /// Undirected edges (a < b), sorted.
  const std::vector<std::array<int, 2>>& edges() const { return edges_; }
  const std::vector<Component>& components() const { return components_; }
  /// Component index of each vertex.
  const std::vector<int>& vertex_component() const { return vertex_component_; }
  /// True if every component's vertex graph is bipartite.
  bool bipartite() const;
  /// A 2-colouring (0/1) of every bipartite component; -1 on vertices of
  /// components that are not bipartite.
  const std::vector<int>& colouring() const { return colouring_; }
  /// Quads whose orientation was reversed from the input to make the
  /// surface consistent and outward.
  int reoriented_quads() const { return reoriented_; }
  /// True if coordinates determined the outward orientation of every
  /// component (non-degenerate signed volumes).
  bool outward_known() const { return outward_known_; }
  const std::string& source() const { return source_; }
  /// True when every component is a sphere and none encloses another: the
  /// boundary of a disjoint union of balls.
  bool bounds_balls() const;

  /// The quad mesh as MeshData (points, oriented quads, no hexahedra).
  MeshData to_data() const;

 private:
  /// The components from the component of each quad, with their figures.
  void build_components(const std::vector<int>& qcomp, int ncomp);
  /// Orients each component away from the domain where the coordinates
  /// tell; `flip` marks the quads reversed from the input.
  void orient_outward(std::vector<char>* flip);

  std::string source_;
  std::vector<Vec3> points_;
  std::vector<Quad> quads_;
  std::vector<std::array<int, 2>> edges_;
  std::vector<Component> components_;
  std::vector<int> vertex_component_;
  std::vector<int> colouring_;
  int reoriented_ = 0;
  bool outward_known_ = false;
};

/// "the diagonal (a, c) of quad q is the diagonal of another quad: two
/// hexahedra would meet in two opposite vertices of a face" (1-based), or
/// "" if no two quads have a diagonal pair in common. Such a boundary has no
/// hexahedral mesh: the hexahedra on the two quads would share two vertices
/// that are a face diagonal of each, hence that face, which is one quad of
/// each. (The enumeration's Problem says the same.) O(Q).
std::string repeated_diagonal(const QuadMesh& m);

/// Signed volume enclosed by the quads listed (each split into two
/// triangles along the diagonal from its first vertex).
double signed_volume(const std::vector<Vec3>& points, const std::vector<Quad>& quads,
                     const std::vector<int>& which);

/// Winding number of the closed surface `which` around point p (about ±1
/// inside, 0 outside), by the solid angles of its triangles.
double winding_number(const std::vector<Vec3>& points, const std::vector<Quad>& quads,
                      const std::vector<int>& which, const Vec3& p);

}  // namespace hexcp
