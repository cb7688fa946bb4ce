// hexcp — branchers: FrontBrancher.
#include "branchers/front_brancher.hpp"

#include "branchers/fold_hex.hpp"
#include "propagators/interior_precedence.hpp"
#include "state/glue_candidates.hpp"

using namespace Gecode;


namespace hexcp::branch {

namespace {

/// The kinds of choice the brancher makes (the numbers are archived in
/// subproblem paths and journals: kept as they are).
class FrontChoice : public Choice {
 public:
  enum Kind { Glue = 0, Vertex = 1, Broken = 3, Dominated = 4 };
  Kind kind;
  int hex = 0;              ///< the hexahedron glued or branched on
  int pos = 0;              ///< Vertex: the position in the hexahedron
  /// Glue: labels of v0..v3, then the 8 labels of hexahedron hex - 1 (if
  /// hex > 0); Vertex: the alternatives.
  std::vector<int> values;
  Hex corners{};            ///< Vertex: the hexahedron's labels at the choice (-1: free)

  FrontChoice(const Brancher& b, Kind k, unsigned alts) : Choice(b, alts), kind(k) {}

  void archive(Archive& e) const override {
    Choice::archive(e);
    e << static_cast<int>(kind) << hex << pos << static_cast<int>(values.size());
    for (int v : values) e << v;
    if (kind == Vertex)
      for (int v : corners) e << v;
  }
};

class FrontBrancher : public Brancher {
 protected:
  prop::MeshStateHandle state_;
  FrontBrancherOptions opt_;
  Int::IntView x_[8];
  int hex_ = -1;  ///< the hexahedron under construction (-1: none yet)
  sym::SiblingPath explored_;  ///< with opt_.dominance: the explored siblings of the path

  const PartialMesh& mesh() const { return state_.mesh(); }
  const prop::MeshState& mesh_state() const { return state_.state(); }
  bool complete() const {
    for (const auto& v : x_)
      if (!v.assigned()) return false;
    return true;
  }
  Hex labels() const {
    Hex h;
    for (int i = 0; i < 8; ++i) h[i] = x_[i].val();
    return h;
  }

 public:
  FrontBrancher(Home home, const prop::MeshStateHandle& s, const FrontBrancherOptions& opt)
      : Brancher(home), state_(s), opt_(opt) {
    if (!opt_.heuristic) opt_.heuristic = front_heuristics().front();
    if (!opt_.vertex_order) opt_.vertex_order = vertex_orders().front();
    if (!opt_.value_order) opt_.value_order = value_orders().front();
    if (opt_.dominance) home.notice(*this, AP_DISPOSE);
  }

  FrontBrancher(Space& home, FrontBrancher& b)
      : Brancher(home, b), opt_(b.opt_), hex_(b.hex_), explored_(b.explored_) {
    // (a clone keeps the AP_DISPOSE notice of the original by itself)
    state_.update(home, b.state_);
    if (hex_ >= 0)
      for (int i = 0; i < 8; ++i) x_[i].update(home, b.x_[i]);
  }

  Brancher* copy(Space& home) override { return new (home) FrontBrancher(home, *this); }

  /// Whether the hexahedron under construction (if any) is complete and
  /// folded: then the state is the whole partial mesh.
  bool folded() const { return hex_ < 0 || mesh().num_hexes() > hex_; }

  // A choice is left unless the partial mesh is a mesh: no hexahedron under
  // construction, or a complete one its fold propagator has folded
  // (branchers/fold_hex.hpp), and an empty front. A mesh whose hexahedra
  // hold the image of an explored sibling is dominated: its one choice fails.
  bool status(const Space&) const override {
    if (!folded()) return true;
    return mesh().front().size() > 0 || dominated();
  }

  // Describes the next choice from the domains and the state; changes
  // nothing (the state is folded: status() and the fold propagator see to it).
  const Choice* choice(Space& home) override {
    if (!folded()) return complete() ? new FrontChoice(*this, FrontChoice::Broken, 1) : vertex_choice();
    if (dominated()) return new FrontChoice(*this, FrontChoice::Dominated, 1);
    return glue_choice(home);
  }

  const Choice* glue_choice(Space& home) const {
    FrontState s{mesh()};
    if (opt_.heuristic->needs_scores()) s.scores = mesh_state().front_scores(home);
    const int q = opt_.heuristic->select(s);
    auto* c = new FrontChoice(*this, FrontChoice::Glue, 1);
    c->hex = mesh().num_hexes();
    const auto glued = glued_labels(mesh(), q);
    c->values.assign(glued.begin(), glued.end());
    if (c->hex > 0) {
      const Hex prev = mesh().hex(c->hex - 1);
      c->values.insert(c->values.end(), prev.begin(), prev.end());
    }
    return c;
  }

