// hexcp tests: each rule of the model alone, against the brute-force oracle
// (tests/oracle.hpp), on partial meshes and partial assignments of the
// hexahedron under construction.
//
// Scenarios: a prefix of a mesh the search found (in construction order, so
// a partial mesh the model builds), a front quad to glue the next
// hexahedron to (the mesh's next one, or any open quad), and some of the free
// vertices fixed (to the next hexahedron's labels, or at random). For each
// rule, posted alone (tests/rule_space.hpp):
//  - sound: every label it removes from a position (from the whole label
//    universe, its own glued-vertex pruning included) is a label no valid
//    completion of the partial mesh uses there, by the oracle's definition
//    of a mesh; if it fails, there is no valid completion. Bipartite and
//    Z2Homology are sound for balls only, so for them "valid" also asks the
//    completed mesh to have a bipartite vertex graph, or even 2-cycles;
//  - it makes the pruning its header claims, on the domains it leaves.
#include <doctest/doctest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <string>
#include <tuple>

#include "state/glue_candidates.hpp"
#include "mesh/hex_pattern.hpp"
#include "mesh/topology.hpp"
#include "oracle.hpp"
#include "propagators/bipartite.hpp"
#include "propagators/distinct_vertices.hpp"
#include "propagators/edge_diagonal_disjoint.hpp"
#include "propagators/face_match.hpp"
#include "propagators/front_bound.hpp"
#include "propagators/front_lookahead.hpp"
#include "propagators/front_vertex_bound.hpp"
#include "propagators/manifold.hpp"
#include "propagators/z2_homology.hpp"
#include "model/rules.hpp"
#include "model_util.hpp"
#include "lattice_polycube.hpp"
#include "polycube.hpp"
#include "rule_space.hpp"
#include "search_util.hpp"

using namespace hexcp;
using namespace hexcp::test;

