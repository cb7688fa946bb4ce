// hexcp — propagators: FaceMatch.
#include "propagators/face_match.hpp"

#include <algorithm>

#include "mesh/hex_pattern.hpp"
#include "propagators/bit_ranges.hpp"

using namespace Gecode;

namespace hexcp::prop {

namespace {

/// The directed diagonals (bit 4 * face + d) from a glued vertex to a free one.
constexpr unsigned glued_diagonals() {
  unsigned m = 0;
  for (int f = 0; f < 6; ++f)
    for (int d = 0; d < 4; ++d)
      if (cube::faces[f][d] < 4 && cube::faces[f][(d + 2) & 3] >= 4) m |= 1u << (4 * f + d);
  return m;
}

struct GluedDiagonal {
  int v;       ///< the free end
  int s;       ///< the glued side
  bool after;  ///< s follows u in the face cycle (else it precedes it)
};

/// The directed diagonals of the side faces from glued vertex u.
std::array<GluedDiagonal, 2> glued_diagonals_at(int u) {
  std::array<GluedDiagonal, 2> out{};
  int n = 0;
  for (const auto& fc : cube::faces)
    for (int d = 0; d < 4; ++d) {
      const int s1 = fc[(d + 1) & 3], v = fc[(d + 2) & 3], s3 = fc[(d + 3) & 3];
      if (fc[d] != u || v < 4) continue;
      out[n++] = s1 < 4 ? GluedDiagonal{v, s1, true} : GluedDiagonal{v, s3, false};
    }
  return out;
}

}  // namespace

FaceMatch::FaceMatch(Home home, const HexVars& x, const MeshStateView& s, int hex)
    : HexRule(home, x, s, hex, Int::PC_INT_DOM), done_(glued_diagonals()) {}

void FaceMatch::glued(const PartialMesh& m, const Glued& g, GluedRows forb) {
  const int w = m.words();
  for (int u = 0; u < 4; ++u) {
    // Partners of g[u] through closed quads: D_Q minus O.
    bits::Word closed[bits::words_for(Problem::max_labels)];
    bits::clear(closed, w);
    m.relations().quad_diagonals_into(closed, g[u]);
    bits::and_not_into(closed, m.front().open_partners(g[u]), w);
    // The two side faces at u: diagonal (u, v) with glued side s and free
    // side t, so v loses the partners through open quads whose side at s
    // is not g[s].
    for (const auto& [v, s, s_next] : glued_diagonals_at(u)) {
      bits::Word* row = forb + static_cast<std::size_t>(v - 4) * w;
      bits::or_into(row, closed, w);
      m.front().for_each_around(g[u], [&](int r, int i) {
        const std::int16_t* q = m.front()[r].v;
        if (q[s_next ? (i + 1) & 3 : (i + 3) & 3] != g[s]) bits::set(row, q[(i + 2) & 3]);
      });
    }
  }
}

FaceMatch::FaceMatch(Space& home, FaceMatch& p)
    : HexRule(home, p), done_(p.done_), resolved_(p.resolved_), new_sides_(p.new_sides_), checked_(p.checked_) {
  std::copy(p.size_, p.size_ + 8, size_);
}

ExecStatus FaceMatch::post(Home home, const HexVars& x, const MeshStateView& s, int hex) {
  (void)new (home) FaceMatch(home, x, s, hex);
  return ES_OK;
}

Propagator* FaceMatch::copy(Space& home) { return new (home) FaceMatch(home, *this); }

PropCost FaceMatch::cost(const Space&, const ModEventDelta&) const {
  // After the rules that read fixed vertices only: FaceMatch wakes on every
  // domain change, so it runs once their removals are done.
  return PropCost::cubic(PropCost::LO, 8);
}

ExecStatus FaceMatch::fixed_diagonal(Space& home, int f, int d, bool* changed) {
  const auto& fc = cube::faces[f];
  const int u = fc[d], s1 = fc[d + 1], w = fc[d + 2], s3 = fc[(d + 3) & 3];
  const PartialMesh& m = mesh();
  const int a = x_[u].val(), c = x_[w].val();
  if (bits::test(m.front().open_partners(a), c)) {
    // The face is open quad q: its sides are q's, in q's wanted order.
    int rot;
    const FrontQuad& q = m.front()[m.front().find(a, c, &rot)];
    if (!note_event(x_[s1].eq(home, q.v[(rot + 1) & 3]), changed)) return ES_FAILED;
    if (!note_event(x_[s3].eq(home, q.v[(rot + 3) & 3]), changed)) return ES_FAILED;
    resolved_ |= 1u << f;
    return ES_OK;
  }
  const PairRelationsView rel = m.relations();
  if (rel.has(PairRelations::DQ, a, c)) return ES_FAILED;  // a closed quad
  // A new face: its other diagonal is no quad diagonal.
  for (int side = 0; side < 2; ++side) {
    const int b = side ? s3 : s1, t = side ? s1 : s3, bit = 1 << (2 * f + side);
    if (!x_[b].assigned() || (new_sides_ & bit)) continue;
    bits::Word dq[bits::words_for(Problem::max_labels)];
    bits::clear(dq, m.words());
    rel.quad_diagonals_into(dq, x_[b].val());
    if (x_[t].assigned()) {
      if (bits::test(dq, x_[t].val())) return ES_FAILED;
    } else {
      BitRanges it(dq, m.label_limit());
      if (!note_event(x_[t].minus_r(home, it, false), changed)) return ES_FAILED;
    }
    new_sides_ |= bit;
  }
  if ((new_sides_ >> (2 * f) & 3u) == 3u) resolved_ |= 1u << f;
  return ES_OK;
}

ExecStatus FaceMatch::half_diagonal(Space& home, int bit, int u, int s1, int w, int s3, bool* changed) {
  const PartialMesh& m = mesh();
  const int a = x_[u].val(), wd = m.words();
  if (!(done_ >> bit & 1u)) {
    // Partners through closed quads: D_Q(a) minus O(a).
    done_ |= 1u << bit;
    bits::Word closed[bits::words_for(Problem::max_labels)];
    bits::clear(closed, wd);
    m.relations().quad_diagonals_into(closed, a);
    bits::and_not_into(closed, m.front().open_partners(a), wd);
    BitRanges it(closed, m.label_limit());
    if (!note_event(x_[w].minus_r(home, it, false), changed)) return ES_FAILED;
  }
  // Partners through open quads, while the sides can still be the quad's.
  bool ok = true;
  m.front().for_each_around(a, [&](int r, int i) {
    const std::int16_t* q = m.front()[r].v;
    const int c = q[(i + 2) & 3];
    if (!ok || !x_[w].in(c)) return;
    if (x_[s1].in(static_cast<int>(q[(i + 1) & 3])) && x_[s3].in(static_cast<int>(q[(i + 3) & 3]))) return;
    ok = note_event(x_[w].nq(home, c), changed);
  });
  return ok ? ES_OK : ES_FAILED;
}

ExecStatus FaceMatch::filter(Space& home) {
  // Views whose domain changed since the last run: only the directed
  // diagonals that read one of them can remove anything new.
  unsigned moved = 0;
  for (int i = 0; i < 8; ++i) {
    const auto n = static_cast<std::uint16_t>(x_[i].size());
    if (n != size_[i]) moved |= 1u << i;
    size_[i] = n;  // what this run starts from: its own removals count as moves next time
  }
  bool changed = false;
  for (int f = 0; f < 6; ++f) {
    if (resolved_ >> f & 1u) continue;
    const auto& fc = cube::faces[f];
    // A fixed diagonal decides the face.
    for (int d = 0; d < 2 && !(resolved_ >> f & 1u); ++d)
      if (x_[fc[d]].assigned() && x_[fc[d + 2]].assigned() && fixed_diagonal(home, f, d, &changed) == ES_FAILED)
        return ES_FAILED;
    if (resolved_ >> f & 1u) continue;
    // The directed diagonal (u, w) of the face cycle (u, s1, w, s3).
    const unsigned face_moved = (moved >> fc[0] | moved >> fc[1] | moved >> fc[2] | moved >> fc[3]) & 1u;
    for (int d = 0; d < 4; ++d) {
      const int u = fc[d], s1 = fc[(d + 1) & 3], w = fc[(d + 2) & 3], s3 = fc[(d + 3) & 3];
      const unsigned bit = 1u << (4 * f + d);
      if (!x_[u].assigned() || x_[w].assigned() || ((checked_ & bit) && !face_moved)) continue;
      if (half_diagonal(home, 4 * f + d, u, s1, w, s3, &changed) == ES_FAILED) return ES_FAILED;
      checked_ |= bit;
    }
  }
  return changed ? ES_NOFIX : ES_FIX;
}

}  // namespace hexcp::prop