  const Choice* vertex_choice() const {
    prop::FreshLabels fresh(mesh().labels_used());
    for (const auto& v : x_)
      if (v.assigned()) fresh.use(v.val());
    const int pos = opt_.vertex_order->select(x_);
    std::vector<int> values;
    for (Int::ViewValues<Int::IntView> v(x_[pos]); v(); ++v)
      if (!opt_.builtin_precedence || v.val() < mesh().nb() || fresh.offer(v.val())) values.push_back(v.val());
    opt_.value_order->order(values);
    if (values.empty()) return new FrontChoice(*this, FrontChoice::Broken, 1);  // fresh labels fit alike
    auto* c = new FrontChoice(*this, FrontChoice::Vertex, static_cast<unsigned>(values.size()));
    c->hex = hex_;
    c->pos = pos;
    for (int i = 0; i < 8; ++i) c->corners[i] = x_[i].assigned() ? x_[i].val() : -1;
    c->values = std::move(values);
    return c;
  }

  const Choice* choice(const Space&, Archive& e) override {
    int kind, hex, pos, nv;
    e >> kind >> hex >> pos >> nv;
    std::vector<int> values(nv);
    for (int& v : values) e >> v;
    Hex corners{};
    if (kind == FrontChoice::Vertex)
      for (int& v : corners) e >> v;
    const unsigned alts = kind == FrontChoice::Vertex ? static_cast<unsigned>(nv) : 1u;
    auto* c = new FrontChoice(*this, static_cast<FrontChoice::Kind>(kind), alts);
    c->hex = hex;
    c->pos = pos;
    c->values = std::move(values);
    c->corners = corners;
    return c;
  }

  /// Glues hexahedron c.hex to the quad c.values[0..3], first folding in
  /// hexahedron c.hex - 1 if this space has not (a replayed path), and posts
  /// the new hexahedron's rules and its fold.
  ExecStatus glue(Space& home, const FrontChoice& c) {
    if (c.hex > 0) {
      Hex prev;
      std::copy(c.values.begin() + 4, c.values.begin() + 12, prev.begin());
      if (!state_.ensure_folded(home, c.hex - 1, prev)) return ES_FAILED;
    }
    if (mesh().num_hexes() != c.hex || c.hex >= opt_.slots) return ES_FAILED;
    const prop::HexVars x = opt_.rules->start(home, state_, c.hex, {c.values[0], c.values[1], c.values[2], c.values[3]});
    if (home.failed()) return ES_FAILED;
    GECODE_ES_CHECK(FoldHex::post(state_.post_home(home), x, state_, c.hex));
    for (int i = 0; i < 8; ++i) x_[i] = Int::IntView(x[i]);
    hex_ = c.hex;
    return ES_OK;
  }

  ExecStatus commit(Space& home, const Choice& ch, unsigned int a) override {
    const auto& c = static_cast<const FrontChoice&>(ch);
    switch (c.kind) {
      case FrontChoice::Glue:
        return glue(home, c);
      case FrontChoice::Vertex:
        if (c.hex != hex_) return ES_FAILED;
        if (opt_.dominance && a > 0) explore(c, a);
        return me_failed(x_[c.pos].eq(home, c.values[a])) ? ES_FAILED : ES_OK;
      case FrontChoice::Broken:
      case FrontChoice::Dominated:
        break;
    }
    return ES_FAILED;
  }

  /// Whether the complete hexahedra hold the image of an explored sibling.
  bool dominated() const {
    if (!opt_.dominance || !explored_) return false;
    thread_local std::vector<Hex> hexes;
    hexes.resize(mesh().num_hexes());
    for (int k = 0; k < mesh().num_hexes(); ++k) hexes[k] = mesh().hex(k);
    return opt_.dominance->dominated(hexes, explored_.get());
  }

  /// Alternatives 0..a-1 of c are explored siblings of the path from now on.
  void explore(const FrontChoice& c, unsigned a) {
    auto s = std::make_shared<sym::ExploredSiblings>();
    s->parent = std::move(explored_);
    s->hex = c.hex;
    s->pos = c.pos;
    s->corners = c.corners;
    s->values.assign(c.values.begin(), c.values.begin() + a);
    explored_ = std::move(s);
  }

  void print(const Space&, const Choice& ch, unsigned int a, std::ostream& o) const override {
    const auto& c = static_cast<const FrontChoice&>(ch);
    switch (c.kind) {
      case FrontChoice::Glue:
        o << "hex " << c.hex << " on (" << c.values[0] << " " << c.values[3] << " " << c.values[2] << " "
          << c.values[1] << ")";
        break;
      case FrontChoice::Vertex:
        o << "hex " << c.hex << " v" << c.pos << " = " << c.values[a];
        break;
      case FrontChoice::Broken:
        o << "broken";
        break;
      case FrontChoice::Dominated:
        o << "dominated by an explored sibling";
        break;
    }
  }

  std::size_t dispose(Space& home) override {
    if (opt_.dominance) {
      home.ignore(*this, AP_DISPOSE);
      explored_.~shared_ptr();
    }
    (void)Brancher::dispose(home);
    return sizeof(*this);
  }
};

}  // namespace

void front_brancher(Home home, const prop::MeshStateHandle& s, const FrontBrancherOptions& opt) {
  if (home.failed()) return;
  (void)new (home) FrontBrancher(home, s, opt);
}

}  // namespace hexcp::branch