namespace {

struct Scenario {
  std::vector<Hex> placed;
  prop::Glued g;
  std::vector<std::pair<int, int>> fixes;  ///< (position 4..7, label)
};

/// What the completions use at each position: over all of them, over the
/// bipartite ones, over those with even 2-cycles, over the unpinched ones.
struct Support {
  std::array<std::set<int>, 8> any, bipartite, even, unpinched;
};

enum class Invariant { None, Bipartite, Even, Unpinched };

Support support_of(const oracle::Oracle& o, const Scenario& sc) {
  oracle::PartialHex slot = oracle::free_hex;
  for (int i = 0; i < 4; ++i) slot[i] = sc.g[i];
  for (auto [i, v] : sc.fixes) slot[i] = v;
  Support s;
  o.for_each_slot_completion(sc.placed, slot, [&](const oracle::Mesh& m, const Hex& t) {
    const bool bip = oracle::vertex_graph_bipartite(m), even = oracle::every_2cycle_even(m);
    const bool manifold = !oracle::pinches(m, o.nb()).pinched();
    for (int j = 0; j < 8; ++j) {
      s.any[j].insert(t[j]);
      if (bip) s.bipartite[j].insert(t[j]);
      if (even) s.even[j].insert(t[j]);
      if (manifold) s.unpinched[j].insert(t[j]);
    }
    return true;
  });
  return s;
}

/// Replays `placed` on the boundary of pb (every label of the universe, no
/// precedence) and picks one of the open front quads at random (one draw of
/// rng): *g gets its glued labels. False if the front is closed.
bool glue_at_random_open_quad(const Problem& pb, const std::vector<Hex>& placed, std::mt19937& rng, prop::Glued* g) {
  PartialMesh m;
  HeapArena a;
  PartialMesh::Parts parts;
  parts.precedence = false;
  REQUIRE(m.init(a, pb, parts));
  for (const Hex& h : placed) REQUIRE(m.add_hex(a, h));
  std::vector<int> open;
  for (int r = 0; r < m.front().records(); ++r)
    if (m.front().is_open(r)) open.push_back(r);
  if (open.empty()) return false;
  *g = glued_labels(m, open[rng() % open.size()]);
  return true;
}

/// Scenarios from the meshes of one instance (seeded, so the same each run).
std::vector<Scenario> scenarios(const Problem& pb, unsigned seed, int count) {
  const Found f = search(pb);
  REQUIRE(!f.meshes.empty());
  std::mt19937 rng(seed);
  std::vector<Scenario> out;
  while (static_cast<int>(out.size()) < count) {
    const auto& mesh = f.meshes[rng() % f.meshes.size()];
    Scenario sc;
    const int k = static_cast<int>(rng() % mesh.size());
    sc.placed.assign(mesh.begin(), mesh.begin() + k);
    const Hex& next = mesh[k];
    const bool along = rng() % 2 == 0;  // the mesh's next hexahedron, or any front quad
    if (along) {
      sc.g = {next[0], next[1], next[2], next[3]};
    } else {
      REQUIRE(glue_at_random_open_quad(pb, sc.placed, rng, &sc.g));  // a prefix has open quads
    }
    for (int i = 4; i < 8; ++i)
      if (rng() % 3 == 0) sc.fixes.push_back({i, along && rng() % 2 ? next[i] : static_cast<int>(rng() % pb.labels())});
    out.push_back(sc);
  }
  return out;
}

/// Scenarios from random walks of the model: hexahedra glued to random
/// front quads with random labels among what the model's rules leave, so
/// partial meshes that the model accepts but that may not complete.
std::vector<Scenario> walk_scenarios(const Problem& pb, unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::vector<Scenario> out;
  for (int attempt = 0; static_cast<int>(out.size()) < count && attempt < 20 * count; ++attempt) {
    ModelOptions walk;
    walk.set("manifold", false);  // pinched partial meshes too: more dead ends for the look-ahead
    walk.set("front-vertex-bound", false);  // fronts it rejects too: dead ends for it
    HexSpace space(pb, walk);
    Scenario sc;
    const int steps = 1 + static_cast<int>(rng() % std::max(1, pb.slots() - 1));
    for (int step = 0; step < steps && space.status() != Gecode::SS_FAILED; ++step) {
      const PartialMesh& m = space.mesh();
      std::vector<int> open;
      for (int r = 0; r < m.front().records(); ++r)
        if (m.front().is_open(r)) open.push_back(r);
      if (open.empty() || m.num_hexes() + 1 >= pb.slots()) break;
      const auto g = glued_labels(m, open[rng() % open.size()]);
      const Gecode::IntVarArgs x = space.glue(g);
      Hex h{g[0], g[1], g[2], g[3], 0, 0, 0, 0};
      for (int i = 4; i < 8 && space.status() != Gecode::SS_FAILED; ++i) {
        std::vector<int> dom;
        for (Gecode::IntVarValues it(x[i]); it(); ++it) dom.push_back(it.val());
        h[i] = dom[rng() % dom.size()];
        Gecode::rel(space, x[i], Gecode::IRT_EQ, h[i]);
      }
      if (space.status() == Gecode::SS_FAILED || !space.fold(h)) break;
      sc.placed.push_back(h);
    }
    if (sc.placed.empty()) continue;
    // The state after the walk (replayed: the walk's space may have failed).
    if (!glue_at_random_open_quad(pb, sc.placed, rng, &sc.g)) continue;
    out.push_back(sc);
  }
  return out;
}

struct Rule {
  std::string name;
  GluedFn glued;
  PostFn post;
  Invariant invariant;
  PartialMesh::Parts parts;
  /// CHECKs the pruning the rule's header claims, on a space that did not fail.
  std::function<void(const RuleSpace&, const Problem&)> claims;
};

/// What a rule did over the scenarios: labels removed, failures.
struct Effect {
  long removed = 0, failed = 0;
};

/// Runs `rule` on a scenario and checks it against the completions' support.
void check_rule(const Rule& rule, const Problem& pb, const Scenario& sc, const Support& sup, Effect& e) {
  RuleSpace s(pb, rule.parts);
  for (const Hex& h : sc.placed) REQUIRE(s.fold(h));
  bool alive = s.glue(sc.g, rule.glued, rule.post);
  for (auto [i, v] : sc.fixes) alive = alive && s.fix(i, v);
  const auto& support = rule.invariant == Invariant::None        ? sup.any
                        : rule.invariant == Invariant::Bipartite  ? sup.bipartite
                        : rule.invariant == Invariant::Unpinched ? sup.unpinched
                                                                  : sup.even;
  if (!alive) {
    // Failing is sound only if nothing completes.
    for (const auto& js : support) CHECK(js.empty());
    ++e.failed;
    return;
  }
  for (int j = 4; j < 8; ++j) {
    const std::set<int> d = s.dom(j);
    const bool set_by_test = std::any_of(sc.fixes.begin(), sc.fixes.end(), [j](auto f) { return f.first == j; });
    if (!set_by_test) e.removed += pb.labels() - static_cast<long>(d.size());
    for (int v = 0; v < pb.labels(); ++v) {
      if (d.count(v) || !support[j].count(v)) continue;
      CAPTURE(j);
      CAPTURE(v);
      FAIL_CHECK("removed a label a valid completion uses");
    }
  }
  rule.claims(s, pb);
}

// ---- what each rule's header claims ----------------------------------------

std::vector<int> fixed_positions(const RuleSpace& s) {
  std::vector<int> f;
  for (int i = 0; i < 8; ++i)
    if (s.x[i].assigned()) f.push_back(i);
  return f;
}

void edd_claims(const RuleSpace& s, const Problem& pb) {
  const PairRelationsView rel = s.mesh().relations();
  for (int i : fixed_positions(s))
    for (int j = 0; j < 8; ++j) {
      if (j == i || s.x[j].assigned()) continue;
      bits::Word forb[bits::words_for(Problem::max_labels)];
      bits::clear(forb, pb.words());
      rel.forbidden_into(forb, cube::kind[i][j], s.x[i].val());
      for (int v : s.dom(j)) CHECK_FALSE(bits::test(forb, v));
    }
}

void distinct_claims(const RuleSpace& s, const Problem&) {
  for (int i : fixed_positions(s))
    for (int j = 0; j < 8; ++j)
      if (j != i) CHECK(s.dom(j).count(s.x[i].val()) == 0);
}

void face_match_claims(const RuleSpace& s, const Problem& pb) {
  const PartialMesh& m = s.mesh();
  for (const auto& fc : cube::faces)
    for (int d = 0; d < 4; ++d) {
      const int u = fc[d], s1 = fc[(d + 1) & 3], w = fc[(d + 2) & 3], s3 = fc[(d + 3) & 3];
      if (!s.x[u].assigned()) continue;
      const int a = s.x[u].val();
      bits::Word closed[bits::words_for(Problem::max_labels)];
      bits::clear(closed, pb.words());
      m.relations().quad_diagonals_into(closed, a);
      bits::and_not_into(closed, m.front().open_partners(a), pb.words());
      for (int c : s.dom(w)) {
        CHECK_FALSE(bits::test(closed, c));  // no partner through a closed quad
        int rot;
        const int q = m.front().find(a, c, &rot);
        if (q < 0) continue;
        // Through an open quad: its sides can still be the face's.
        CHECK(s.dom(s1).count(m.front()[q].v[(rot + 1) & 3]) == 1);
        CHECK(s.dom(s3).count(m.front()[q].v[(rot + 3) & 3]) == 1);
      }
    }
}

void bipartite_claims(const RuleSpace& s, const Problem&) {
  const ColourClasses& cc = s.mesh().colours();
  for (int i : fixed_positions(s)) {
    const int c = cc.class_of(s.x[i].val());
    if (c < 0) continue;
    const int off = cc.colour_of(s.x[i].val()) ^ cube::colour[i];
    for (int j = 0; j < 8; ++j)
      if (!s.x[j].assigned())
        for (int v : s.dom(j))
          if (cc.class_of(v) == c) CHECK(cc.colour_of(v) == (off ^ cube::colour[j]));
  }
}

void homology_claims(const RuleSpace& s, const Problem& pb) {
  // The fixed faces close no odd 2-cycle with the quads of the partial mesh.
  std::vector<Quad> q = pb.boundary().quads();
  for (const Hex& h : s.mesh().hexes())
    for (const Quad& f : hex_faces(h)) q.push_back(f);
  for (const auto& fc : cube::faces) {
    bool fixed = true;
    for (int i : fc) fixed = fixed && s.x[i].assigned();
    if (fixed) q.push_back({s.x[fc[0]].val(), s.x[fc[1]].val(), s.x[fc[2]].val(), s.x[fc[3]].val()});
  }
  CHECK(odd_2cycle(q) % 2 == 0);
}

void front_bound_claims(const RuleSpace& s, const Problem& pb) {
  const PartialMesh& m = s.mesh();
  const int after = pb.slots() - m.num_hexes() - 1;
  const long c_min = prop::FrontBound::least_closing(m.front().size(), after, true);
  int known_new = 0;
  for (const auto& fc : cube::faces)
    for (int d = 0; d < 2; ++d)
      if (s.x[fc[d]].assigned() && s.x[fc[d + 2]].assigned()) {
        const int a = s.x[fc[d]].val(), b = s.x[fc[d + 2]].val();
        if (!m.relations().has(PairRelations::DQ, a, b)) {
          ++known_new;
          break;
        }
      }
  CHECK(6 - known_new >= c_min);  // else it fails
}

void vertex_bound_claims(const RuleSpace& s, const Problem& pb) {
  const PartialMesh& m = s.mesh();
  CHECK(prop::FrontVertexBound::least_hexes(m.front(), m.labels_used()) <= pb.slots() - m.num_hexes());
}

void lookahead_claims(const RuleSpace& s, const Problem&) {
  const PartialMesh& m = s.mesh();
  const int glued = m.front().find(s.x[0].val(), s.x[2].val());
  for (int r = 0; r < m.front().records(); ++r)
    if (r != glued && m.front().is_open(r)) CHECK(glue_score(m, r).fewest > 0);
}

void manifold_claims(const RuleSpace& s, const Problem& pb) {
  // No free vertex at a closed label; no edge along a closed edge.
  const PartialMesh& m = s.mesh();
  bits::Word closed[bits::words_for(Problem::max_labels)];
  bits::clear(closed, pb.words());
  prop::Manifold::closed_labels(m, closed);
  for (int j = 4; j < 8; ++j)
    for (int v : s.dom(j)) CHECK_FALSE(bits::test(closed, v));
  for (auto [a, b] : cube::edges)
    for (auto [i, j] : {std::pair{a, b}, std::pair{b, a}}) {
      if (!s.x[i].assigned() || s.x[j].assigned()) continue;
      bits::clear(closed, pb.words());
      prop::Manifold::closed_edges(m, s.x[i].val(), closed);
      for (int v : s.dom(j)) CHECK_FALSE(bits::test(closed, v));
    }
}

/// Under which condition on the completed mesh a rule is sound (the rules
/// sound for balls only), by rule name; the others: every valid mesh.
Invariant invariant_of(const std::string& rule) {
  if (rule == "bipartite") return Invariant::Bipartite;
  if (rule == "z2-homology") return Invariant::Even;
  if (rule == "manifold") return Invariant::Unpinched;
  return Invariant::None;
}

/// The pruning each rule's header claims, by rule name (a rule not named
/// here is checked for soundness only).
std::function<void(const RuleSpace&, const Problem&)> claims_of(const std::string& rule) {
  static const std::map<std::string, std::function<void(const RuleSpace&, const Problem&)>> claims{
      {"edge-diagonal-disjoint", edd_claims}, {"distinct-vertices", distinct_claims},
      {"face-match", face_match_claims},      {"front-bound", front_bound_claims},
      {"front-vertex-bound", vertex_bound_claims}, {"front-lookahead", lookahead_claims},
      {"bipartite", bipartite_claims},        {"z2-homology", homology_claims},
      {"manifold", manifold_claims}};
  const auto it = claims.find(rule);
  return it != claims.end() ? it->second : [](const RuleSpace&, const Problem&) {};
}

/// Every pruning rule of the registry (model/rules.hpp) that posts a
/// propagator, as the model would post it: the rules that change the answer
/// by design (symmetry breaking, user constraints) are tested elsewhere.
std::vector<Rule> rules(const Problem& pb) {
  std::vector<Rule> out;
  for (const RuleDescriptor& d : rule_registry()) {
    if (d.kind != RuleKind::Pruning || d.by_default == RuleDefault::Data || !d.post) continue;
    PartialMesh::Parts parts;
    if (d.parts) d.parts(pb, &parts);
    auto post = d.post;
    out.push_back({d.name, d.glued ? GluedFn(d.glued) : GluedFn(),
                   [post, &pb](Gecode::Space& home, const prop::HexVars& x, const prop::MeshStateView& st, int k) {
                     return post(RulePost{home, x, st, k, pb, nullptr});
                   },
                   invariant_of(d.name), parts, claims_of(d.name)});
  }
  return out;
}

/// Checks every rule on `count` scenarios of an instance (prefixes of
/// meshes, or random walks of the model); adds what each did.
void run_instance(const char* name, int h, int v, unsigned seed, int count, std::map<std::string, Effect>& effects,
                  bool walks = false) {
  CAPTURE(name);
  const Problem pb(boundary(name), Limits{h, v});
  const oracle::Oracle o(pb.boundary(), {h, pb.interior_bound()});
  int checked = 0, completing = 0;
  for (const Scenario& sc : walks ? walk_scenarios(pb, seed, count) : scenarios(pb, seed, count)) {
    Support sup;
    try {
      sup = support_of(o, sc);
    } catch (const std::domain_error&) {
      continue;  // a detached component would fit: the oracle does not answer
    }
    ++checked;
    completing += !sup.any[0].empty();
    for (const Rule& r : rules(pb)) {
      CAPTURE(r.name);
      CAPTURE(sc.placed.size());
      check_rule(r, pb, sc, sup, effects[r.name]);
    }
  }
  CHECK(checked >= count / 2);
  if (!walks) CHECK(completing >= checked / 4);  // scenarios with completions, not only dead ends
}

/// The rules named did something in the scenarios: the test exercises them.
void require_effects(const std::map<std::string, Effect>& effects, const std::vector<std::string>& names) {
  for (const auto& [name, e] : effects) MESSAGE(name << ": " << e.removed << " labels removed, " << e.failed << " failures");
  for (const std::string& name : names) {
    CAPTURE(name);
    REQUIRE(effects.count(name) == 1);
    CHECK(effects.at(name).removed + effects.at(name).failed > 0);
  }
}

const std::vector<std::string> domain_rules{"edge-diagonal-disjoint", "distinct-vertices", "face-match",
                                            "bipartite", "z2-homology", "manifold"};

}  // namespace

