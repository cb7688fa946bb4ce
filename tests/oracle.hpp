// hexcp tests — the brute-force oracle: a deliberately plain enumerator of
// combinatorial hexahedral meshes, written from the thesis's definition
// (Chapter 4.1) and sharing no code with the model (model/, propagators/,
// branchers/, symmetry/), the pair relations, the quad tables or mesh/'s
// validity checks. It reads the boundary through QuadMesh (its outward
// quads and vertex count) and nothing else of the project.
//
// The definition it enumerates. Labels 0..nb-1 are the boundary's vertices,
// nb..nb+V-1 interior ones. A hexahedron is an 8-tuple of distinct labels in
// VTK order (corner k of the unit cube: x = bit 0 of k ^ (k >> 1), y = bit 1
// of k, z = bit 2, i.e. (0,0,0) (1,0,0) (1,1,0) (0,1,0) then z = 1); its six
// faces are 4-cycles oriented outward (counterclockwise seen from outside),
// derived here from those coordinates. Two tuples that differ by one of the
// cube's 24 rotations are the same hexahedron. A set M of hexahedra is a
// valid mesh of the boundary when
//  1. every two hexahedra are compatible: the labels they share are nothing,
//     one label, the two ends of an edge of both, or the four labels of a
//     face of both that is the same 4-cycle in both;
//  2. every face of a hexahedron lies in exactly one hexahedron if its
//     labels are those of a boundary quad — and it is then that quad, in
//     the boundary's (outward) direction — and in exactly two otherwise,
//     traversed in opposite directions (the mesh is oriented, as every
//     mesh of a domain in R^3 is);
//  3. every boundary quad is a face of a hexahedron (so the faces in one
//     hexahedron are exactly the boundary's quads);
//  4. |M| <= H and every label is < nb + V.
// The model uses the same conventions: face (v0, v3, v2, v1) of a slot is
// glued to a front quad in the quad's outward direction (mesh/hex_pattern).
//
// Method. Search from the boundary: while some face is open (a boundary
// quad in no hexahedron, or a face of a placed hexahedron that is not a
// boundary quad and lies in one hexahedron), pick an open face and try
// every hexahedron that has it as an outward face in the direction
// required (the boundary quad's, or the reverse of the placed face): the
// face on the cube's z = 0 face (one tuple per hexahedron), the other four
// corners any distinct labels; keep those that satisfy rule 1 (on whole
// hexahedra) with every placed one and whose faces do not break rule 2.
// A closed front is a mesh; it is re-checked from scratch (is_valid_mesh)
// before it is reported. More open faces than 6 per hexahedron left fails
// (each hexahedron closes at most 6). That is the whole plain search
// (Options::pruned = false); it is slow beyond a few hexahedra, so the
// default adds three shortcuts, each a consequence of rules 1-2 proven at
// its function in oracle.cpp and each tested against the plain search:
// rule 1 checked on partial tuples as their corners are set, rule 1
// against the hexahedron each boundary quad will lie in (so a hexahedron
// has no 3 labels of a boundary quad, no 2 opposite ones, and a boundary
// edge only as an edge), and the open face with the fewest candidates
// closed first. Symmetry: Labels::FreshInOrder (meshes()) tries one
// unused interior label at a time; meshes() keeps each mesh once by its
// canonical form either way.
//
// Completeness. Every open face lies in exactly one more hexahedron of any
// completion, so the search follows every completion until its front is
// closed. What it cannot reach is a detached component: hexahedra whose
// faces all lie in two hexahedra of the component, with no boundary quad
// and no placed hexahedron. Such a component has at least 7 hexahedra (one
// and the 6 distinct ones across its faces: two faces of a hexahedron in a
// single other one would share 6 labels) and at least 12 labels (the
// hexahedron across a face adds 4 labels outside the first). Each search
// checks first that the limits leave no room for one — labels < 12, or
// H - |placed| - ceil(open faces / 6) < 7 — and throws std::domain_error
// otherwise: the oracle is exact wherever it answers. (The model cannot
// find detached components either; in the instances used they cannot
// exist.)
//
// Cost: exponential. Per node, one candidate list per open face (cut short
// at the shortest so far), each a search over the four free corners: fit
// for the small blocks and polycubes of the tests (measured:
// docs/benchmarks/build.md), not for the pyramid or the spindle.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

