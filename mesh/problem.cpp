// hexcp — mesh core: the enumeration problem.
#include "mesh/problem.hpp"

#include <algorithm>

#include "mesh/error.hpp"

namespace hexcp {

Problem::Problem(QuadMesh boundary, Limits limits)
    : boundary_(std::move(boundary)), limits_(limits) {
  const std::string src = where(boundary_.source(), 0);
  if (limits_.max_hexes < 0 || limits_.max_interior_vertices < 0)
    throw InputError(src + "the limits must not be negative");
  nb_ = boundary_.num_vertices();
  if (static_cast<long>(nb_) + limits_.max_interior_vertices > max_labels)
    throw InputError(src + "the boundary's " + std::to_string(nb_) + " vertices plus " +
                     std::to_string(limits_.max_interior_vertices) +
                     " interior vertices exceed the model's " + std::to_string(max_labels) +
                     " vertex labels");
  n_ = nb_ + limits_.max_interior_vertices;
  w_ = bits::words_for(n_);

  const long pairs = static_cast<long>(n_) * (n_ - 1) / 2;
  const long free_pairs = pairs - boundary_.num_quads() - boundary_.num_edges();
  pair_bound_ = free_pairs < 0 ? 0 : static_cast<int>(std::min<long>(free_pairs / 10, max_slots));
  if (limits_.max_hexes > max_slots && pair_bound_ >= max_slots)
    throw InputError(src + "at most " + std::to_string(max_slots) +
                     " hexahedra are supported by the model");
  slots_ = std::min(limits_.max_hexes, pair_bound_);

  bedge_.assign(static_cast<size_t>(n_) * w_, 0);
  bdiag_.assign(static_cast<size_t>(n_) * w_, 0);
  for (auto& e : boundary_.edges()) bits::set_pair(bedge_.data(), w_, e[0], e[1]);
  const auto& quads = boundary_.quads();
  for (size_t q = 0; q < quads.size(); ++q) {
    for (int d = 0; d < 2; ++d) {
      int a = quads[q][d], c = quads[q][d + 2];
      auto name = [&](int v) { return std::to_string(v + 1); };
      if (bits::test(bedge_.data() + a * w_, c))
        obstructions_.push_back("the diagonal (" + name(a) + ", " + name(c) + ") of quad " +
                                std::to_string(q + 1) +
                                " is also a boundary edge: no hexahedron can hold that quad");
      if (bits::test(bdiag_.data() + a * w_, c))
        obstructions_.push_back("the diagonal (" + name(a) + ", " + name(c) + ") of quad " +
                                std::to_string(q + 1) +
                                " is the diagonal of another quad: two hexahedra would meet in "
                                "two opposite vertices of a face");
      bits::set_pair(bdiag_.data(), w_, a, c);
    }
  }
  // Every set of h hexahedra is bounded by an even number of quads
  // (6h = 2 * interior + boundary); on a sphere this is also sufficient.
  if (boundary_.num_quads() % 2 == 1) {
    bool sphere = boundary_.components().size() == 1 && boundary_.components()[0].genus == 0;
    obstructions_.push_back("the boundary has an odd number of quads (" +
                            std::to_string(boundary_.num_quads()) +
                            "): every set of hexahedra is bounded by an even number" +
                            (sphere ? " (Thurston 1993, Mitchell 1996)" : ""));
  }
}

}  // namespace hexcp
