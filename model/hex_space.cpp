// hexcp — model: the Gecode space.
#include "model/hex_space.hpp"

#include <gecode/minimodel.hh>

#include <memory>
#include <stdexcept>

#include "mesh/error.hpp"
#include "propagators/bipartite.hpp"
#include "propagators/bit_ranges.hpp"
#include "propagators/distinct_vertices.hpp"
#include "propagators/edge_diagonal_disjoint.hpp"
#include "propagators/face_match.hpp"
#include "propagators/forbidden_edges.hpp"
#include "propagators/front_bound.hpp"
#include "propagators/front_lookahead.hpp"
#include "propagators/front_vertex_bound.hpp"
#include "propagators/manifold.hpp"
#include "propagators/z2_homology.hpp"
#include "propagators/boundary_lex_leader.hpp"
#include "propagators/interior_precedence.hpp"
#include "symmetry/sibling_dominance.hpp"

using namespace Gecode;

namespace hexcp {

namespace {

const char* precedence_name(Precedence p) {
  switch (p) {
    case Precedence::Builtin: return "fresh-label-precedence";
    case Precedence::Propagator: return "interior-precedence";
    case Precedence::Gecode: return "gecode-precede";
    case Precedence::None: break;
  }
  return nullptr;
}

/// The rules posted on every hexahedron, as the options chose them.
class ModelRules : public SharedHandle::Object, public branch::HexRules {
 public:
  ModelRules(const Problem& pb, const RuleSet& r, const ModelOptions& opt)
      : pb_(pb), r_(r), forbidden_(opt.forbidden_edges) {
    if (r_.boundary_symmetry) symmetry_ = std::make_unique<const sym::BoundarySymmetry>(pb.boundary());
    if (r_.sibling_dominance)
      dominance_ = std::make_unique<const sym::SiblingDominance>(pb.boundary(), r_.dominance_through_newest);
  }

  /// For the brancher: null unless the symmetry is broken by dominance.
  const sym::SiblingDominance* dominance() const {
    return dominance_ && dominance_->order() > 1 ? dominance_.get() : nullptr;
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
    if (!r_.gecode_distinct) prop::DistinctVertices::glued(m, g, forb);
    prop::EdgeDiagonalDisjoint::glued(m, g, forb);
    prop::FaceMatch::glued(m, g, forb);
    if (r_.manifold) prop::Manifold::glued(m, g, forb);
    if (r_.bipartite) prop::Bipartite::glued(m, g, forb);
  }


 private:
  void post(Home home, const prop::HexVars& x, const prop::MeshStateHandle& s, int k) const {
    using namespace prop;
    if (r_.gecode_distinct)
      distinct(home, x, IPL_VAL);
    else
      GECODE_ES_FAIL(DistinctVertices::post(home, x, s, k));
    GECODE_ES_FAIL(EdgeDiagonalDisjoint::post(home, x, s, k));
    GECODE_ES_FAIL(FaceMatch::post(home, x, s, k));
    GECODE_ES_FAIL(FrontBound::post(home, x, s, k, pb_.slots(), r_.front_bound));
    if (r_.front_vertex_bound) GECODE_ES_FAIL(FrontVertexBound::post(home, s, k, pb_.slots()));
    if (r_.front_lookahead) GECODE_ES_FAIL(FrontLookahead::post(home, x, s, k));
    if (r_.manifold) GECODE_ES_FAIL(Manifold::post(home, x, s, k));
    if (r_.bipartite) GECODE_ES_FAIL(Bipartite::post(home, x, s, k));
    if (r_.homology) GECODE_ES_FAIL(Z2Homology::post(home, x, s, k));
    if (r_.precedence == Precedence::Propagator) GECODE_ES_FAIL(prop::InteriorPrecedence::post(home, x, s, k));
    if (r_.precedence == Precedence::Gecode) prop::post_gecode_precedence(home, x, s);
    if (r_.forbidden_edges) GECODE_ES_FAIL(ForbiddenEdges::post(home, x, s, k, forbidden_));
    if (symmetry_ && symmetry_->order() > 1)
      GECODE_ES_FAIL(prop::BoundaryLexLeader::post(home, x, s, k, symmetry_.get()));
  }

