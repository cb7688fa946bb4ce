// hexcp — mesh core: the free vertices of a hexahedron glued to a front quad.
#include "state/glue_candidates.hpp"

#include <algorithm>
#include <bit>

namespace hexcp {

std::array<int, 4> glued_labels(const PartialMesh& m, int i) {
  const std::int16_t* c = m.front()[i].v;
  // Face 0 of the cube is (v0, v3, v2, v1): it presents the wanted cycle.
  return {c[0], c[3], c[2], c[1]};
}

void glued_relation_forbidden(const PartialMesh& m, const std::array<int, 4>& g, int j, bits::Word* out) {
  const PairRelationsView r = m.relations();
  for (int i = 0; i < 4; ++i) r.forbidden_into(out, cube::kind[i][j], g[i]);
}

namespace {

/// One word per row: the common case, without loops over words. Free
/// vertex v(4+k) is joined by an edge to v(k), by face diagonals to v(k+1)
/// and v(k+3), by an interior diagonal to v(k+2) (indices mod 4).
std::array<int, 4> one_word(const PartialMesh& m, const std::array<int, 4>& fixed, int limit) {
  const PairRelationsView r = m.relations();
  bits::Word a[4], b[4], self = 0;
  for (int i = 0; i < 4; ++i) {
    a[i] = *r.not_edge(fixed[i]);
    b[i] = *r.not_face_diagonal(fixed[i]);
    self |= bits::Word(1) << fixed[i];
  }
  const bits::Word mask = limit >= 64 ? ~bits::Word(0) : (bits::Word(1) << limit) - 1;
  std::array<int, 4> out{};
  for (int k = 0; k < 4; ++k) {
    const int k1 = (k + 1) & 3, k2 = (k + 2) & 3, k3 = (k + 3) & 3;
    const bits::Word forb = self | a[k] | b[k1] | b[k3] | a[k2] | b[k2];
    out[k] = std::popcount(~forb & mask);
  }
  return out;
}

}  // namespace

std::array<int, 4> glue_candidates(const PartialMesh& m, int i) {
  const std::array<int, 4> fixed = glued_labels(m, i);
  // Used labels and the next fresh one.
  const int limit = std::min(m.label_limit(), m.labels_used() + 1), w = m.words();
  if (w == 1) return one_word(m, fixed, limit);
  bits::Word forb[bits::words_for(Problem::max_labels)];
  std::array<int, 4> out{};
  for (int j = 4; j < 8; ++j) {
    bits::clear(forb, w);
    glued_relation_forbidden(m, fixed, j, forb);
    for (int t = 0; t < 4; ++t) bits::set(forb, fixed[t]);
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

GlueScore glue_score(const PartialMesh& m, int i) {
  const auto c = glue_candidates(m, i);
  GlueScore s;
  s.fewest = *std::min_element(c.begin(), c.end());
  s.product = std::int64_t{c[0]} * c[1] * c[2] * c[3];
  return s;
}

}  // namespace hexcp
