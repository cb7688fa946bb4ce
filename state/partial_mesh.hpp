// hexcp — mesh core: PartialMesh, the state of a partial mesh in the
// exhaustive search (thesis 4.1): the boundary plus the hexahedra committed
// so far, as every rule of the model and the front brancher read it.
//
// One state, sized by the partial mesh rather than by the limits:
//  - the labels in use, 0..f-1 (boundary 0..nb-1, then interior labels in
//    order of first use), and for each label plus the next few fresh ones
//    its rows of the pair relations E, D_Q, D_H (mesh/pair_relations.hpp);
//  - the front: the open quads with their wanted cycles, and the rows O of
//    open-quad diagonal partners (state/front.hpp);
//  - the committed hexahedra, 8 labels each;
//  - if kept, the colour classes (state/colour_classes.hpp) and the Z2
//    2-cycle basis (state/z2_cycles.hpp).
// add_hex() folds a complete hexahedron in. A copy (copy_from) takes only
// what is used plus room for one more hexahedron, from an Arena: in the
// model that is the Gecode space's memory, so that one state is copied per
// clone and freed with its space.
//
// Fresh labels. With value precedence (the default) the labels in use are
// always 0..f-1 and a new hexahedron can only take labels below f + 4, so
// rows exist for labels below min(n, f + 4), those from f on empty; without
// it (a measurement mode that enumerates every labelling) any unused label
// can appear, and rows exist for all n labels of the universe.
#pragma once

#include <cstdint>

#include "state/arena.hpp"
#include "state/colour_classes.hpp"
#include "state/front.hpp"
#include "mesh/pair_relations.hpp"
#include "mesh/problem.hpp"
#include "state/z2_cycles.hpp"

namespace hexcp {

class PartialMesh {
 public:
  struct Parts {
    bool colours = false;     ///< keep the colour classes (Bipartite)
    bool cycles = false;      ///< keep the 2-cycle basis (Z2Homology)
    bool precedence = true;   ///< interior labels are used in order
    /// The corners' needs are kept from the root (FrontVertexBound; read by
    /// the space's state, state/mesh_state.hpp, not by PartialMesh).
    bool needs = false;
  };

  /// The boundary of `pb` alone. False if a part kept already fails on the
  /// boundary (an odd 2-cycle, or a boundary that is not bipartite).
  bool init(Arena& a, const Problem& pb, Parts parts);
  /// A copy of o, with room for one more hexahedron.
  void copy_from(Arena& a, const PartialMesh& o);

  const Problem& problem() const { return *pb_; }
  const Parts& parts() const { return parts_; }
  int nb() const { return pb_->nb(); }
  int words() const { return pb_->words(); }
  /// Labels 0..labels_used()-1 may be in use; the next fresh label is
  /// labels_used() (with precedence, exactly those are in use).
  int labels_used() const { return f_; }
  /// Labels a new hexahedron may take: 0..label_limit()-1.
  int label_limit() const { return rows_; }
  int interior_used() const { return f_ - nb(); }

  PairRelationsView relations() const { return PairRelationsView(rel_.data(), rows_, words()); }
  const Front& front() const { return front_; }
  const ColourClasses& colours() const { return colours_; }
  const Z2Cycles& cycles() const { return cycles_; }

  int num_hexes() const { return hexes_.size() / 8; }
  Hex hex(int k) const;
  std::vector<Hex> hexes() const;

  /// Folds the complete hexahedron h in: its 28 pairs join the relations,
  /// each face closes the open quad it lies on or opens a new one, its
  /// labels join the colour classes and its new quads the 2-cycle basis.
  /// False (and the state is then unusable) if h contradicts the partial
  /// mesh: a face on a closed quad, a label out of range, wrong colours, an
  /// odd 2-cycle. The rules check all of this before a hexahedron is
  /// complete, so in the search this never fails.
  /// With `reduction` (the 2-cycle reduction of h's new quads against this
  /// very state, Z2Cycles::closes_odd_cycle), it is appended as it is.
  bool add_hex(Arena& a, const Hex& h, const Z2Reduction* reduction = nullptr);

  /// Bytes of the used part (what a copy takes, without the room).
  std::size_t bytes_used() const;

 private:
  bool fold_faces(Arena& a, const Hex& h, Quad* fresh, int* num_fresh);
  void grow_rows(Arena& a);

  const Problem* pb_ = nullptr;
  Parts parts_;
  int f_ = 0;     ///< labels 0..f_-1 used (or below f_ with gaps, without precedence)
  int rows_ = 0;  ///< rows kept: min(n, f_ + 4), or n without precedence
  Store<bits::Word> rel_;       ///< rows_ x 2 x words() (mesh/pair_relations.hpp)
  Front front_;
  Store<std::int16_t> hexes_;   ///< 8 labels per hexahedron
  ColourClasses colours_;
  Z2Cycles cycles_;
};

}  // namespace hexcp
