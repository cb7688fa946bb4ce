// hexcp — branchers: the front heuristics.
#include "branchers/front_heuristic.hpp"

#include <climits>
#include <cstdint>

namespace hexcp::branch {

namespace {

class First : public FrontHeuristic {
 public:
  std::string name() const override { return "first"; }
  std::string description() const override {
    return "the oldest open quad (boundary quads in file order, then faces in creation order)";
  }
  int select(const FrontState& s) const override {
    for (int r = 0; r < s.mesh.front().records(); ++r)
      if (s.mesh.front().is_open(r)) return r;
    return -1;
  }
};

class Last : public FrontHeuristic {
 public:
  std::string name() const override { return "last"; }
  std::string description() const override { return "the newest open quad"; }
  int select(const FrontState& s) const override {
    for (int r = s.mesh.front().records() - 1; r >= 0; --r)
      if (s.mesh.front().is_open(r)) return r;
    return -1;
  }
};

class Fewest : public FrontHeuristic {
 public:
  std::string name() const override { return "fewest"; }
  std::string description() const override {
    return "the open quad whose most constrained free vertex has the fewest candidates "
           "(ties: the oldest)";
  }
  bool needs_scores() const override { return true; }
  int select(const FrontState& s) const override {
    int best = -1, best_score = INT_MAX;
    for (int q = 0; q < s.mesh.front().records(); ++q)
      if (s.mesh.front().is_open(q) && s.scores[q].fewest < best_score) {
        best = q;
        best_score = s.scores[q].fewest;
        if (best_score == 0) break;
      }
    return best;
  }
};

/// The worked example of docs/extending.md: as "fewest", but among the
/// quads with the fewest candidates the newest one, so that the front
/// advances from where it last moved.
class FewestNewest : public FrontHeuristic {
 public:
  std::string name() const override { return "fewest-newest"; }
  std::string description() const override {
    return "the open quad whose most constrained free vertex has the fewest candidates "
           "(ties: the newest)";
  }
  bool needs_scores() const override { return true; }
  int select(const FrontState& s) const override {
    int best = -1, best_score = INT_MAX;
    for (int q = s.mesh.front().records() - 1; q >= 0; --q)
      if (s.mesh.front().is_open(q) && s.scores[q].fewest < best_score) {
        best = q;
        best_score = s.scores[q].fewest;
      }
    return best;
  }
};

/// Fail-first by the size of the hexahedron's own subtree: the product of
/// the four free vertices' candidate counts estimates how many ways there
/// are to complete a hexahedron glued to the quad.
class FewestProduct : public FrontHeuristic {
 public:
  std::string name() const override { return "product"; }
  std::string description() const override {
    return "the open quad whose free vertices' candidate counts have the smallest product "
           "(ties: the oldest)";
  }
  bool needs_scores() const override { return true; }
  int select(const FrontState& s) const override {
    int best = -1;
    std::int64_t best_score = INT64_MAX;
    for (int q = 0; q < s.mesh.front().records(); ++q)
      if (s.mesh.front().is_open(q) && s.scores[q].product < best_score) {
        best = q;
        best_score = s.scores[q].product;
        if (best_score == 0) break;
      }
    return best;
  }
};

}  // namespace

const std::vector<const FrontHeuristic*>& front_heuristics() {
  static const First first;
  static const Last last;
  static const Fewest fewest;
  static const FewestNewest fewest_newest;
  static const FewestProduct product;
  static const std::vector<const FrontHeuristic*> all{&product, &fewest, &first, &last, &fewest_newest};
  return all;
}

const FrontHeuristic* find_front_heuristic(const std::string& name) {
  for (auto* h : front_heuristics())
    if (h->name() == name) return h;
  return nullptr;
}

}  // namespace hexcp::branch
