// hexcp — propagators: Bipartite.
#include "propagators/bipartite.hpp"

#include <algorithm>

#include "mesh/hex_pattern.hpp"
#include "propagators/bit_ranges.hpp"

using namespace Gecode;

namespace hexcp::prop {

Bipartite::Bipartite(Home home, const HexVars& x, const MeshStateView& s, int hex) : HexRule(home, x, s, hex) {
  // The class of v0..v3 (a front quad) is handled by glued().
  const ColourClasses& cc = s.mesh().colours();
  cls_[0] = cc.class_of(x[0].val());
  off_[0] = cc.colour_of(x[0].val()) ^ cube::colour[0];
  applied_ = 1;
}

void Bipartite::glued(const PartialMesh& m, const Glued& g, GluedRows forb) {
  const ColourClasses& cc = m.colours();
  const int c = cc.class_of(g[0]), o = cc.colour_of(g[0]) ^ cube::colour[0];
  for (int j = 4; j < 8; ++j)
    bits::or_into(forb + static_cast<std::size_t>(j - 4) * m.words(), cc.side(c, o ^ cube::colour[j] ^ 1), m.words());
}

Bipartite::Bipartite(Space& home, Bipartite& p) : HexRule(home, p), applied_(p.applied_) {
  std::copy(p.cls_, p.cls_ + applied_, cls_);
  std::copy(p.off_, p.off_ + applied_, off_);
}

ExecStatus Bipartite::post(Home home, const HexVars& x, const MeshStateView& s, int hex) {
  // With one class (a connected boundary, or classes merged), glued() has
  // done all there is to do: every used label is in v0's class, and fresh
  // labels fit any position.
  if (s.mesh().colours().live_classes() == 1) return ES_OK;
  (void)new (home) Bipartite(home, x, s, hex);
  return ES_OK;
}

Propagator* Bipartite::copy(Space& home) { return new (home) Bipartite(home, *this); }

bool Bipartite::classes(int* cls, int* off, int* k) const {
  const ColourClasses& cc = mesh().colours();
  *k = 0;
  for (int i = 0; i < 8; ++i) {
    if (!x_[i].assigned()) continue;
    const int a = x_[i].val(), c = cc.class_of(a);
    if (c < 0) continue;  // a fresh label
    const int o = cc.colour_of(a) ^ cube::colour[i];
    const int t = static_cast<int>(std::find(cls, cls + *k, c) - cls);
    if (t < *k) {
      if (off[t] != o) return false;
    } else {
      cls[*k] = c;
      off[(*k)++] = o;
    }
  }
  return true;
}

ExecStatus Bipartite::filter(Space& home) {
  // The classes met, in the order their first vertex appears: those from
  // applied_ on are new.
  int cls[8], off[8], k;
  if (!classes(cls, off, &k)) return ES_FAILED;
  if (k == applied_) return ES_FIX;
  const PartialMesh& m = mesh();
  const int w = m.words();
  bits::Word forb[bits::words_for(Problem::max_labels)];
  for (int j = 0; j < 8; ++j) {
    if (x_[j].assigned()) continue;  // checked by classes()
    bits::clear(forb, w);
    for (int t = 0; t < k; ++t)
      if (std::find(cls_, cls_ + applied_, cls[t]) == cls_ + applied_)
        bits::or_into(forb, m.colours().side(cls[t], off[t] ^ cube::colour[j] ^ 1), w);
    BitRanges it(forb, m.label_limit());
    if (me_failed(x_[j].minus_r(home, it, false))) return ES_FAILED;
  }
  std::copy(cls, cls + k, cls_);
  std::copy(off, off + k, off_);
  applied_ = k;
  // Removals may have fixed views: run again (they add no class of their
  // own unless they are of a new class).
  return ES_NOFIX;
}

Soundness Bipartite::soundness(const QuadMesh& m) {
  if (m.bounds_balls()) return {1, "every mesh of a ball has a bipartite vertex graph (Eppstein 1999)"};
  if (!m.bipartite())
    return {0, "the boundary's vertex graph is not bipartite, so no mesh of this domain is, while meshes may "
               "exist (Erickson 2014 only asks the null-homologous cycles of the boundary to be even); "
               "--bipartite would reject every mesh"};
  return {1, "the boundary is bipartite and every cycle of a mesh of a domain in R^3 is Z2-homologous to a "
             "boundary cycle (as in a handlebody), so every cycle is even"};
}

}  // namespace hexcp::prop
