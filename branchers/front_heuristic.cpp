// hexcp — branchers: the front heuristics.
#include "branchers/front_heuristic.hpp"

#include <algorithm>
#include <climits>

namespace hexcp::branch {

std::array<int, 4> glue_candidates(const FrontState& s, int q) {
  const int n = s.problem.labels(), w = s.problem.words();
  const int* c = s.front.cycle(q);
  // Face 0 of the cube is (v0, v3, v2, v1): the glued vertices.
  const int fixed[4] = {c[0], c[3], c[2], c[1]};
  std::array<int, 4> out{};
  const int limit = std::min(n, s.next_fresh + 1);
  if (w == 1) {
    // One word per row: the common case, without loops over words.
    using PR = PairRelations;
    const PairRelations& r = *s.relations;
    bits::Word f[4][3], self = 0;
    for (int i = 0; i < 4; ++i) {
      const bits::Word e = *r.row(PR::E, fixed[i]), dq = *r.row(PR::DQ, fixed[i]),
                       dh = *r.row(PR::DH, fixed[i]);
      f[i][0] = dq | dh;       // the pair is an edge
      f[i][1] = e | dh;        // a face diagonal
      f[i][2] = e | dq | dh;   // an interior diagonal
      self |= bits::Word(1) << fixed[i];
    }
    const bits::Word mask = limit >= 64 ? ~bits::Word(0) : (bits::Word(1) << limit) - 1;
    for (int j = 4; j < 8; ++j) {
      bits::Word forb = self;
      for (int i = 0; i < 4; ++i) forb |= f[i][static_cast<int>(cube::kind[i][j]) - 1];
      out[j - 4] = std::popcount(~forb & mask);
    }
    return out;
  }
  bits::Word forb[bits::words_for(Problem::max_labels)];
  for (int j = 4; j < 8; ++j) {
    bits::clear(forb, w);
    for (int i = 0; i < 4; ++i) {
      s.relations->forbidden_into(forb, cube::kind[i][j], fixed[i]);
      bits::set(forb, fixed[i]);
    }
    // Candidates: labels below next_fresh, and next_fresh itself if any.
    int count = 0;
    for (int k = 0; 64 * k < limit; ++k) {
      const int rest = limit - 64 * k;
      const bits::Word mask = rest >= 64 ? ~bits::Word(0) : (bits::Word(1) << rest) - 1;
      count += std::popcount(~forb[k] & mask);
    }
    out[j - 4] = count;
  }
  return out;
}

int fewest_candidates(const FrontState& s, int q) {
  if (s.min_candidates) return s.min_candidates[q];
  const auto c = glue_candidates(s, q);
  return *std::min_element(c.begin(), c.end());
}

namespace {

class First : public FrontHeuristic {
 public:
  std::string name() const override { return "first"; }
  std::string description() const override {
    return "the oldest open quad (boundary quads in file order, then faces in creation order)";
  }
  int select(const FrontState& s) const override {
    for (int q = 0; q < s.front.size(); ++q)
      if (s.front.is_open(q)) return q;
    return -1;
  }
};

class Last : public FrontHeuristic {
 public:
  std::string name() const override { return "last"; }
  std::string description() const override { return "the newest open quad"; }
  int select(const FrontState& s) const override {
    for (int q = s.front.size() - 1; q >= 0; --q)
      if (s.front.is_open(q)) return q;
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
  bool needs_relations() const override { return true; }
  int select(const FrontState& s) const override {
    int best = -1, best_score = INT_MAX;
    for (int q = 0; q < s.front.size(); ++q) {
      if (!s.front.is_open(q)) continue;
      const int score = fewest_candidates(s, q);
      if (score < best_score) {
        best = q;
        best_score = score;
        if (score == 0) break;
      }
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
  bool needs_relations() const override { return true; }
  int select(const FrontState& s) const override {
    int best = -1, best_score = INT_MAX;
    for (int q = s.front.size() - 1; q >= 0; --q) {
      if (!s.front.is_open(q)) continue;
      const int score = fewest_candidates(s, q);
      if (score < best_score) {
        best = q;
        best_score = score;
      }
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
  static const std::vector<const FrontHeuristic*> all{&fewest, &first, &last, &fewest_newest};
  return all;
}

const FrontHeuristic* find_front_heuristic(const std::string& name) {
  for (auto* h : front_heuristics())
    if (h->name() == name) return h;
  return nullptr;
}

}  // namespace hexcp::branch