TEST_CASE("rules: each rule alone removes only labels no valid completion uses (cube, 2x1x1)") {
  std::map<std::string, Effect> effects;
  run_instance("cube.mesh", 7, 3, 1, 60, effects);
  run_instance("block_2x1x1.mesh", 6, 3, 2, 60, effects);
  require_effects(effects, domain_rules);
}

TEST_CASE("rules: each rule alone removes only labels no valid completion uses (3x1x1, 2x2x1)") {
  std::map<std::string, Effect> effects;
  run_instance("block_3x1x1.mesh", 8, 4, 3, 60, effects);
  run_instance("block_2x2x1.mesh", 8, 2, 4, 60, effects);
  require_effects(effects, domain_rules);
}

TEST_CASE("rules: each rule alone removes only labels no valid completion uses (tight limits)") {
  // The hexahedron limit, the front bound and the look-ahead bite where the
  // limits leave little room: few hexahedra, few or no interior labels.
  std::map<std::string, Effect> effects;
  run_instance("block_2x1x1.mesh", 2, 0, 5, 40, effects);
  run_instance("block_3x1x1.mesh", 3, 0, 6, 40, effects);
  run_instance("block_2x2x1.mesh", 4, 0, 7, 40, effects);
  run_instance("block_3x1x1.mesh", 5, 1, 8, 40, effects);
  run_instance("cube.mesh", 3, 2, 9, 40, effects);
  require_effects(effects, {"front-bound", "hex-limit"});
}

