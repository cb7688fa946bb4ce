// hexcp — model: the Gecode space.
#include "model/hex_space.hpp"

#include <gecode/minimodel.hh>

#include "mesh/error.hpp"
#include "propagators/bipartite.hpp"
#include "propagators/edge_diagonal_disjoint.hpp"
#include "propagators/face_match.hpp"
#include "propagators/distinct_vertices.hpp"
#include "propagators/forbidden_edges.hpp"
#include "propagators/z2_homology.hpp"
#include "symmetry/interior_precedence.hpp"

using namespace Gecode;

namespace hexcp {

std::vector<std::string> RuleSet::names() const {
  std::vector<std::string> r{"edge-diagonal-disjoint", "distinct-vertices", "face-match"};
  if (front_bound) r.push_back("front-bound");
  if (front_lookahead) r.push_back("front-lookahead");
  if (builtin_precedence) r.push_back("fresh-label-precedence");
  if (gecode_precede) r.push_back("gecode-precede");
  if (bipartite) r.push_back("bipartite");
  if (homology) r.push_back("z2-homology");
  if (forbidden_edges) r.push_back("forbidden-edges");
  return r;
}

RuleSet resolve_rules(const Problem& pb, const ModelOptions& opt) {
  RuleSet r;
  const bool balls = pb.boundary().bounds_balls();
  auto on = [&](Switch s) { return s == Switch::On || (s == Switch::Auto && balls); };
  r.bipartite = on(opt.bipartite);
  r.homology = on(opt.homology);
  r.forbidden_edges = !opt.forbidden_edges.empty();
  r.front_bound = opt.front_bound;
  r.front_lookahead = opt.front_lookahead;
  r.builtin_precedence = opt.builtin_precedence;
  r.gecode_precede = opt.gecode_precede;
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

HexSpace::HexSpace(const Problem& pb, const ModelOptions& opt, branch::SolutionSink& sink)
    : pb_(&pb), x_(*this, 8 * pb.slots(), 0, std::max(pb.labels() - 1, 0)) {
  const RuleSet rules = resolve_rules(pb, opt);
  if (!pb.obstructions().empty()) {
    fail();
    return;
  }
  IntVarArgs x(x_);
  if (opt.gecode_distinct)
    for (int k = 0; k < pb.slots(); ++k) distinct(*this, x.slice(8 * k, 1, 8), IPL_VAL);
  else
    prop::distinct_vertices(*this, x, pb);
  prop::edge_diagonal_disjoint(*this, x, pb);
  prop::face_match(*this, x, pb);
  if (rules.bipartite) prop::bipartite(*this, x, pb);
  if (rules.homology) prop::z2_homology(*this, x, pb);
  if (rules.gecode_precede) sym::post_interior_precedence(*this, x, pb);
  prop::forbidden_edges(*this, x, pb, opt.forbidden_edges);

  branch::FrontBrancherOptions bo;
  bo.heuristic = branch::find_front_heuristic(rules.front);
  bo.builtin_precedence = rules.builtin_precedence;
  bo.front_bound = rules.front_bound;
  bo.front_lookahead = rules.front_lookahead;
  bo.vertex_order = branch::find_vertex_order(rules.vertex_order);
  bo.value_order = branch::find_value_order(rules.value_order);
  bo.sink = &sink;
  branch::front_brancher(*this, x, pb, bo);
}

HexSpace::HexSpace(HexSpace& s) : Space(s), pb_(s.pb_) { x_.update(*this, s.x_); }

Space* HexSpace::copy() { return new HexSpace(*this); }

std::vector<Hex> HexSpace::complete_hexes() const {
  std::vector<Hex> out;
  for (int k = 0; k < pb_->slots(); ++k) {
    Hex h;
    for (int i = 0; i < 8; ++i) {
      if (!x_[8 * k + i].assigned()) return out;
      h[i] = x_[8 * k + i].val();
    }
    out.push_back(h);
  }
  return out;
}

}  // namespace hexcp
