// hexcp — model: the registry of the model's rules.
#include "model/rules.hpp"

#include <gecode/minimodel.hh>

#include <algorithm>
#include <stdexcept>

#include "branchers/front_heuristic.hpp"
#include "branchers/vertex_order.hpp"
#include "mesh/error.hpp"
#include "propagators/bipartite.hpp"
#include "propagators/boundary_lex_leader.hpp"
#include "propagators/distinct_vertices.hpp"
#include "propagators/edge_diagonal_disjoint.hpp"
#include "propagators/face_match.hpp"
#include "propagators/forbidden_edges.hpp"
#include "propagators/front_bound.hpp"
#include "propagators/front_lookahead.hpp"
#include "propagators/front_vertex_bound.hpp"
#include "propagators/interior_precedence.hpp"
#include "propagators/manifold.hpp"
#include "propagators/z2_homology.hpp"
#include "symmetry/boundary_symmetry.hpp"
#include "symmetry/sibling_dominance.hpp"

using namespace Gecode;

namespace hexcp {

namespace {

/// The post function of a rule whose propagator has the frame's signature.
template <class R>
ExecStatus post_rule(const RulePost& p) {
  return R::post(p.home, p.x, p.state, p.hex);
}

void colour_parts(const Problem&, PartialMesh::Parts* p) { p->colours = true; }
void cycle_parts(const Problem&, PartialMesh::Parts* p) { p->cycles = true; }
void precedence_parts(const Problem&, PartialMesh::Parts* p) { p->precedence = true; }
// FrontVertexBound's needs are kept from the root where H is the limit (the
// rule is then read at most nodes); else counted when first read.
void need_parts(const Problem& pb, PartialMesh::Parts* p) { p->needs = pb.slots() == pb.limits().max_hexes; }

ExecStatus post_gecode_distinct(const RulePost& p) {
  distinct(p.home, p.x, IPL_VAL);
  return p.home.failed() ? ES_FAILED : ES_OK;
}
ExecStatus post_gecode_precede(const RulePost& p) {
  prop::post_gecode_precedence(p.home, p.x, p.state);
  return p.home.failed() ? ES_FAILED : ES_OK;
}
ExecStatus post_hex_limit(const RulePost& p) {
  return prop::FrontBound::post(p.home, p.x, p.state, p.hex, p.pb.slots(), false);
}
ExecStatus post_front_bound(const RulePost& p) {
  return prop::FrontBound::post(p.home, p.x, p.state, p.hex, p.pb.slots(), true);
}
ExecStatus post_front_vertex_bound(const RulePost& p) {
  return prop::FrontVertexBound::post(p.home, p.state, p.hex, p.pb.slots());
}

const prop::LabelPairs& pairs_of(const void* data) { return *static_cast<const prop::LabelPairs*>(data); }
RuleData copy_forbidden_edges(const Problem&, const ModelOptions& o) {
  return std::make_shared<const prop::LabelPairs>(o.forbidden_edges);
}
bool forbids_boundary_edge(const Problem& pb, const void* data) {
  return prop::forbids_boundary_edge(pb, pairs_of(data));
}
ExecStatus post_forbidden_edges(const RulePost& p) {
  return prop::ForbiddenEdges::post(p.home, p.x, p.state, p.hex, pairs_of(p.data));
}

RuleData boundary_group(const Problem& pb, const ModelOptions&) {
  return std::make_shared<const sym::BoundarySymmetry>(pb.boundary());
}
ExecStatus post_lex_leader(const RulePost& p) {
  const auto* g = static_cast<const sym::BoundarySymmetry*>(p.data);
  return g->order() > 1 ? prop::BoundaryLexLeader::post(p.home, p.x, p.state, p.hex, g) : ES_OK;
}
RuleData dominance_newest(const Problem& pb, const ModelOptions&) {
  return std::make_shared<const sym::SiblingDominance>(pb.boundary(), true);
}
RuleData dominance_full(const Problem& pb, const ModelOptions&) {
  return std::make_shared<const sym::SiblingDominance>(pb.boundary(), false);
}

bool builtin_precedence(const ModelOptions& o) { return o.precedence == Precedence::Builtin; }
bool propagator_precedence(const ModelOptions& o) { return o.precedence == Precedence::Propagator; }
bool gecode_precedence(const ModelOptions& o) { return o.precedence == Precedence::Gecode; }
bool has_forbidden_edges(const ModelOptions& o) { return !o.forbidden_edges.empty(); }
bool lex_leader_chosen(const ModelOptions& o) {
  return o.symmetry == Symmetry::LexLeader && o.precedence != Precedence::None;
}
// Dominance needs each explored sibling's subtree to hold all the meshes of
// its partial mesh up to renaming: true with the brancher's built-in
// precedence (it offers only canonical labels) and without precedence, not
// with a precedence propagator (it prunes siblings the brancher offered,
// whose subtrees are then not complete; symmetry/sibling_dominance.hpp).
bool dominance_chosen(const ModelOptions& o, bool newest) {
  return o.symmetry == Symmetry::Boundary && o.dominance_through_newest == newest &&
         (o.precedence == Precedence::Builtin || o.precedence == Precedence::None);
}

using K = RuleKind;
using R = RuleDefault;

/// The built-in rules, in the order the model posts them: one entry each.
std::list<RuleDescriptor> builtin_rules() {
  // clang-format off
  return {
    {.name = "edge-diagonal-disjoint", .section = "thesis 4.1.2", .by_default = R::Always,
     .glued = prop::EdgeDiagonalDisjoint::glued, .post = post_rule<prop::EdgeDiagonalDisjoint>},
    {.name = "distinct-vertices", .section = "thesis 4.1.2", .by_default = R::Always,
     .glued = prop::DistinctVertices::glued, .post = post_rule<prop::DistinctVertices>},
    {.name = "gecode-distinct", .flag = "gecode-distinct", .help = "distinct vertices with Gecode's distinct() per "
     "hexahedron instead of the DistinctVertices rule (same pruning; for measurements)", .section = "thesis 4.1.2",
     .by_default = R::Off, .replaces = "distinct-vertices", .post = post_gecode_distinct},
    {.name = "face-match", .section = "thesis 4.1.2", .by_default = R::Always,
     .glued = prop::FaceMatch::glued, .post = post_rule<prop::FaceMatch>},
    {.name = "hex-limit", .section = "thesis 4.1.2", .by_default = R::Always, .post = post_hex_limit},
    {.name = "label-bound", .flag = "label-bound", .help = "labels nb + V instead of nb + min(V, 4 (H - 1)) (to measure "
     "the bound)", .section = "thesis 4.1.4", .kind = K::Problem},  // read by whoever builds the Problem
    {.name = "front-bound", .flag = "front-bound", .help = "only the limit H: do not prune when the hexahedra left cannot "
     "close the front", .section = "thesis 4.1.4", .replaces = "hex-limit", .post = post_front_bound},
    {.name = "front-vertex-bound", .flag = "front-vertex-bound", .help = "do not prune when the hexahedra left cannot "
     "cover the front's vertices (ceil(d/c) each)", .section = "thesis 4.1.4", .parts = need_parts,
     .post = post_front_vertex_bound},
    {.name = "front-lookahead", .flag = "front-lookahead", .help = "do not fail when a front quad has a free vertex "
     "without candidates", .section = "thesis 4.1.2", .post = post_rule<prop::FrontLookahead>},
    {.name = "manifold", .flag = "manifold", .help = "allow pinched vertices and edges (meshes of pseudo-manifolds too)",
     .section = "thesis 4.1.2", .glued = prop::Manifold::glued, .post = post_rule<prop::Manifold>},
    {.name = "bipartite", .flag = "bipartite", .help = "the bipartite rule", .section = "thesis 4.1.2",
     .by_default = R::Balls, .parts = colour_parts, .soundness = prop::Bipartite::soundness,
     .glued = prop::Bipartite::glued, .post = post_rule<prop::Bipartite>},
    {.name = "z2-homology", .flag = "homology", .help = "the Z2-homology rule", .section = "thesis 4.1.2",
     .by_default = R::Balls, .parts = cycle_parts, .soundness = prop::Z2Homology::soundness,
     .post = post_rule<prop::Z2Homology>},
    // in the brancher: it offers the labels used and the next fresh one only
    {.name = "fresh-label-precedence", .section = "thesis 4.1.2", .by_default = R::Chosen, .kind = K::InteriorSymmetry,
     .parts = precedence_parts, .chosen = builtin_precedence},
    {.name = "interior-precedence", .section = "thesis 4.1.2", .by_default = R::Chosen, .kind = K::InteriorSymmetry,
     .parts = precedence_parts, .chosen = propagator_precedence, .post = post_rule<prop::InteriorPrecedence>},
    {.name = "gecode-precede", .section = "thesis 4.1.2", .by_default = R::Chosen, .kind = K::InteriorSymmetry,
     .parts = precedence_parts, .chosen = gecode_precedence, .post = post_gecode_precede},
    {.name = "forbidden-edges", .section = "user constraint", .by_default = R::Data, .boundary_invariant = false,
     .chosen = has_forbidden_edges, .prepare = copy_forbidden_edges, .fails_on_boundary = forbids_boundary_edge,
     .post = post_forbidden_edges},
    {.name = "boundary-lex-leader", .section = "thesis 4.1.2", .by_default = R::Chosen, .kind = K::BoundarySymmetry,
     .chosen = lex_leader_chosen, .prepare = boundary_group, .post = post_lex_leader},
    // in the brancher, which alone sees the explored siblings of its path
    {.name = "sibling-dominance", .section = "thesis 4.1.2", .by_default = R::Chosen, .kind = K::BoundarySymmetry,
     .chosen = [](const ModelOptions& o) { return dominance_chosen(o, true); }, .prepare = dominance_newest},
    {.name = "sibling-dominance-full-test", .section = "thesis 4.1.2", .by_default = R::Chosen,
     .kind = K::BoundarySymmetry, .chosen = [](const ModelOptions& o) { return dominance_chosen(o, false); },
     .prepare = dominance_full},
  };
  // clang-format on
}

std::list<RuleDescriptor>& registry() {
  static std::list<RuleDescriptor> r = builtin_rules();
  return r;
}

bool has_switch(const RuleDescriptor& r) {
  return r.by_default == RuleDefault::On || r.by_default == RuleDefault::Off || r.by_default == RuleDefault::Balls;
}

/// Whether the rule is on for the options (before symmetry is dropped).
bool rule_on(const RuleDescriptor& r, const Problem& pb, const ModelOptions& opt) {
  switch (r.by_default) {
    case RuleDefault::Always: return true;
    case RuleDefault::Data:
    case RuleDefault::Chosen: return r.chosen && r.chosen(opt);
    default: break;
  }
  const Switch s = opt.get(r.name);
  return s == Switch::On || (s == Switch::Auto && on_by_default(r, pb.boundary()));
}

const branch::FrontHeuristic& front_heuristic(const std::string& name) {
  const branch::FrontHeuristic* h = name.empty() ? branch::front_heuristics().front() : branch::find_front_heuristic(name);
  if (h) return *h;
  std::string known;
  for (auto* k : branch::front_heuristics()) known += (known.empty() ? "" : ", ") + k->name();
  throw InputError("unknown front heuristic '" + name + "' (known: " + known + ")");
}

/// Drops the boundary-symmetry rules when a rule that is on is not
/// preserved by the boundary's automorphisms.
void drop_unsound_symmetry(RuleSet* r) {
  const auto breaks = [](const RuleDescriptor* d) { return !d->boundary_invariant; };
  const auto it = std::find_if(r->on.begin(), r->on.end(), breaks);
  if (it == r->on.end() || !r->breaks_symmetry()) return;
  r->symmetry_dropped = "the rule " + (*it)->name + " is not preserved by the boundary's automorphisms";
  std::erase_if(r->on, [](const RuleDescriptor* d) { return d->kind == RuleKind::BoundarySymmetry; });
}

}  // namespace

const std::list<RuleDescriptor>& rule_registry() { return registry(); }

const RuleDescriptor* find_rule(const std::string& name) {
  for (const RuleDescriptor& r : registry())
    if (r.name == name) return &r;
  return nullptr;
}

const RuleDescriptor* find_rule_flag(const std::string& flag) {
  for (const RuleDescriptor& r : registry())
    if (!r.flag.empty() && r.flag == flag) return &r;
  return nullptr;
}

RuleRegistration::RuleRegistration(RuleDescriptor d) : name_(d.name) {
  if (find_rule(d.name)) throw std::invalid_argument("a rule named '" + d.name + "' is registered already");
  registry().push_back(std::move(d));
}

RuleRegistration::~RuleRegistration() {
  registry().remove_if([&](const RuleDescriptor& r) { return r.name == name_; });
}

bool on_by_default(const RuleDescriptor& r, const QuadMesh& boundary) {
  switch (r.by_default) {
    case RuleDefault::Always:
    case RuleDefault::On: return true;
    case RuleDefault::Balls: return boundary.bounds_balls();
    default: return false;
  }
}

RuleVerdict rule_verdict(const RuleDescriptor& r, const QuadMesh& boundary, bool on) {
  RuleVerdict v;
  v.on = on;
  const prop::Soundness s = r.soundness ? r.soundness(boundary) : prop::Soundness{1, "always"};
  v.sound = s.sound;
  const bool by_default = on_by_default(r, boundary);
  if (by_default)
    v.reason = "on by default: " + s.why;
  else if (s.sound == 0)
    v.reason = "off by default, and unsound here: " + s.why;
  else if (s.sound < 0)
    v.reason = "off by default: " + s.why;
  else if (r.by_default == RuleDefault::Balls)
    v.reason = "off by default (the domain is not a union of balls); sound with --" + r.flag + ": " + s.why;
  else
    v.reason = "off by default; sound: " + s.why;
  if (on && !by_default) v.reason = "on by request; " + v.reason;
  return v;
}

void ModelOptions::set(const std::string& rule, Switch s) {
  const RuleDescriptor* r = find_rule(rule);
  if (!r || !has_switch(*r)) throw std::invalid_argument("'" + rule + "' is no switchable rule of the model");
  for (auto& [name, sw] : switches)
    if (name == rule) {
      sw = s;
      return;
    }
  switches.emplace_back(rule, s);
}

Switch ModelOptions::get(const std::string& rule) const {
  for (const auto& [name, sw] : switches)
    if (name == rule) return sw;
  return Switch::Auto;
}

bool RuleSet::has(const std::string& rule) const {
  return std::any_of(on.begin(), on.end(), [&](const RuleDescriptor* d) { return d->name == rule; });
}

bool RuleSet::breaks_symmetry() const {
  return std::any_of(on.begin(), on.end(), [](const RuleDescriptor* d) { return d->kind == RuleKind::BoundarySymmetry; });
}

const char* RuleSet::symmetry_name() const {
  return has("sibling-dominance") || has("sibling-dominance-full-test") ? "boundary"
         : has("boundary-lex-leader")                                  ? "lex-leader"
                                                                       : "none";
}

std::vector<std::string> RuleSet::names() const {
  std::vector<std::string> n;
  for (const RuleDescriptor* d : on) n.push_back(d->name);
  return n;
}

RuleSet resolve_rules(const Problem& pb, const ModelOptions& opt) {
  RuleSet r;
  r.parts.precedence = false;
  for (const RuleDescriptor& d : registry())
    if (rule_on(d, pb, opt)) r.on.push_back(&d);
  drop_unsound_symmetry(&r);
  for (const RuleDescriptor* d : r.on)
    if (d->parts) d->parts(pb, &r.parts);
  r.front = front_heuristic(opt.front).name();
  const branch::VertexOrder* vo = branch::find_vertex_order(opt.vertex_order);
  if (!vo) throw InputError("unknown vertex order '" + opt.vertex_order + "'");
  const branch::ValueOrder* va = branch::find_value_order(opt.value_order);
  if (!va) throw InputError("unknown value order '" + opt.value_order + "'");
  r.vertex_order = vo->name();
  r.value_order = va->name();
  return r;
}

}  // namespace hexcp
