// hexcp — model: the registry of the model's rules.
//
// Every rule of the model has one RuleDescriptor, and the descriptors are
// one list (rule_registry(), model/rules.cpp: one line per rule). Everything
// that concerns the rules iterates that list: the model posts the rules that
// are on, on every hexahedron (model/hex_space.cpp); RuleSet::names() reports
// them; the command line makes a switch of each (app/search_options.cpp);
// `hexcp info` and the warnings say for which boundaries each is sound; the
// tests check each alone against the oracle (tests/test_rules.cpp).
//
// A descriptor holds the rule's name, its switch and default, the parts of
// the partial-mesh state it reads, its `glued` and `post` functions (the
// rule's propagator is in propagators/, one file pair per rule), whether it
// is sound for a boundary, and whether the boundary's automorphisms preserve
// it (the symmetry breaking may then run with it; if a rule that is on does
// not, the boundary's symmetry is not broken). Adding a rule: its files in
// propagators/, and one line in rule_registry() (docs/extending.md).
#pragma once

#include <list>
#include <memory>
#include <string>
#include <vector>

#include <gecode/int.hh>

#include "mesh/problem.hpp"
#include "propagators/hex_rule.hpp"
#include "state/partial_mesh.hpp"

namespace hexcp {

/// A rule's switch: on, off, or decided from the boundary (see docs/model.md).
enum class Switch { Auto, On, Off };

/// How interior labels are kept in order (propagators/interior_precedence.hpp).
enum class Precedence { Builtin, Propagator, Gecode, None };

/// Which symmetry of the boundary is broken: none (every mesh of a class is
/// found), or the boundary's automorphisms, by dominance against the
/// explored siblings of the path (Boundary: symmetry/sibling_dominance.hpp)
/// or by a lex-leader rule on the boundary layer (LexLeader:
/// propagators/boundary_lex_leader.hpp). Either keeps at least one mesh per
/// class; the search's class filter keeps one.
enum class Symmetry { None, Boundary, LexLeader };

struct ModelOptions;

/// When a rule is on. A switch overrides the default of On, Off and Balls
/// rules; Always, Data and Chosen rules have no switch of their own.
enum class RuleDefault {
  Always,  ///< every model posts it (no switch)
  On,      ///< on unless switched off (--no-FLAG)
  Off,     ///< off unless switched on (--FLAG)
  Balls,   ///< on iff the boundary bounds balls (--FLAG / --no-FLAG force it)
  Data,    ///< on iff the options give it data (a user constraint): `chosen`
  Chosen,  ///< chosen by another option (--precedence, --symmetry): `chosen`
};

/// What kind of pruning a rule does.
enum class RuleKind {
  /// Removes only labels that no mesh (of the class its soundness names)
  /// uses: the answer is unchanged.
  Pruning,
  /// Symmetry breaking over the interior labels: removes meshes that are
  /// renamings of meshes it keeps.
  InteriorSymmetry,
  /// Symmetry breaking by the boundary's automorphisms: removes meshes that
  /// are images of meshes it keeps (the search then reports classes).
  BoundarySymmetry,
  /// Changes the problem, not the pruning (the label universe).
  Problem,
};

/// Immutable data a rule makes once per model from the problem and the
/// options (its copy of a user's pairs, the boundary's symmetry), shared
/// read-only by every space of the search.
using RuleData = std::shared_ptr<const void>;

/// What a rule's post function gets: the hexahedron under construction (its
/// 8 variables, v0..v3 fixed), the state, the problem and the rule's data.
struct RulePost {
  Gecode::Home home;
  const prop::HexVars& x;
  const prop::MeshStateView& state;
  int hex;
  const Problem& pb;
  const void* data;
};

struct RuleDescriptor {
  std::string name{};     ///< as reported ("rules" in --json), e.g. "manifold"
  std::string flag{};     ///< the switch's stem: --no-FLAG (On), --FLAG (Off), both (Balls); "" if none
  std::string help{};     ///< what switching it does, for --help
  std::string section{};  ///< the thesis section it comes from, or "user constraint"
  RuleDefault by_default = RuleDefault::On;
  RuleKind kind = RuleKind::Pruning;
  /// The boundary's automorphisms map the meshes it allows to meshes it
  /// allows: symmetry breaking by them stays sound with the rule on.
  bool boundary_invariant = true;
  /// When this rule is on, it also enforces the named rule, which is then
  /// not posted (still reported: its rule holds).
  std::string replaces{};
  /// Adds the parts of the partial-mesh state the rule reads. Null: none.
  void (*parts)(const Problem&, PartialMesh::Parts*) = nullptr;
  /// Whether the rule is sound for a boundary, and why. Null: always.
  prop::Soundness (*soundness)(const QuadMesh&) = nullptr;
  /// Chosen and Data rules: whether the options choose it.
  bool (*chosen)(const ModelOptions&) = nullptr;
  /// The rule's data for a problem and options. Null: none.
  RuleData (*prepare)(const Problem&, const ModelOptions&) = nullptr;
  /// True if the rule already fails on the boundary (no mesh at all).
  bool (*fails_on_boundary)(const Problem&, const void* data) = nullptr;
  /// Labels v4..v7 cannot take given v0..v3 (prop::HexRule). Null: none.
  void (*glued)(const PartialMesh&, const prop::Glued&, prop::GluedRows) = nullptr;
  /// Posts the rule on a new hexahedron. Null: the rule is enforced
  /// elsewhere (the brancher, the Problem), as `help` says.
  Gecode::ExecStatus (*post)(const RulePost&) = nullptr;
};

/// Every rule, in the order the model posts them (a list: a registration
/// moves no descriptor, so the RuleSets made before it stay valid).
const std::list<RuleDescriptor>& rule_registry();
/// The rule named so, or null.
const RuleDescriptor* find_rule(const std::string& name);
/// The descriptor of the rule whose switch stem is `flag`, or null.
const RuleDescriptor* find_rule_flag(const std::string& flag);

/// Adds a rule to the registry for the lifetime of the object (a test's or
/// an extension's rule, registered before any model is built); it goes after
/// the built-in rules. Not thread-safe: register before searching.
class RuleRegistration {
 public:
  explicit RuleRegistration(RuleDescriptor d);
  ~RuleRegistration();
  RuleRegistration(const RuleRegistration&) = delete;
  RuleRegistration& operator=(const RuleRegistration&) = delete;