TEST_CASE("rules: each rule alone removes only labels no valid completion uses (random walks of the model)") {
  // Partial meshes that need not complete: where the look-ahead bites.
  std::map<std::string, Effect> effects;
  run_instance("block_2x2x1.mesh", 6, 1, 10, 100, effects, true);
  run_instance("block_2x2x1.mesh", 5, 2, 11, 100, effects, true);
  run_instance("block_3x1x1.mesh", 5, 1, 12, 100, effects, true);
  require_effects(effects, {"front-lookahead", "front-bound", "front-vertex-bound", "edge-diagonal-disjoint", "face-match"});
}

TEST_CASE("rules: FrontVertexBound counts the hexahedra a front's vertices need") {
  // At the boundary: the cube's 8 corners (3 quads, one clique) need 1
  // hexahedron; the 2x1x1 block's 4 valence-4 vertices need 2 each: 2
  // hexahedra; the 2x2x2 block's 18 valence-4 vertices: (8 + 36) / 8 -> 6,
  // where "6 quads per hexahedron" gives 4 (its meshes have 8).
  for (auto [name, least] : {std::pair{"cube.mesh", 1L}, std::pair{"block_2x1x1.mesh", 2L},
                             std::pair{"block_3x1x1.mesh", 3L}, std::pair{"block_2x2x2.mesh", 6L}}) {
    CAPTURE(name);
    const Problem pb(boundary(name), Limits{8, 4});
    const RuleSpace s(pb, PartialMesh::Parts{});
    CHECK(prop::FrontVertexBound::least_hexes(s.mesh().front(), s.mesh().labels_used()) == least);
  }
  // Along every mesh the search finds, the bound never exceeds the
  // hexahedra that are left: the rule never cuts a mesh.
  for (auto [name, h, v] : {std::tuple{"block_3x1x1.mesh", 10, 4}, std::tuple{"block_2x2x1.mesh", 10, 2},
                            std::tuple{"block_2x1x1.mesh", 8, 6}}) {
    CAPTURE(name);
    const Problem pb(boundary(name), Limits{h, v});
    ModelOptions mo;
    mo.set("front-vertex-bound", false);
    mo.set("manifold", false);
    const Found f = search(pb, mo);
    REQUIRE(!f.meshes.empty());
    long tight = 0;
    for (const auto& mesh : f.meshes) {
      RuleSpace s(pb, PartialMesh::Parts{});
      for (std::size_t k = 0; k < mesh.size(); ++k) {
        const long least = prop::FrontVertexBound::least_hexes(s.mesh().front(), s.mesh().labels_used());
        // The state's running sum (updated at each fold, from the first call on) is the count.
        CHECK((s.state.state().front_need(s) + 7) / 8 == least);
        const long left = static_cast<long>(mesh.size() - k);
        CHECK(least <= left);
        tight += least == left;
        REQUIRE(s.fold(mesh[k]));
      }
    }
    CHECK(tight > 0);  // the bound is reached: a bound one higher would cut meshes
  }
}

