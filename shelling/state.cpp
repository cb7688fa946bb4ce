// hexcp — shelling: the state of a shelling search.
#include "shelling/state.hpp"

#include <algorithm>
#include <stdexcept>

#include "mesh/hex_pattern.hpp"

namespace hexcp::shell {

ShellState::ShellState(const std::vector<Quad>& boundary, int nb, int capacity, bool index_quads)
    : nb_(nb),
      capacity_(std::max(capacity, nb)),
      next_label_(nb),
      index_quads_(index_quads),
      w_(bits::words_for(capacity_)),
      rel_mem_(PairRelations::size_words(capacity_, w_)),
      rel_(rel_mem_.data(), capacity_, w_) {
  if (capacity_ > 65535) throw std::length_error("shelling: more than 65535 vertex labels");
  rel_.init(boundary);
  used_.assign(capacity_, 0);
  std::fill(used_.begin(), used_.begin() + nb, 1);
  surfaces_.assign(1, boundary);
  graphs_.resize(1);
  graph_built_.assign(1, 0);
}

void ShellState::add_context(const std::vector<std::array<int, 3>>& pairs) {
  if (!hexes_.empty()) throw std::logic_error("ShellState::add_context after a flip");
  for (const auto& [u, w, kind] : pairs) {
    if (u < 0 || w < 0 || u >= nb_ || w >= nb_ || u == w)
      throw std::invalid_argument("ShellState::add_context: not a pair of boundary labels");
    if (rel_.has(PairRelationsView::E, u, w) || rel_.has(PairRelationsView::DQ, u, w)) continue;
    rel_.add_pair(PairRelationsView::DH, u, w);
  }
}

ShellState::ShellState(const std::vector<Quad>& boundary, int nb, int capacity,
                       const std::vector<Hex>& hexes)
    : ShellState(boundary, nb, capacity) {
  // Each quad met an odd number of times stays: the boundary's as they are,
  // the hexahedra's faces reversed (seen from the region left).
  std::unordered_map<std::uint64_t, int> count;
  for (const Quad& q : boundary) ++count[quad_key(q)];
  std::vector<Quad> faces;
  for (const Hex& h : hexes) {
    for (const auto& f : cube::faces) {
      faces.push_back({h[f[3]], h[f[2]], h[f[1]], h[f[0]]});
      ++count[quad_key(faces.back())];
    }
    add_hex(h);
    for (int v : h) mark_used(v);
  }
  std::vector<Quad> surface;
  for (const Quad& q : boundary)
    if (count[quad_key(q)] % 2) surface.push_back(q);
  for (const Quad& q : faces)
    if (count[quad_key(q)] % 2) surface.push_back(q);
  surfaces_[0] = surface;
  base_hexes_ = static_cast<int>(hexes.size());
}

const sym::QuadGraph& ShellState::graph() {
  const int d = depth();
  if (!graph_built_[d]) {
    graphs_[d].build(surfaces_[d]);
    graph_built_[d] = 1;
  }
  return graphs_[d];
}

void ShellState::mark_used(int v) {
  if (v >= capacity_) throw std::length_error("shelling: a vertex label beyond the capacity");
  if (!used_[v]) {
    used_[v] = 1;
    fresh_log_.push_back(v);
    if (v >= nb_) ++interior_;
    next_label_ = std::max(next_label_, v + 1);
  }
}

bits::Word* ShellState::rows_of(int v) {
  return rel_mem_.data() + PairRelations::size_words(v, w_);
}

void ShellState::add_hex(const Hex& h) {
  // Adding h changes the rows of its 8 labels only: they are saved first.
  const std::size_t per_label = PairRelations::size_words(1, w_);
  for (int v : h) row_log_.insert(row_log_.end(), rows_of(v), rows_of(v) + per_label);
  rel_.add_hex(h);
  hexes_.push_back(h);
  index_hex(static_cast<int>(hexes_.size()) - 1, true);
}

void ShellState::index_hex(int index, bool add) {
  if (!index_quads_) return;
  const Hex& h = hexes_[index];
  for (const auto& f : cube::faces) {
    auto& slot = hexes_of_quad_
                     .try_emplace(quad_key(h[f[0]], h[f[1]], h[f[2]], h[f[3]]),
                                  std::array<int, 2>{-1, -1})
                     .first->second;
    if (add) {
      if (slot[0] < 0 || slot[0] == index) slot[0] = index;
      else slot[1] = index;
    } else {
      for (int& s : slot)
        if (s == index) s = -1;
    }
  }
}

void ShellState::push(const Flip& f) {
  const int d = depth();
  undo_.push_back({row_log_.size(), next_label_, interior_, static_cast<int>(fresh_log_.size())});
  if (static_cast<int>(surfaces_.size()) <= d + 1) {
    surfaces_.emplace_back();
    graphs_.emplace_back();
    graph_built_.push_back(0);
  }
  apply_flip(graph(), f, surfaces_[d + 1]);
  graph_built_[d + 1] = 0;
  for (int v : f.hex) mark_used(v);
  add_hex(f.hex);
}

void ShellState::pop() {
  const Undo u = undo_.back();
  undo_.pop_back();
  index_hex(static_cast<int>(hexes_.size()) - 1, false);
  const std::size_t per_label = PairRelations::size_words(1, w_);
  const bits::Word* saved = row_log_.data() + u.rows;
  for (int v : hexes_.back()) {
    bits::copy(rows_of(v), saved, static_cast<int>(per_label));
    saved += per_label;
  }
  row_log_.resize(u.rows);
  hexes_.pop_back();
  for (std::size_t i = u.fresh_from; i < fresh_log_.size(); ++i) used_[fresh_log_[i]] = 0;
  fresh_log_.resize(u.fresh_from);
  next_label_ = u.next_label;
  interior_ = u.interior;
}

}  // namespace hexcp::shell
