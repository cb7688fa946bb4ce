// hexcp — branchers: FrontBrancher.
#include "branchers/front_brancher.hpp"

#include <algorithm>
#include <climits>

#include "mesh/pair_relations.hpp"
#include "propagators/face_match.hpp"
#include "symmetry/interior_precedence.hpp"

#include "propagators/space_alloc.hpp"

using namespace Gecode;

namespace hexcp::branch {

namespace {

/// The four kinds of choice the brancher makes.
class FrontChoice : public Choice {
 public:
  enum Kind { Glue = 0, Vertex = 1, Fail = 2, Solution = 3 };
  Kind kind;
  int slot = 0;
  int pos = 0;                  ///< Vertex: the position in the slot
  std::vector<int> values;      ///< Glue: labels of v0..v3; Vertex: the alternatives
  std::vector<Hex> hexes;       ///< Solution: the mesh
  int interior = 0;             ///< Solution: interior vertices

  FrontChoice(const Brancher& b, Kind k, unsigned alts) : Choice(b, alts), kind(k) {}

  void archive(Archive& e) const override {
    Choice::archive(e);
    e << static_cast<int>(kind) << slot << pos << static_cast<int>(values.size());
    for (int v : values) e << v;
    e << interior << static_cast<int>(hexes.size());
    for (const Hex& h : hexes)
      for (int v : h) e << v;
  }
};

class FrontBrancher : public Brancher {
 protected:
  const Problem* pb_;
  FrontBrancherOptions opt_;
  int slots_;
  mutable int done_;         ///< completed slots folded into the state
  mutable Int::IntView* x_;  ///< views of slots done_..slots_-1
  mutable QuadTable front_;
  mutable bits::Word* rel_;  ///< pair relations, if the heuristic reads them
  mutable int* hexes_;       ///< 8 labels per completed slot
  mutable int next_fresh_;
  mutable bool broken_;      ///< a completed slot contradicts the front

  void catch_up() const {
    while (done_ < slots_) {
      Hex h;
      for (int i = 0; i < 8; ++i) {
        if (!x_[i].assigned()) return;
        h[i] = x_[i].val();
      }
      std::copy(h.begin(), h.end(), hexes_ + 8 * done_);
      if (!prop::add_hex_faces(front_, h)) broken_ = true;
      if (rel_) PairRelations(rel_, pb_->labels(), pb_->words()).add_hex(h);
      for (int v : h) next_fresh_ = std::max(next_fresh_, v + 1);
      ++done_;
      x_ += 8;
    }
  }

 public:
  FrontBrancher(Home home, const IntVarArgs& x, const Problem& pb, const FrontBrancherOptions& opt)
      : Brancher(home), pb_(&pb), opt_(opt), slots_(x.size() / 8), done_(0),
        rel_(nullptr), next_fresh_(pb.nb()), broken_(false) {
    if (!opt_.heuristic) opt_.heuristic = front_heuristics().front();
    if (!opt_.vertex_order) opt_.vertex_order = vertex_orders().front();
    if (!opt_.value_order) opt_.value_order = value_orders().front();
    x_ = prop::raw_alloc<Int::IntView>(home, x.size());
    for (int i = 0; i < x.size(); ++i) x_[i] = Int::IntView(x[i]);
    front_ = prop::boundary_quad_table(home, pb, slots_);
    if (opt_.heuristic->needs_relations() || opt_.front_lookahead) {
      rel_ = prop::raw_alloc<bits::Word>(home, PairRelations::size_words(pb));
      PairRelations(rel_, pb.labels(), pb.words()).init(pb);
    }
    hexes_ = prop::raw_alloc<int>(home, 8 * std::max(slots_, 1));
  }

  FrontBrancher(Space& home, FrontBrancher& b)
      : Brancher(home, b), pb_(b.pb_), opt_(b.opt_), slots_(b.slots_), done_(b.done_),
        next_fresh_(b.next_fresh_), broken_(b.broken_) {
    const int n = 8 * (slots_ - done_);
    x_ = prop::raw_alloc<Int::IntView>(home, std::max(n, 1));
    for (int i = 0; i < n; ++i) x_[i].update(home, b.x_[i]);
    front_ = prop::copy_quad_table(home, b.front_, pb_->labels(), slots_ - done_);
    rel_ = nullptr;
    if (b.rel_) {
      const std::size_t words = PairRelations::size_words(*pb_);
      rel_ = prop::raw_alloc<bits::Word>(home, words);
      bits::copy(rel_, b.rel_, static_cast<int>(words));
    }
    hexes_ = prop::raw_alloc<int>(home, 8 * std::max(slots_, 1));
    std::copy(b.hexes_, b.hexes_ + 8 * done_, hexes_);
  }

  Brancher* copy(Space& home) override { return new (home) FrontBrancher(home, *this); }

  // Every leaf of this brancher's tree is a failure (a solution is handed
  // to the sink first), so there is always a choice to make.
  bool status(const Space&) const override {
    catch_up();
    return true;
  }

