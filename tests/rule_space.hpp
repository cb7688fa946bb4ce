// hexcp tests: one rule of the model alone on a hand-made partial mesh.
//
// RuleSpace holds a partial-mesh state (state/mesh_state.hpp) into
// which a test folds hexahedra, then glues the hexahedron under
// construction to a front quad and posts a single rule on it, as the model
// would (model/hex_space.cpp): the free vertices range over every label of
// the universe (no value precedence), minus what the rule's own `glued`
// function rules out, if it has one.
#pragma once

#include <functional>
#include <set>

#include <gecode/int.hh>

#include "state/mesh_state.hpp"
#include "propagators/bit_ranges.hpp"

namespace hexcp::test {

using GluedFn = std::function<void(const PartialMesh&, const prop::Glued&, prop::GluedRows)>;
using PostFn = std::function<Gecode::ExecStatus(Gecode::Space&, const prop::HexVars&, const prop::MeshStateView&, int)>;

/// A propagator that only subscribes to the free vertices and never prunes:
/// a rule alone may not subscribe to them (it runs once, or reads only the
/// glued quad), and Gecode 6.2 must not prune a variable without
/// subscribers (see prop::prune_row).
class Subscribed : public Gecode::NaryPropagator<Gecode::Int::IntView, Gecode::Int::PC_INT_VAL> {
 public:
  Subscribed(Gecode::Home home, Gecode::ViewArray<Gecode::Int::IntView>& x) : NaryPropagator(home, x) {}
  Subscribed(Gecode::Space& home, Subscribed& p) : NaryPropagator(home, p) {}
  static void post(Gecode::Home home, const Gecode::IntVarArgs& v) {
    Gecode::ViewArray<Gecode::Int::IntView> x(home, v);
    (void)new (home) Subscribed(home, x);
  }
  Gecode::Propagator* copy(Gecode::Space& home) override { return new (home) Subscribed(home, *this); }
  Gecode::ExecStatus propagate(Gecode::Space&, const Gecode::ModEventDelta&) override { return Gecode::ES_FIX; }
};

class RuleSpace : public Gecode::Space {
 public:
  prop::MeshStateHandle state;
  Gecode::IntVarArray x;

  RuleSpace(const Problem& pb, PartialMesh::Parts parts) {
    bool ok = false;
    parts.precedence = false;  // every label of the universe, as the oracle lists them
    state = prop::MeshStateHandle(new (*this) prop::MeshState(*this, pb, parts, &ok));
    if (!ok) fail();
  }
  RuleSpace(RuleSpace& s) : Space(s) {
    state.update(*this, s.state);
    x.update(*this, s.x);
  }
  Gecode::Space* copy() override { return new RuleSpace(*this); }

  const PartialMesh& mesh() const { return state.mesh(); }
  bool fold(const Hex& h) { return state.fold(*this, h); }

  /// Glues the hexahedron under construction to g and posts `post` on it;
  /// false if the space failed.
  bool glue(const prop::Glued& g, const GluedFn& glued, const PostFn& post) {
    const PartialMesh& m = mesh();
    const int w = m.words(), limit = m.label_limit();
    bits::Word forb[4 * bits::words_for(Problem::max_labels)];
    bits::clear(forb, 4 * w);
    if (glued) glued(m, g, forb);
    Gecode::IntVarArgs v(8);
    for (int i = 0; i < 4; ++i) v[i] = Gecode::IntVar(*this, g[i], g[i]);
    for (int j = 0; j < 4; ++j) v[4 + j] = Gecode::IntVar(*this, 0, limit - 1);
    x = Gecode::IntVarArray(*this, v);
    Subscribed::post(*this, Gecode::IntVarArgs(v.slice(4)));
    if (post(*this, v, state, m.num_hexes()) == Gecode::ES_FAILED) fail();
    // After posting, as the model does (see prop::prune_row).
    for (int j = 0; j < 4 && !failed(); ++j)
      if (Gecode::me_failed(prop::prune_row(*this, v[4 + j], forb + static_cast<std::size_t>(j) * w, limit))) fail();
    return status() != Gecode::SS_FAILED;
  }

  /// Fixes position i and propagates; false if the space failed.
  bool fix(int i, int label) {
    Gecode::rel(*this, x[i], Gecode::IRT_EQ, label);
    return status() != Gecode::SS_FAILED;
  }
  std::set<int> dom(int i) const {
    std::set<int> s;
    for (Gecode::IntVarValues it(x[i]); it(); ++it) s.insert(it.val());
    return s;
  }
};

}  // namespace hexcp::test
