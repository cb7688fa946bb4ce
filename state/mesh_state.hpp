// hexcp — propagators: MeshState, the one partial-mesh state of a space.
//
// A Gecode local object (LocalObject) holding the PartialMesh of the space
// (state/partial_mesh.hpp): the boundary and the committed hexahedra, with
// the relations, the front, the colour classes and the 2-cycle basis. Every
// rule of the model and the front brancher reach it through a
// MeshStateHandle; Gecode copies it once per clone, at the first handle that
// is updated, and every other handle of the new space then points to that
// copy. Its arrays live in the space's memory (SpaceArena), sized by the
// partial mesh.
//
// Only the fold changes the mesh: MeshStateHandle::fold, which the front
// brancher and the model hold (branchers/front_brancher.hpp); the rules hold
// a MeshStateView, which reads. Besides the mesh the state memoises what can
// be derived from it and is worth computing once per state, behind one
// explicit cache API (the const methods under "memo" below, on `mutable`
// members): the candidate counts of the front quads (for the look-ahead and
// the front heuristics), the corners' needs (FrontVertexBound), a
// reduction Z2Homology hands to the fold, and scratch memory. None of it
// changes what the mesh says; the fold keeps it consistent.
#pragma once

#include <array>
#include <cstdint>

#include <gecode/kernel.hh>

#include "state/arena.hpp"
#include "state/glue_candidates.hpp"
#include "state/partial_mesh.hpp"
#include "mesh/types.hpp"

namespace hexcp::prop {

/// An Arena on a space's memory.
class SpaceArena : public Arena {
 public:
  explicit SpaceArena(Gecode::Space& home) : home_(home) {}
  void* allocate(std::size_t bytes) override { return home_.ralloc(bytes ? bytes : 1); }
  void release(void* p, std::size_t bytes) override { home_.rfree(p, bytes ? bytes : 1); }

 private:
  Gecode::Space& home_;
};

/// The labels of v0..v3 of a glued hexahedron.
using Glued = std::array<int, 4>;
/// Rows of labels that v4..v7 cannot take: 4 rows of mesh.words() words.
using GluedRows = bits::Word*;

/// What the rules rule out for the free vertices of a hexahedron glued on
/// g = v0..v3, before it exists: the model's enabled rules' `glued`
/// functions (model/hex_space.cpp), read when the free vertices are created.
class GluedRules {
 public:
  virtual ~GluedRules() = default;
  /// ORs the forbidden labels of v4..v7 into `forb` (4 rows of m.words()
  /// words).
  virtual void glued(const PartialMesh& m, const Glued& g, GluedRows forb) const = 0;
};

class MeshState : public Gecode::LocalObject {
 public:
  /// Copies of states made by this process so far, and their bytes (the
  /// used part, PartialMesh::bytes_used): what a clone of a space copies
  /// besides Gecode's own actors and variables.
  struct CopyCount {
    std::uint64_t copies = 0, bytes = 0;
  };
  static CopyCount copies();

  /// The boundary of pb alone; *ok is false if a kept part already fails
  /// on the boundary (PartialMesh::init).
  MeshState(Gecode::Home home, const Problem& pb, PartialMesh::Parts parts, bool* ok);
  MeshState(Gecode::Space& home, MeshState& o);
  Gecode::Actor* copy(Gecode::Space& home) override;
  std::size_t dispose(Gecode::Space& home) override;

  const PartialMesh& mesh() const { return mesh_; }
  /// Folds a complete hexahedron in (PartialMesh::add_hex); through
  /// MeshStateHandle::fold only.
  bool add_hex(Gecode::Space& home, const Hex& h);

  // ---- memo: derived from the mesh, computed on demand ----

  /// For each open front record, the fewest candidates among the four free
  /// vertices of a hexahedron glued to it, by the pair relations
  /// (state/glue_candidates.hpp); computed once per state (copies keep them).
  const GlueScore* front_scores(Gecode::Space& home) const;
  /// The sum over the front's labels of the hexahedra each still needs
  /// (state/front_corners.hpp, for FrontVertexBound): computed at the root
  /// if the parts ask for it (PartialMesh::Parts::needs: the model asks
  /// where H is the limit), else at the first call (which every
  /// recomputation from an older copy repeats); then kept up to date by
  /// add_hex at the new hexahedron's corners (copies keep it).
  long front_need(Gecode::Space& home) const;
  /// Scratch words for a rule's computation (valid until the next call).
  bits::Word* scratch(Gecode::Space& home, std::size_t words) const;
  /// Z2Homology's reduction of the new quads of the complete hexahedron
  /// number `hex` with labels h: add_hex(h) then appends it instead of
  /// reducing those quads again (not copied with the state).
  void keep_reduction(Gecode::Space& home, int hex, const Hex& h, const Z2Reduction& r) const;

