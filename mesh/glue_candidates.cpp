// hexcp — mesh core: the free vertices of a hexahedron glued to a front quad.
#include "mesh/glue_candidates.hpp"

#include <algorithm>
#include <bit>

namespace hexcp {

std::array<int, 4> glued_labels(const PartialMesh& m, int i) {
  const std::int16_t* c = m.front()[i].v;
  // Face 0 of the cube is (v0, v3, v2, v1): it presents the wanted cycle.
  return {c[0], c[3], c[2], c[1]};
}

void glued_relation_forbidden(const PartialMesh& m, const std::array<int, 4>& g, int j, bits::Word* out) {
  const PairRelations r = m.relations();
  for (int i = 0; i < 4; ++i) r.forbidden_into(out, cube::kind[i][j], g[i]);
}

namespace {

/// One word per row: the common case, without loops over words.
std::array<int, 4> one_word(const PartialMesh& m, const std::array<int, 4>& fixed, int limit) {
  using PR = PairRelations;
  const PairRelations r = m.relations();
  bits::Word f[4][3], self = 0;
  for (int i = 0; i < 4; ++i) {
    const bits::Word e = *r.row(PR::E, fixed[i]), dq = *r.row(PR::DQ, fixed[i]),
                     dh = *r.row(PR::DH, fixed[i]);
    f[i][0] = dq | dh;      // the pair is an edge
    f[i][1] = e | dh;       // a face diagonal
    f[i][2] = e | dq | dh;  // an interior diagonal
    self |= bits::Word(1) << fixed[i];
  }
  const bits::Word mask = limit >= 64 ? ~bits::Word(0) : (bits::Word(1) << limit) - 1;
  std::array<int, 4> out{};
  for (int j = 4; j < 8; ++j) {
    bits::Word forb = self;
    for (int i = 0; i < 4; ++i) forb |= f[i][static_cast<int>(cube::kind[i][j]) - 1];
    out[j - 4] = std::popcount(~forb & mask);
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

int fewest_glue_candidates(const PartialMesh& m, int i) {
  const auto c = glue_candidates(m, i);
  return *std::min_element(c.begin(), c.end());
}

}  // namespace hexcp
