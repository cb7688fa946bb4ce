// hexcp — search: MeshClasses, one mesh per class of meshes equal up to a
// boundary automorphism and the renaming of interior vertices.
//
// With the boundary's symmetry broken (propagators/boundary_lex_leader.hpp)
// the search finds at least one mesh of every class, sometimes more (ties
// of the boundary layer). Each mesh found goes through `add`: its class form
// (symmetry/mesh_class.hpp, the smallest over the group of a canonical
// reading from the boundary inwards) decides whether the class is new; a
// new class is kept with its orbit size, the number of distinct meshes
// (up to interior renaming) among its images g(M) — the number of meshes of
// the class that the search without symmetry breaking finds. So the sum of
// the orbit sizes is that search's count of solutions.
//
// Cost per mesh: |G| class forms of H hexahedra (H log H each), and a set
// of the forms seen (memory: one form per class).
#pragma once

#include <cstdint>
#include <set>
#include <vector>

#include "mesh/quad_mesh.hpp"
#include "symmetry/automorphisms.hpp"

namespace hexcp {

class MeshClasses {
 public:
  explicit MeshClasses(const QuadMesh& boundary);
  int group_order() const { return static_cast<int>(group_.size()); }
  /// The orbit size of the class of `hexes` if the class is new, else 0.
  std::uint64_t add(const std::vector<Hex>& hexes);
  std::uint64_t classes() const { return forms_.size(); }
  /// The sum of the orbit sizes of the classes: the meshes of those classes.
  std::uint64_t meshes() const { return meshes_; }
  /// The orbit size of each class, in the order found.
  const std::vector<std::uint64_t>& orbit_sizes() const { return orbits_; }
  /// The orbit size of the class of `hexes` (distinct images up to renaming).
  std::uint64_t orbit_size(const std::vector<Hex>& hexes) const;

 private:
  int nb_;
  std::vector<sym::SurfaceMap> group_;
  std::set<std::vector<int>> forms_;
  std::vector<std::uint64_t> orbits_;
  std::uint64_t meshes_ = 0;
};

}  // namespace hexcp