// ---- a rule added through the registry alone -------------------------------

namespace {

/// A toy rule, as an extension would add one: the two ends of the
/// hexahedron's interior diagonal (v0, v6) are different vertices (implied by
/// DistinctVertices: sound). Declared not preserved by the boundary's
/// automorphisms, to see the symmetry breaking give way to it.
class ToyDiagonalEnds : public prop::HexRule {
 public:
  using HexRule::HexRule;
  ToyDiagonalEnds(Gecode::Space& home, ToyDiagonalEnds& p) : HexRule(home, p) {}
  static Gecode::ExecStatus post(const RulePost& p) {
    Gecode::Home home = p.home;
    (void)new (home) ToyDiagonalEnds(home, p.x, p.state, p.hex);
    return Gecode::ES_OK;
  }
  Gecode::Propagator* copy(Gecode::Space& home) override { return new (home) ToyDiagonalEnds(home, *this); }
  Gecode::ExecStatus filter(Gecode::Space& home) override {
    for (auto [a, b] : {std::pair{0, 6}, std::pair{6, 0}})
      if (x_[a].assigned() && Gecode::me_failed(x_[b].nq(home, x_[a].val()))) return Gecode::ES_FAILED;
    return Gecode::ES_FIX;
  }
};

bool names_rule(const std::vector<std::string>& names, const std::string& rule) {
  return std::find(names.begin(), names.end(), rule) != names.end();
}

}  // namespace