  /// Where the rules of a new hexahedron are posted from: `home` as seen
  /// from this space's RulePostAnchor, if there is one. A propagator posted
  /// from a plain Home gets a new entry in Gecode's global propagator
  /// information (AFC), shared by all spaces of a search and never freed:
  /// about 40 bytes per node for rules posted at every node. Posted from
  /// another propagator, it shares that one's entry.
  Gecode::Home post_home(Gecode::Space& home) const {
    return anchor_ ? Gecode::Home(home)(*anchor_) : Gecode::Home(home);
  }
  void set_anchor(Gecode::Propagator* p) { anchor_ = p; }

 private:
  Gecode::Propagator* anchor_ = nullptr;  ///< not copied: the anchor's copy sets it
  PartialMesh mesh_;
  // The memo (see above): a function of mesh_ wherever it is set.
  mutable Store<GlueScore> scores_;  ///< per front record (closed ones: anything)
  mutable bool scored_ = false;
  mutable Store<std::uint16_t> need_;  ///< per label, while needed_
  mutable long need_sum_ = 0;
  mutable bool needed_ = false;
  mutable Store<bits::Word> scratch_;
  mutable Z2Reduction kept_;
  mutable Store<bits::Word> kept_rows_;
  mutable int kept_for_ = -1;  ///< the hexahedron kept_ belongs to (-1: none)
  mutable Hex kept_hex_{};
};

/// What the rules hold: the space's state, read-only (and its memo).
class MeshStateView : public Gecode::LocalHandle {
 public:
  MeshStateView() = default;
  explicit MeshStateView(MeshState* s) : LocalHandle(s) {}
  const MeshState& state() const { return *static_cast<const MeshState*>(object()); }
  const PartialMesh& mesh() const { return state().mesh(); }
  void update(Gecode::Space& home, MeshStateView& h) { LocalHandle::update(home, h); }
};

/// What the brancher and the space hold: the view, and the fold.
class MeshStateHandle : public MeshStateView {
 public:
  MeshStateHandle() = default;
  explicit MeshStateHandle(MeshState* s) : MeshStateView(s) {}
  /// Folds a complete hexahedron into the state (MeshState::add_hex); false
  /// if it contradicts the partial mesh.
  bool fold(Gecode::Space& home, const Hex& h) { return writable().add_hex(home, h); }
  /// The fold's invariant: afterwards the state holds hexahedra 0..k, h as
  /// hexahedron k. Folds h if the state holds exactly k hexahedra, does
  /// nothing if it holds more (k was folded already); false if h
  /// contradicts the partial mesh, or hexahedron k - 1 is missing. Called,
  /// once hexahedron k is complete, by its fold propagator
  /// (branchers/fold_hex.hpp) and by the glue commit of hexahedron k + 1 (a
  /// replayed path commits without propagating in between).
  bool ensure_folded(Gecode::Space& home, int k, const Hex& h) {
    const int n = mesh().num_hexes();
    return n > k || (n == k && fold(home, h));
  }
  /// Where the rules of a new hexahedron are posted from (MeshState::post_home).
  Gecode::Home post_home(Gecode::Space& home) const { return state().post_home(home); }

 private:
  friend class RulePostAnchor;
  MeshState& writable() { return *static_cast<MeshState*>(object()); }
};

/// A propagator that never runs (no subscriptions, never scheduled), kept in
/// every space for the whole search so that the rules posted at each node
/// share its entry of Gecode's propagator information (MeshState::post_home).
class RulePostAnchor : public Gecode::Propagator {
 public:
  static void post(Gecode::Home home, const MeshStateHandle& s) { (void)new (home) RulePostAnchor(home, s); }
  Gecode::Propagator* copy(Gecode::Space& home) override { return new (home) RulePostAnchor(home, *this); }
  Gecode::ExecStatus propagate(Gecode::Space&, const Gecode::ModEventDelta&) override { return Gecode::ES_FIX; }
  Gecode::PropCost cost(const Gecode::Space&, const Gecode::ModEventDelta&) const override {
    return Gecode::PropCost::unary(Gecode::PropCost::LO);
  }
  void reschedule(Gecode::Space&) override {}

 private:
  MeshStateHandle state_;
  RulePostAnchor(Gecode::Home home, const MeshStateHandle& s) : Propagator(home), state_(s) {
    state_.writable().set_anchor(this);
  }
  RulePostAnchor(Gecode::Space& home, RulePostAnchor& p) : Propagator(home, p) {
    state_.update(home, p.state_);
    state_.writable().set_anchor(this);
  }
};

}  // namespace hexcp::prop
