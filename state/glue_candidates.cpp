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

std::array<int, 4> glue_candidates(const PartialMesh& m, int i) {
  const std::array<int, 4> fixed = glued_labels(m, i);
  const PairRelationsView r = m.relations();
  // Used labels and the next fresh one.
  const int limit = std::min(m.label_limit(), m.labels_used() + 1);
  const bits::Word *a[4], *b[4];  // A(v) = D_Q | D_H and B(v) = E | D_H of v0..v3
  for (int t = 0; t < 4; ++t) {
    a[t] = r.not_edge(fixed[t]);
    b[t] = r.not_face_diagonal(fixed[t]);
  }
  // Word by word, without a loop over the pairs: free vertex v(4+k) is
  // joined by an edge to v(k) (A), by face diagonals to v(k+1) and v(k+3)
  // (B), by an interior diagonal to v(k+2) (A and B), indices mod 4
  // (PairRelations::forbidden_into); and it is none of v0..v3.
  std::array<int, 4> out{};
  for (int w = 0; 64 * w < limit; ++w) {
    const int rest = limit - 64 * w;
    const bits::Word mask = rest >= 64 ? ~bits::Word(0) : (bits::Word(1) << rest) - 1;
    bits::Word self = 0;
    for (int t = 0; t < 4; ++t)
      if (fixed[t] / 64 == w) self |= bits::Word(1) << (fixed[t] % 64);
    for (int k = 0; k < 4; ++k) {
      const int k1 = (k + 1) & 3, k2 = (k + 2) & 3, k3 = (k + 3) & 3;
      const bits::Word forb = self | a[k][w] | b[k1][w] | b[k3][w] | a[k2][w] | b[k2][w];
      out[k] += std::popcount(~forb & mask);
    }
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