TEST_CASE("rules: a rule added through the registry alone is switched, reported, tested and respected by symmetry") {
  const std::string toy = "toy-diagonal-ends";
  const RuleRegistration reg({.name = toy, .flag = toy, .help = "the toy rule", .section = "user constraint",
                              .boundary_invariant = false, .post = ToyDiagonalEnds::post});
  REQUIRE(find_rule(toy) != nullptr);
  const Problem pb(boundary("block_3x1x1.mesh"), Limits{12, 6});
  // Switched: on by default, off by its switch.
  CHECK(resolve_rules(pb, ModelOptions{}).has(toy));
  ModelOptions off;
  off.set(toy, false);
  CHECK_FALSE(resolve_rules(pb, off).has(toy));
  // Reported: the search's rules name it, and it changes no answer.
  const Found with = search(pb, ModelOptions{});
  const Found without = search(pb, off);
  CHECK(names_rule(with.stats.rules.names(), toy));
  CHECK_FALSE(names_rule(without.stats.rules.names(), toy));
  CHECK(canonical_set(with, pb.nb()) == canonical_set(without, pb.nb()));
  // Tested: the oracle test of this file runs it like every other rule.
  std::map<std::string, Effect> effects;
  run_instance("cube.mesh", 7, 3, 1, 20, effects);
  require_effects(effects, {toy});
  // Respected: it is not preserved by the boundary's automorphisms, so the
  // boundary's symmetry is not broken while it is on.
  ModelOptions sym;
  sym.symmetry = Symmetry::Boundary;
  const RuleSet broken = resolve_rules(pb, sym);
  CHECK_FALSE(broken.breaks_symmetry());
  CHECK(broken.symmetry_dropped.find(toy) != std::string::npos);
  sym.set(toy, false);
  CHECK(resolve_rules(pb, sym).breaks_symmetry());
  CHECK_THROWS_AS(RuleRegistration({.name = toy}), std::invalid_argument);
}