 private:
  std::string name_;
};

/// Whether the rule, with its default, is on for this boundary (Always, On
/// and Balls rules as the boundary decides; Off, Data and Chosen: no).
bool on_by_default(const RuleDescriptor& r, const QuadMesh& boundary);

/// The rule's soundness for the boundary, said as `hexcp info` says it:
/// whether it is on by default, and why it is (or is not, or may not be)
/// sound; `requested` says that the options switched it on.
struct RuleVerdict {
  bool on = false;
  int sound = 1;  ///< 1 sound, 0 unsound, -1 not known
  std::string reason;
};
RuleVerdict rule_verdict(const RuleDescriptor& r, const QuadMesh& boundary, bool on);

struct ModelOptions {
  /// Front heuristic by name (branchers/front_heuristic.hpp); "" = default.
  std::string front;
  /// Vertex and value orders by name (branchers/vertex_order.hpp); "" = default.
  std::string vertex_order;
  std::string value_order;
  /// The boundary symmetry broken (off unless asked for; hexcp bound and the
  /// examples ask). Not broken when a rule that is on is not preserved by
  /// the boundary's automorphisms, nor without value precedence.
  Symmetry symmetry = Symmetry::None;
  /// With Symmetry::Boundary: test only the images through the newest
  /// hexahedron (exact when every parent was tested); off: every image.
  bool dominance_through_newest = true;
  Precedence precedence = Precedence::Builtin;
  /// The switches of the rules, by rule name (rule_registry()); a rule not
  /// named keeps its default (Switch::Auto).
  std::vector<std::pair<std::string, Switch>> switches;
  /// A user constraint's data (ForbiddenEdges, the worked example of
  /// docs/extending.md): vertex pairs (0-based labels) that must not be
  /// edges. The model keeps its own copy.
  std::vector<std::pair<int, int>> forbidden_edges;

  /// Sets a rule's switch; throws std::invalid_argument for a name that is
  /// no rule's, or a rule without a switch (Always, Data, Chosen).
  void set(const std::string& rule, Switch s);
  void set(const std::string& rule, bool on) { set(rule, on ? Switch::On : Switch::Off); }
  /// A rule's switch (Switch::Auto if not set).
  Switch get(const std::string& rule) const;
  /// The label universe nb + min(V, 4 (H - 1)) (Problem::label_bound_proof)
  /// unless the rule "label-bound" is off: whoever builds the Problem reads it.
  bool label_bound() const { return get("label-bound") != Switch::Off; }
};

/// The rules on for a problem and options (defaults resolved).
class RuleSet {
 public:
  /// Every rule on, in the registry's order (reported by names()).
  std::vector<const RuleDescriptor*> on;
  /// The parts of the partial-mesh state the rules on read.
  PartialMesh::Parts parts;
  /// Why a requested symmetry breaking is not done (empty if it is, or
  /// none was asked for).
  std::string symmetry_dropped;
  std::string front, vertex_order, value_order;

  bool has(const std::string& rule) const;
  /// Whether the boundary's symmetry is broken (by either method).
  bool breaks_symmetry() const;
  /// "boundary" (dominance), "lex-leader" or "none".
  const char* symmetry_name() const;
  /// The names of the rules on, for reports.
  std::vector<std::string> names() const;
};

/// Throws InputError for an unknown heuristic or order.
RuleSet resolve_rules(const Problem& pb, const ModelOptions& opt);

}  // namespace hexcp
