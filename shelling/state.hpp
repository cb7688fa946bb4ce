// hexcp — shelling: the state of a shelling search (thesis, Algorithm 4):
// the region still to fill, bounded by a surface, and the partial mesh
// around it.
//
// The surface starts as the target boundary (oriented away from the
// region, labels 0..nb-1) and each flip replaces its glued quads by the new
// faces of the hexahedron inserted. The partial mesh keeps the pair
// relations of the exhaustive model (E, D_Q, D_H of the boundary and the
// hexahedra; mesh/pair_relations.hpp) and, for dominance detection, the
// hexahedra around each quad. push/pop make and undo one flip: the
// relations through an undo log of the rows of the hexahedron's 8 labels
// (the only rows adding it changes), the surface and its half-edge graph
// per depth. New vertices take labels above every label used (capacity
// bounds them: 2 * n * ceil(n/64) words of relations).
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <unordered_map>
#include <vector>

#include "mesh/pair_relations.hpp"
#include "shelling/flips.hpp"

namespace hexcp::shell {

/// A quad as a vertex set (sorted labels, 16 bits each).
using hexcp::quad_key;  // mesh/types.hpp

class ShellState {
 public:
  /// Nothing meshed yet: the surface is `boundary` (labels 0..nb-1).
  /// Without `index_quads`, for_each_hex_with finds nothing (and push and
  /// pop are cheaper).
  ShellState(const std::vector<Quad>& boundary, int nb, int capacity, bool index_quads = true);
  /// The state once `hexes` (part of a partial mesh of `boundary`) are in:
  /// the surface is the boundary and the hexahedra's faces, each quad met
  /// twice removed. The hexahedra need not have been inserted in a valid
  /// order.
  ShellState(const std::vector<Quad>& boundary, int nb, int capacity,
             const std::vector<Hex>& hexes);

  /// Before the first push: pairs of boundary labels (u, w, kind) that
  /// hexahedra outside the boundary relate (a cavity's context,
  /// simplify/cavity.hpp): each that is not one of the boundary's own edges
  /// or quad diagonals is made an interior diagonal, which no flip may then
  /// relate (compatible() refuses it), as Problem's context constructor does
  /// for the exhaustive model.
  void add_context(const std::vector<std::array<int, 3>>& pairs);

  const std::vector<Quad>& surface() const { return surfaces_[depth()]; }
  /// The half-edge graph of surface(), built once per node; the
  /// reference stays valid while this node is on the path.
  const sym::QuadGraph& graph();
  const PairRelations& relations() const { return rel_; }
  const std::vector<Hex>& hexes() const { return hexes_; }
  int depth() const { return static_cast<int>(hexes_.size()) - base_hexes_; }
  int num_boundary_vertices() const { return nb_; }
  int next_label() const { return next_label_; }
  int capacity() const { return capacity_; }
  /// Vertices not on the boundary that the partial mesh uses.
  int interior_vertices() const { return interior_; }
  /// Whether label v is in the partial complex (the boundary or a hexahedron).
  bool used(int v) const { return v < capacity_ && used_[v]; }
  /// Whether a flip with f.fresh new vertices fits within the capacity.
  bool room_for(const Flip& f) const { return next_label_ + f.fresh <= capacity_; }

  /// Inserts f's hexahedron (f found on graph(); its new labels unused and
  /// below capacity()).
  void push(const Flip& f);
  void pop();
  /// Pops back to depth d.
  void pop_to(int d) {
    while (depth() > d) pop();
  }

  /// Calls fn(index of hexahedron) for each hexahedron holding the quad
  /// with vertex set `key`.
  template <class Fn>
  void for_each_hex_with(std::uint64_t key, Fn&& fn) const {
    auto it = hexes_of_quad_.find(key);
    if (it == hexes_of_quad_.end()) return;
    for (int h : it->second)
      if (h >= 0) fn(h);
  }

 private:
  int nb_, capacity_, next_label_, interior_ = 0, base_hexes_ = 0;
  bool index_quads_ = true;
  int w_;  // words per row of relations
  std::vector<bits::Word> rel_mem_;
  PairRelations rel_;
  std::vector<Hex> hexes_;
  // Deques: growing them keeps references to the graphs of shallower nodes
  // valid (callers hold graph() across push and pop).
  std::deque<std::vector<Quad>> surfaces_;
  std::deque<sym::QuadGraph> graphs_;
  std::vector<char> graph_built_, used_;
  struct Undo {
    std::size_t rows;    // size of the row log before the flip
    int next_label, interior, fresh_from;
  };
  std::vector<Undo> undo_;
  std::vector<bits::Word> row_log_;           // rows of each hexahedron's labels before it
  std::vector<int> fresh_log_;                // labels marked used
  std::unordered_map<std::uint64_t, std::array<int, 2>> hexes_of_quad_;
  void add_hex(const Hex& h);
  bits::Word* rows_of(int v);  // the relation rows of label v
  void index_hex(int index, bool add);
  void mark_used(int v);
};

}  // namespace hexcp::shell