TEST_CASE("rules: every switchable rule is named by its switch, and unknown names are refused") {
  for (const RuleDescriptor& r : rule_registry()) {
    CAPTURE(r.name);
    if (r.flag.empty()) continue;
    CHECK(find_rule_flag(r.flag) == &r);
    ModelOptions mo;
    mo.set(r.name, Switch::Off);
    CHECK(mo.get(r.name) == Switch::Off);
  }
  ModelOptions mo;
  CHECK_THROWS_AS(mo.set("no-such-rule", true), std::invalid_argument);
  CHECK_THROWS_AS(mo.set("edge-diagonal-disjoint", false), std::invalid_argument);  // not switchable
  // The registry's rules all have distinct names.
  std::set<std::string> names;
  for (const RuleDescriptor& r : rule_registry()) CHECK(names.insert(r.name).second);
}

TEST_CASE("rules: the glue candidates, counted word by word, are the per-pair counts (rows of one and two words)") {
  // The look-ahead and the front heuristic read these counts; here they are
  // recounted from PairRelations::forbidden_into pair by pair, on partial
  // meshes of random walks, with labels in one word (the 3x1x1 block) and
  // in two (a 6x4x1 block: 70 boundary vertices, related by its edges and
  // diagonals in both words).
  std::vector<test::Cell> slab;
  for (const test::Cell& c : test::block(6, 4, 1)) slab.push_back(c);
  const QuadMesh wide = QuadMesh::from_data(test::polycube_surface(slab, "6x4x1 block"));
  for (const auto& [b, h, v] : {std::tuple{boundary("block_3x1x1.mesh"), 8, 4}, std::tuple{wide, 30, 8}}) {
    const Problem pb(b, Limits{h, v});
    CAPTURE(pb.words());
    int records = 0;
    for (const Scenario& sc : walk_scenarios(pb, 13, 30)) {
      RuleSpace s(pb, PartialMesh::Parts{});
      for (const Hex& x : sc.placed) REQUIRE(s.fold(x));
      const PartialMesh& m = s.mesh();
      const int limit = std::min(m.label_limit(), m.labels_used() + 1);
      for (int r = 0; r < m.front().records(); ++r) {
        if (!m.front().is_open(r)) continue;
        const auto g = glued_labels(m, r);
        const auto counts = glue_candidates(m, r);
        for (int j = 4; j < 8; ++j) {
          bits::Word forb[bits::words_for(Problem::max_labels)] = {};
          glued_relation_forbidden(m, g, j, forb);
          int expected = 0;
          for (int label = 0; label < limit; ++label)
            expected += !bits::test(forb, label) && std::find(g.begin(), g.end(), label) == g.end();
          CHECK(counts[j - 4] == expected);
        }
        ++records;
      }
    }
    CHECK(records > 100);
  }
  CHECK(Problem(wide, Limits{30, 8}).words() == 2);
}