#include "mesh/quad_mesh.hpp"
#include "mesh/types.hpp"

namespace hexcp::oracle {

/// The unit cube in VTK order, derived from corner coordinates.
struct Cube {
  std::array<std::array<int, 3>, 8> corner;     ///< coordinates of corner k
  std::array<std::array<int, 4>, 6> faces;      ///< outward 4-cycles of corners
  std::array<std::array<int, 2>, 12> edges;     ///< corner pairs at distance 1
  std::vector<std::array<int, 8>> rotations;    ///< the 24: tuple' [k] = tuple[r[k]]
  std::array<std::array<bool, 8>, 8> adjacent;  ///< joined by an edge
  std::array<unsigned, 6> face_mask;            ///< bit k: corner k is on the face
};
const Cube& cube();

/// A mesh as found: hexahedra as tuples (positively oriented, VTK order).
using Mesh = std::vector<Hex>;
/// A mesh up to interior relabelling, each hexahedron up to rotation: the
/// smallest sorted list of the hexahedra's smallest rotations, over every
/// renumbering of the interior labels used onto nb, nb+1, ...
using MeshKey = std::vector<Hex>;

struct Bounds {
  int max_hexes = 0;     ///< H
  int max_interior = 0;  ///< V: labels are 0..nb+V-1
};

/// The slot under construction: label of each position (VTK order), or
/// free (-1).
using PartialHex = std::array<int, 8>;
inline constexpr PartialHex free_hex{-1, -1, -1, -1, -1, -1, -1, -1};

/// Called for every mesh found; return false to stop the enumeration.
using MeshVisitor = std::function<bool(const Mesh&)>;
/// Called for every completion and the tuple that fills the slot under
/// construction (one of its 24 rotations of one new hexahedron).
using SlotVisitor = std::function<bool(const Mesh&, const Hex& slot)>;

/// Which labellings of the interior vertices a search visits.
enum class Labels {
  /// Every one (completions: the labels a slot may take).
  All,
  /// A label used nowhere yet is tried only if it is the smallest such
  /// interior label. Loses no mesh up to relabelling: follow any mesh M and
  /// rename each interior label of M, when the search first needs it, to
  /// the smallest unused one; every subset of the renamed M passes every
  /// check, so the renamed M is found.
  FreshInOrder,
};

struct Options {
  /// Prune with consequences of rules 1 and 2 that are proven in
  /// oracle.cpp (each at its function): rule 1 checked on partial tuples as
  /// their corners are set; rule 1 against the hexahedron each boundary
  /// quad will lie in; the open face with the fewest candidates closed
  /// first. Off: the definition only, on complete tuples, first open face
  /// first — slow: the reference the pruned search is tested against.
  bool pruned = true;
};

class Oracle {
 public:
  /// `boundary` must outlive the oracle. Throws std::invalid_argument for
  /// negative bounds.
  Oracle(const QuadMesh& boundary, Bounds bounds, Options options = {});

  int nb() const { return nb_; }
  int labels() const { return n_; }  ///< nb + V
  Bounds bounds() const { return bounds_; }

  /// Every valid mesh: with Labels::All once per labelling of its interior
  /// vertices, with FreshInOrder at least once up to relabelling (labels
  /// not canonicalised). Throws std::domain_error where a detached
  /// component would fit. Returns false if a visitor stopped it.
  bool for_each_mesh(const MeshVisitor& visit, Labels labels = Labels::FreshInOrder) const;

  /// Every valid mesh containing the hexahedra `placed` (tuples, VTK
  /// order, positively oriented, labels < labels()), once per labelling of
  /// the interior labels that `placed` does not use (Labels::All); the mesh lists
  /// `placed` first, in its order. No completion if `placed` already
  /// breaks the definition (two incompatible hexahedra, a face in three, a
  /// boundary quad the wrong way, more than H) — `placed` need not be
  /// something the model can build: any partial mesh is allowed.
  bool for_each_completion(const Mesh& placed, const MeshVisitor& visit,
                           Labels labels = Labels::All) const;

