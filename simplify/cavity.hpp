// hexcp — simplify: cavities of a hexahedral mesh (thesis 4.2.1) and what
// the search of one needs: its surface as a sphere and the context the rest
// of the mesh puts on it (4.2.2, Figure 29).
//
// A cavity is a set of hexahedra. It is grown from a seed by random
// hexahedra sharing a face with those taken (Algorithm 3); the seed is one
// random hexahedron (the thesis's), or every hexahedron around a vertex or
// along an edge (whose stars the random growth rarely takes whole). A
// cavity is kept when its free faces (those no other hexahedron of it has)
// form one quad sphere: in a mesh of the ball, a sphere bounds a ball (the
// PL Schoenflies theorem in dimension 3), so that the cavity is a ball and
// any mesh of the sphere may take its place, provided it relates no pair of
// surface vertices the hexahedra outside relate: the context.
//
// Cost: MeshIndex is linear in the mesh; a cavity's surface and context
// are linear in the cavity and the hexahedra around its surface vertices.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "mesh/problem.hpp"
#include "mesh/quad_mesh.hpp"
#include "mesh/types.hpp"

namespace hexcp {

/// The hexahedra on each face and around each vertex of a mesh.
struct MeshIndex {
  MeshIndex(const std::vector<Hex>& hexes, int num_vertices);
  std::unordered_map<std::uint64_t, std::vector<int>> face_hexes;  ///< by quad_key
  std::vector<std::vector<int>> vertex_hexes;
};

/// Where a cavity starts.
enum class CavitySeed { Hexahedron, Vertex, Edge };
const char* seed_name(CavitySeed s);

/// Algorithm 3: `start` (distinct hexahedra) grown by random hexahedra that
/// share a face with one taken, up to n in all (fewer if none is left; start
/// as it is if it has n or more): each with a chance proportional to the
/// faces it shares, or, `compact`, one of those that share the most (a
/// rounder cavity: more interior vertices, a smaller surface).
std::vector<int> grow_cavity(const std::vector<Hex>& hexes, const MeshIndex& index,
                             std::vector<int> start, int n, std::mt19937_64& rng, bool compact = false);
/// The hexahedra around vertex v, and those along the edge (u, v) (empty if
/// it is no edge), in increasing order.
std::vector<int> vertex_star(const MeshIndex& index, int v);
std::vector<int> edge_star(const std::vector<Hex>& hexes, const MeshIndex& index, int u, int v);

/// A cavity's free faces relabelled: local label i is vertex global[i].
struct CavitySurface {
  std::vector<Quad> quads;
  std::vector<int> global;
  int interior = 0;  ///< vertices of the cavity off its surface
};
CavitySurface cavity_surface(const std::vector<Hex>& hexes, const std::vector<int>& cavity);

/// The surface as a QuadMesh if it is one sphere (a closed oriented
/// 2-manifold, one component, Euler characteristic 2), oriented as the
/// cavity's hexahedra orient it (away from the cavity): no coordinates are
/// given, which QuadMesh would orient it by, and a tangled mesh's could
/// turn it inside out (the remeshing would then fit mirrored).
std::optional<QuadMesh> surface_sphere(const CavitySurface& s);

/// The context: every pair of surface vertices (local labels) that a
/// hexahedron outside the cavity relates, with its kind (0 an edge, 1 a
/// face diagonal, 2 an interior diagonal), for Problem's context
/// constructor.
Problem::OutsidePairs cavity_context(const std::vector<Hex>& hexes, const MeshIndex& index,
                                     const std::vector<int>& cavity, const CavitySurface& s);

/// The mesh with `cavity` replaced by `inside` (labels: below
/// s.global.size() the surface's, the others new ones), renumbered
/// compactly: labels below nb kept, the others in order of first use.
std::vector<Hex> replace_cavity(const std::vector<Hex>& hexes, const std::vector<int>& cavity,
                                const CavitySurface& s, const std::vector<Hex>& inside, int nb,
                                int* num_vertices, std::vector<int>* old_label = nullptr);

}  // namespace hexcp
