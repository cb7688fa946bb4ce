// hexcp — model: the Gecode space.
#include "model/hex_space.hpp"

#include <gecode/minimodel.hh>

#include <memory>
#include <stdexcept>

#include "propagators/bit_ranges.hpp"
#include "symmetry/sibling_dominance.hpp"

using namespace Gecode;

namespace hexcp {

namespace {

/// The rules posted on every hexahedron, as the options chose them, with
/// their data (owned here, immutable, read by every space).
class ModelRules : public SharedHandle::Object, public branch::HexRules {
 public:
  ModelRules(const Problem& pb, const RuleSet& r, const ModelOptions& opt) : pb_(pb) {
    for (const RuleDescriptor* d : r.on) {
      data_.push_back(d->prepare ? d->prepare(pb, opt) : nullptr);
      if (d->name == "sibling-dominance" || d->name == "sibling-dominance-full-test")
        dominance_ = static_cast<const sym::SiblingDominance*>(data_.back().get());
      if (d->fails_on_boundary && d->fails_on_boundary(pb, data_.back().get())) fails_on_boundary_ = true;
      if (replaced(*d, r)) continue;
      if (d->glued) glued_.push_back(d->glued);
      if (d->post) posts_.push_back({d->post, data_.back().get()});
    }
  }

  /// True if a rule already fails on the boundary.
  bool fails_on_boundary() const { return fails_on_boundary_; }
  /// For the brancher: null unless the symmetry is broken by dominance.
  const sym::SiblingDominance* dominance() const {
    return dominance_ && dominance_->order() > 1 ? dominance_ : nullptr;
  }

  prop::HexVars start(Space& home, const prop::MeshStateHandle& s, int k, const prop::Glued& g) const override {
    const PartialMesh& m = s.mesh();
    const int w = m.words(), limit = m.label_limit();
    bits::Word forb[4 * bits::words_for(Problem::max_labels)];
    bits::clear(forb, 4 * w);
    glued(m, g, forb);
    prop::HexVars x(8);
    for (int i = 0; i < 4; ++i) x[i] = IntVar(home, g[i], g[i]);
    for (int j = 0; j < 4; ++j) x[4 + j] = IntVar(home, 0, limit - 1);
    post(s.state().post_home(home), x, s, k);  // before pruning: see prop::prune_row
    for (int j = 0; j < 4 && !home.failed(); ++j)
      if (me_failed(prop::prune_row(home, x[4 + j], forb + static_cast<std::size_t>(j) * w, limit))) home.fail();
    return x;
  }

  /// The free vertices' initial domains: what the rules rule out from v0..v3 alone.
  void glued(const PartialMesh& m, const prop::Glued& g, prop::GluedRows forb) const override {
    for (auto* f : glued_) f(m, g, forb);
  }

 private:
  /// Whether another rule that is on enforces this one.
  static bool replaced(const RuleDescriptor& d, const RuleSet& r) {
    for (const RuleDescriptor* o : r.on)
      if (o->replaces == d.name) return true;
    return false;
  }

  void post(Home home, const prop::HexVars& x, const prop::MeshStateHandle& s, int k) const {
    for (const Posted& p : posts_)
      if (p.post(RulePost{home, x, s, k, pb_, p.data}) == ES_FAILED) {
        home.fail();
        return;
      }
  }

  struct Posted {
    ExecStatus (*post)(const RulePost&);
    const void* data;
  };
  const Problem& pb_;
  std::vector<RuleData> data_;  ///< each rule's, in the order of RuleSet::on
  std::vector<void (*)(const PartialMesh&, const prop::Glued&, prop::GluedRows)> glued_;
  std::vector<Posted> posts_;
  const sym::SiblingDominance* dominance_ = nullptr;
  bool fails_on_boundary_ = false;
};

}  // namespace

HexSpace::HexSpace(const Problem& pb, const ModelOptions& opt) : pb_(&pb) {
  const RuleSet rules = resolve_rules(pb, opt);
  bool ok = false;
  auto* state = new (*this) prop::MeshState(*this, pb, rules.parts, &ok);
  state_ = prop::MeshStateHandle(state);
  prop::RulePostAnchor::post(*this, state_);
  auto* book = new ModelRules(pb, rules, opt);
  rules_ = SharedHandle(book);
  // No mesh: an obstruction on the boundary, no hexahedron allowed, or a
  // rule that already fails on the boundary (not bipartite, an odd 2-cycle,
  // a forbidden boundary edge).
  if (!ok || !pb.obstructions().empty() || pb.slots() == 0 || book->fails_on_boundary()) {
    fail();
    return;
  }
  book_ = book;
  branch::FrontBrancherOptions bo;
  bo.heuristic = branch::find_front_heuristic(rules.front);
  bo.builtin_precedence = rules.has("fresh-label-precedence");
  bo.vertex_order = branch::find_vertex_order(rules.vertex_order);
  bo.value_order = branch::find_value_order(rules.value_order);
  bo.rules = book;
  bo.slots = pb.slots();
  bo.dominance = book->dominance();
  branch::front_brancher(*this, state_, bo);
}

HexSpace::HexSpace(HexSpace& s) : Space(s), pb_(s.pb_), rules_(s.rules_), book_(s.book_) {
  state_.update(*this, s.state_);
}

Space* HexSpace::copy() { return new HexSpace(*this); }

IntVarArgs HexSpace::glue(const prop::Glued& g) {
  const Front& f = mesh().front();
  int rot = -1;
  const int r = f.find(g[0], g[2], &rot);
  if (r < 0 || f[r].v[(rot + 1) & 3] != g[3] || f[r].v[(rot + 3) & 3] != g[1])
    throw std::logic_error("glue: (v0, v3, v2, v1) is no open quad's wanted cycle");
  if (failed() || !book_) return IntVarArgs();
  return book_->start(*this, state_, mesh().num_hexes(), g);
}

bool HexSpace::fold(const Hex& h) {
  if (state_.ensure_folded(*this, mesh().num_hexes(), h)) return true;
  fail();
  return false;
}

}  // namespace hexcp
