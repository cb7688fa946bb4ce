// hexcp — mesh core: the enumeration problem.
#include "mesh/problem.hpp"

#include <algorithm>
#include <stdexcept>

#include "mesh/error.hpp"

namespace hexcp {

namespace {

/// The pair bound (Problem::pair_bound) for n labels.
int pair_bound_for(const QuadMesh& b, long n) {
  const long pairs = n * (n - 1) / 2;
  const long free_pairs = pairs - b.num_quads() - b.num_edges();
  return free_pairs < 0 ? 0 : static_cast<int>(std::min<long>(free_pairs / 10, Problem::max_slots));
}

}  // namespace

const char* Problem::label_bound_proof() {
  return "every hexahedron after the first is glued to a quad of the front and brings at most "
         "its 4 other vertices; the first brings at most 4 too, and the last one none (all its "
         "faces close front quads, so its vertices are on the front): a mesh of h hexahedra has "
         "at most 4(h - 1) interior vertices";
}

Problem::Problem(QuadMesh boundary, Limits limits, bool tight_labels)
    : boundary_(std::move(boundary)), limits_(limits) {
  set_universe(tight_labels);
  set_boundary_rows();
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

Problem::Problem(QuadMesh boundary, Limits limits, const OutsidePairs& outside)
    : Problem(std::move(boundary), limits) {
  relate_outside(outside);
}

void Problem::set_universe(bool tight_labels) {
  const std::string src = where(boundary_.source(), 0);
  if (limits_.max_hexes < 0 || limits_.max_interior_vertices < 0)
    throw InputError(src + "the limits must not be negative");
  nb_ = boundary_.num_vertices();
  long interior = limits_.max_interior_vertices;
  if (tight_labels)
    interior = std::min<long>(interior, 4L * std::max(std::min(limits_.max_hexes, max_slots) - 1, 0));
  if (nb_ + interior > max_labels)
    throw InputError(src + "the boundary's " + std::to_string(nb_) + " vertices plus " +
                     std::to_string(interior) + " interior vertices exceed the model's " +
                     std::to_string(max_labels) + " vertex labels");
  n_ = nb_ + static_cast<int>(interior);
  pair_bound_ = pair_bound_for(boundary_, n_);
  if (limits_.max_hexes > max_slots && pair_bound_ >= max_slots)
    throw InputError(src + "at most " + std::to_string(max_slots) +
                     " hexahedra are supported by the model");
  slots_ = std::min(limits_.max_hexes, pair_bound_);
  // Each bound only shrinks the other: iterate to their common fixpoint.
  while (tight_labels) {
    const int bound = std::min(n_ - nb_, 4 * std::max(slots_ - 1, 0));
    if (nb_ + bound == n_) break;
    n_ = nb_ + bound;
    pair_bound_ = pair_bound_for(boundary_, n_);
    slots_ = std::min(slots_, pair_bound_);
  }
  w_ = bits::words_for(n_);
}

void Problem::relate_outside(const OutsidePairs& pairs) {
  // Before any outside pair is set: the boundary's own relations.
  const std::vector<bits::Word> edge = bedge_, diag = bdiag_;
  auto own = [&](const std::vector<bits::Word>& rows, int u, int w) {
    return bits::test(rows.data() + static_cast<std::size_t>(u) * w_, w);
  };
  for (const auto& [u, w, kind] : pairs) {
    if (u < 0 || w < 0 || u >= nb_ || w >= nb_ || u == w || kind < 0 || kind > 2)
      throw std::invalid_argument("relate_outside: not a pair of boundary labels and a kind 0..2");
    const bool is_edge = own(edge, u, w), is_diagonal = own(diag, u, w);
    if ((is_edge && kind != 0) || (is_diagonal && kind != 1))
      throw std::invalid_argument("relate_outside: the pair (" + std::to_string(u + 1) + ", " +
                                  std::to_string(w + 1) + ") is another kind on the boundary");
    if (is_edge || is_diagonal) continue;  // the boundary's own: shared across it
    bits::set_pair(bedge_.data(), w_, u, w);
    bits::set_pair(bdiag_.data(), w_, u, w);
  }
}

void Problem::set_boundary_rows() {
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
}

}  // namespace hexcp
