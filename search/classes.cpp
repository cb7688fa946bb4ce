// hexcp — search: MeshClasses.
#include "search/classes.hpp"

#include <numeric>
#include <stdexcept>

#include "symmetry/mesh_class.hpp"

namespace hexcp {

MeshClasses::MeshClasses(const QuadMesh& boundary) : nb_(boundary.num_vertices()) {
  try {
    group_ = sym::automorphisms(boundary);
  } catch (const std::length_error&) {
    // Over a million elements: BoundaryLexLeader breaks nothing either, so
    // every mesh is its own class.
    sym::SurfaceMap id;
    id.image.resize(nb_);
    std::iota(id.image.begin(), id.image.end(), 0);
    group_ = {id};
  }
}

std::uint64_t MeshClasses::orbit_size(const std::vector<Hex>& hexes) const {
  const std::vector<sym::SurfaceMap> identity{group_.front()};
  std::set<std::vector<int>> images;
  for (const sym::SurfaceMap& g : group_) {
    std::vector<Hex> image = hexes;
    for (Hex& h : image)
      for (int& v : h)
        if (v < nb_) v = g.image[v];
    images.insert(sym::mesh_class_form(image, nb_, identity));
  }
  return images.size();
}

std::uint64_t MeshClasses::add(const std::vector<Hex>& hexes) {
  if (!forms_.insert(sym::mesh_class_form(hexes, nb_, group_)).second) return 0;
  const std::uint64_t n = orbit_size(hexes);
  orbits_.push_back(n);
  meshes_ += n;
  return n;
}

}  // namespace hexcp