  const Problem& pb_;
  RuleSet r_;
  const prop::LabelPairs& forbidden_;
  std::unique_ptr<const sym::BoundarySymmetry> symmetry_;  ///< immutable, read by every space
  std::unique_ptr<const sym::SiblingDominance> dominance_;  ///< immutable, read by every space
};

}  // namespace

std::vector<std::string> RuleSet::names() const {
  std::vector<std::string> r{"edge-diagonal-disjoint", "distinct-vertices", "face-match", "hex-limit"};
  if (label_bound) r.push_back("label-bound");
  if (front_bound) r.push_back("front-bound");
  if (front_vertex_bound) r.push_back("front-vertex-bound");
  if (front_lookahead) r.push_back("front-lookahead");
  if (manifold) r.push_back("manifold");
  if (const char* p = precedence_name(precedence)) r.push_back(p);
  if (gecode_distinct) r.push_back("gecode-distinct");
  if (bipartite) r.push_back("bipartite");
  if (homology) r.push_back("z2-homology");
  if (forbidden_edges) r.push_back("forbidden-edges");
  if (boundary_symmetry) r.push_back("boundary-lex-leader");
  if (sibling_dominance) r.push_back(dominance_through_newest ? "sibling-dominance" : "sibling-dominance-full-test");
  return r;
}

const char* RuleSet::symmetry_name() const {
  return sibling_dominance ? "boundary" : boundary_symmetry ? "lex-leader" : "none";
}

RuleSet resolve_rules(const Problem& pb, const ModelOptions& opt) {
  RuleSet r;
  const bool balls = pb.boundary().bounds_balls();
  auto on = [&](Switch s) { return s == Switch::On || (s == Switch::Auto && balls); };
  r.bipartite = on(opt.bipartite);
  r.homology = on(opt.homology);
  r.forbidden_edges = !opt.forbidden_edges.empty();
  r.front_bound = opt.front_bound;
  r.front_vertex_bound = opt.front_vertex_bound;
  r.front_lookahead = opt.front_lookahead;
  r.manifold = opt.manifold;
  r.precedence = opt.precedence;
  r.boundary_symmetry =
      opt.symmetry == Symmetry::LexLeader && !r.forbidden_edges && opt.precedence != Precedence::None;
  // Dominance needs each explored sibling's subtree to hold all the meshes
  // of its partial mesh up to renaming: true with the brancher's built-in
  // precedence (it offers only canonical labels) and without precedence,
  // not with a precedence propagator (it prunes siblings the brancher
  // offered, whose subtrees are then not complete; symmetry/sibling_dominance.hpp).
  r.sibling_dominance = opt.symmetry == Symmetry::Boundary && !r.forbidden_edges &&
                        (opt.precedence == Precedence::Builtin || opt.precedence == Precedence::None);
  r.dominance_through_newest = opt.dominance_through_newest;
  r.gecode_distinct = opt.gecode_distinct;
  r.label_bound = opt.label_bound;
  const branch::FrontHeuristic* h =
      opt.front.empty() ? branch::front_heuristics().front() : branch::find_front_heuristic(opt.front);
  if (!h) {
    std::string known;
    for (auto* k : branch::front_heuristics()) known += (known.empty() ? "" : ", ") + k->name();
    throw InputError("unknown front heuristic '" + opt.front + "' (known: " + known + ")");
  }
  r.front = h->name();
  const branch::VertexOrder* vo = branch::find_vertex_order(opt.vertex_order);
  if (!vo) throw InputError("unknown vertex order '" + opt.vertex_order + "'");
  const branch::ValueOrder* va = branch::find_value_order(opt.value_order);
  if (!va) throw InputError("unknown value order '" + opt.value_order + "'");
  r.vertex_order = vo->name();
  r.value_order = va->name();
  return r;
}

HexSpace::HexSpace(const Problem& pb, const ModelOptions& opt, branch::SolutionSink& sink) : pb_(&pb) {
  const RuleSet rules = resolve_rules(pb, opt);
  PartialMesh::Parts parts;
  parts.colours = rules.bipartite;
  parts.cycles = rules.homology;
  parts.precedence = rules.precedence != Precedence::None;
  // FrontVertexBound's needs, kept from the root where H is the limit (the
  // rule is then read at most nodes); else counted when first read.
  parts.needs = rules.front_vertex_bound && pb.slots() == pb.limits().max_hexes;
  bool ok = false;
  auto* state = new (*this) prop::MeshState(*this, pb, parts, &ok);
  state_ = prop::MeshStateHandle(state);
  prop::RulePostAnchor::post(*this, state_);
  // No mesh: an obstruction on the boundary, no hexahedron allowed, or a
  // rule that already fails on the boundary (not bipartite, an odd 2-cycle).
  if (!ok || !pb.obstructions().empty() || pb.slots() == 0 ||
      (rules.forbidden_edges && prop::forbids_boundary_edge(pb, opt.forbidden_edges))) {
    fail();
    return;
  }
  auto* book = new ModelRules(pb, rules, opt);
  rules_ = SharedHandle(book);
  book_ = book;
  branch::FrontBrancherOptions bo;
  bo.heuristic = branch::find_front_heuristic(rules.front);
  bo.builtin_precedence = rules.precedence == Precedence::Builtin;
  bo.vertex_order = branch::find_vertex_order(rules.vertex_order);
  bo.value_order = branch::find_value_order(rules.value_order);
  bo.sink = &sink;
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
  if (state_.state().add_hex(*this, h)) return true;
  fail();
  return false;
}

}  // namespace hexcp