  /// The completions in which one new hexahedron, written as one of its 24
  /// rotations, agrees with `slot` on every position that is not -1: every
  /// such (mesh, tuple) pair is visited once. "Does a valid completion use
  /// label L at position j of the slot?" is "does some visited tuple have
  /// t[j] == L". Cost: n^(free positions) tuples are tried, each followed
  /// by a completion search — fix at least the slot's front face (v0..v3).
  bool for_each_slot_completion(const Mesh& placed, const PartialHex& slot,
                                const SlotVisitor& visit) const;

  /// The set of labels at each position of the slot over every valid
  /// completion (for_each_slot_completion), e.g. to test that a rule's
  /// pruning removes no supported value:
  ///
  ///   const oracle::Oracle o(boundary, {H, V});    // H counts `placed` too
  ///   oracle::PartialHex slot = oracle::free_hex;  // the slot's fixed labels
  ///   slot[0] = ...;                                // e.g. its front quad
  ///   const auto support = o.slot_support(placed, slot);
  ///   // sound: every label a rule removed from position j is outside support[j]
  ///   // (run the rule alone: the model's precedence removes interior labels
  ///   // by symmetry, not by validity; support lists every labelling)
  ///
  /// `placed` are the model's committed slots as they are (VTK tuples).
  std::array<std::set<int>, 8> slot_support(const Mesh& placed, const PartialHex& slot) const;

  /// Every valid mesh once, by its canonical form.
  std::set<MeshKey> meshes() const;

  /// Rules 1-4 on a whole mesh, from scratch (used on every mesh found).
  bool is_valid_mesh(const Mesh& m) const;

 private:
  struct State;
  struct Tuple;
  bool start(const Mesh& placed, State& s) const;
  void require_no_detached_room(const State& s) const;
  bool face_allowed(const State& s, const Quad& q) const;
  bool future_boundary_allowed(const Tuple& x, int q) const;
  bool early_allowed(const State& s, const Tuple& x, int k) const;
  bool admissible(const State& s, const Hex& t) const;
  void place(State& s, const Hex& t) const;
  void unplace(State& s) const;
  std::vector<Quad> open_faces(const State& s) const;
  std::vector<Hex> candidates(const State& s, const Quad& need, Labels labels, size_t limit) const;
  bool extend(State& s, const MeshVisitor& visit, Labels labels) const;

  const QuadMesh* boundary_;
  Bounds bounds_;
  Options options_;
  int nb_ = 0, n_ = 0;
  std::map<std::array<int, 4>, int> boundary_key_;  ///< sorted labels -> boundary quad
  std::vector<std::vector<int>> quads_at_;          ///< boundary label -> its quads
};

/// The canonical form of a mesh (see MeshKey); interior labels >= nb.
MeshKey canonical(const Mesh& m, int nb);

// Invariants and the manifold question, on whole meshes (checks written
// here, independent of mesh/topology and the propagators).

/// The graph of the hexahedra's edges has no odd cycle.
bool vertex_graph_bipartite(const Mesh& m);

/// Every 2-cycle over Z2 of the mesh's quads (every face of a hexahedron,
/// each vertex set once) has an even number of quads. Decided as: the
/// parity functional vanishes on the cycle space = the kernel of the
/// edge-quad incidence matrix iff the all-ones row is a sum of its rows.
bool every_2cycle_even(const Mesh& m);

struct PinchReport {
  /// Vertices whose hexahedra are not one group joined through faces at
  /// the vertex, or whose link (a triangle per hexahedron, an edge per
  /// face, a vertex per edge at it) has the wrong Euler characteristic.
  std::vector<int> vertices;
  /// Edges whose hexahedra are not one path or cycle joined through faces
  /// at the edge.
  std::vector<std::array<int, 2>> edges;
  bool pinched() const { return !vertices.empty() || !edges.empty(); }
};
/// Vertices < nb are boundary vertices (link: a disc, Euler characteristic
/// 1); the others interior ones (link: a sphere, 2).
PinchReport pinches(const Mesh& m, int nb);

}  // namespace hexcp::oracle