  const Choice* choice(Space&) override {
    catch_up();
    if (broken_) return new FrontChoice(*this, FrontChoice::Fail, 1);
    if (done_ < slots_ && x_[0].assigned()) return vertex_choice();
    if (front_.num_open() == 0) {
      auto* c = new FrontChoice(*this, FrontChoice::Solution, 1);
      c->hexes.resize(done_);
      for (int k = 0; k < done_; ++k) std::copy(hexes_ + 8 * k, hexes_ + 8 * k + 8, c->hexes[k].begin());
      c->interior = next_fresh_ - pb_->nb();
      return c;
    }
    if (done_ == slots_ || (opt_.front_bound && front_.num_open() > 6 * (slots_ - done_)))
      return new FrontChoice(*this, FrontChoice::Fail, 1);
    const PairRelations rel(rel_, pb_->labels(), pb_->words());
    FrontState s{*pb_, front_, rel_ ? &rel : nullptr, next_fresh_};
    std::vector<int> scores;
    if (opt_.front_lookahead) {
      scores.assign(front_.size(), -1);
      for (int q = 0; q < front_.size(); ++q) {
        if (!front_.is_open(q)) continue;
        scores[q] = fewest_candidates(s, q);
        if (scores[q] == 0) return new FrontChoice(*this, FrontChoice::Fail, 1);
      }
      s.min_candidates = scores.data();
    }
    const int q = opt_.heuristic->select(s);
    auto* c = new FrontChoice(*this, FrontChoice::Glue, 1);
    c->slot = done_;
    const int* w = front_.cycle(q);
    c->values = {w[0], w[3], w[2], w[1]};  // face (v0, v3, v2, v1) = the wanted cycle
    return c;
  }

  const Choice* vertex_choice() const {
    sym::FreshLabels fresh(next_fresh_);
    for (int i = 0; i < 8; ++i)
      if (x_[i].assigned()) fresh.use(x_[i].val());
    const int pos = opt_.vertex_order->select(x_);
    auto* c = new FrontChoice(*this, FrontChoice::Vertex, 1);
    c->slot = done_;
    c->pos = pos;
    for (Int::ViewValues<Int::IntView> v(x_[pos]); v(); ++v)
      if (!opt_.builtin_precedence || v.val() < pb_->nb() || fresh.offer(v.val()))
        c->values.push_back(v.val());
    opt_.value_order->order(c->values);
    if (c->values.empty()) {
      // Cannot happen while every rule treats unused labels alike; fail
      // rather than guess.
      c->kind = FrontChoice::Fail;
      return c;
    }
    // Choice's alternative count is fixed at construction: rebuild.
    auto* d = new FrontChoice(*this, FrontChoice::Vertex, static_cast<unsigned>(c->values.size()));
    d->slot = c->slot;
    d->pos = c->pos;
    d->values = std::move(c->values);
    delete c;
    return d;
  }

  const Choice* choice(const Space&, Archive& e) override {
    int kind, slot, pos, nv, interior, nh;
    e >> kind >> slot >> pos >> nv;
    std::vector<int> values(nv);
    for (int& v : values) e >> v;
    e >> interior >> nh;
    std::vector<Hex> hexes(nh);
    for (Hex& h : hexes)
      for (int& v : h) e >> v;
    unsigned alts = kind == FrontChoice::Vertex ? static_cast<unsigned>(nv) : 1u;
    auto* c = new FrontChoice(*this, static_cast<FrontChoice::Kind>(kind), alts);
    c->slot = slot;
    c->pos = pos;
    c->values = std::move(values);
    c->interior = interior;
    c->hexes = std::move(hexes);
    return c;
  }

  /// Sets vertex pos of slot k. Recomputation replays commits and may then
  /// propagate at other points than the original exploration did, so slot
  /// k may already be complete here: then the label is checked instead.
  ExecStatus assign(Space& home, int k, int pos, int label) {
    if (k < done_) return hexes_[8 * k + pos] == label ? ES_OK : ES_FAILED;
    GECODE_ME_CHECK(x_[8 * (k - done_) + pos].eq(home, label));
    return ES_OK;
  }

  ExecStatus commit(Space& home, const Choice& ch, unsigned int a) override {
    const auto& c = static_cast<const FrontChoice&>(ch);
    switch (c.kind) {
      case FrontChoice::Glue:
        for (int i = 0; i < 4; ++i) GECODE_ES_CHECK(assign(home, c.slot, i, c.values[i]));
        return ES_OK;
      case FrontChoice::Vertex:
        return assign(home, c.slot, c.pos, c.values[a]);
      case FrontChoice::Solution:
        opt_.sink->found(c.hexes, c.interior);
        return ES_FAILED;
      case FrontChoice::Fail:
        break;
    }
    return ES_FAILED;
  }

  void print(const Space&, const Choice& ch, unsigned int a, std::ostream& o) const override {
    const auto& c = static_cast<const FrontChoice&>(ch);
    switch (c.kind) {
      case FrontChoice::Glue:
        o << "hex " << c.slot << " on quad (" << c.values[0] << " " << c.values[3] << " "
          << c.values[2] << " " << c.values[1] << ")";
        break;
      case FrontChoice::Vertex:
        o << "hex " << c.slot << " v" << c.pos << " = " << c.values[a];
        break;
      case FrontChoice::Solution:
        o << "solution with " << c.hexes.size() << " hexahedra";
        break;
      case FrontChoice::Fail:
        o << "fail";
        break;
    }
  }

  std::size_t dispose(Space& home) override {
    (void)Brancher::dispose(home);
    return sizeof(*this);
  }
};

}  // namespace

void front_brancher(Home home, const IntVarArgs& x, const Problem& pb,
                    const FrontBrancherOptions& opt) {
  if (home.failed()) return;
  (void)new (home) FrontBrancher(home, x, pb, opt);
}

}  // namespace hexcp::branch

