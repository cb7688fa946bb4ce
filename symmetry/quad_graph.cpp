// hexcp — symmetry: half-edges of a closed quad surface.
#include "symmetry/quad_graph.hpp"

#include <algorithm>

namespace hexcp::sym {

int QuadGraph::local(int lbl) const {
  return lbl >= 0 && lbl < static_cast<int>(local_of_.size()) ? local_of_[lbl] : -1;
}

int QuadGraph::half_edge(int a, int b) const {
  const int nv = num_vertices();
  if (a < 0 || b < 0 || a >= nv || b >= nv) return -1;
  if (nv <= small) return dense_[a * small + b] - 1;
  for (int k = out_begin_[a]; k < out_begin_[a + 1]; ++k)
    if (out_end_[k] == b) return out_list_[k];
  return -1;
}

void QuadGraph::clear_dense() {
  if (dense_.empty()) dense_.assign(small * small, 0);
  if (num_vertices() > small) return;
  for (int h = 0; h < 4 * nq_; ++h) dense_[corner_[h] * small + corner_[next(h)]] = 0;
}

bool QuadGraph::build(const Quad* quads, int nq) {
  clear_dense();
  nq_ = 0;
  label_.clear();
  int max_label = -1;
  for (int q = 0; q < nq; ++q)
    for (int v : quads[q]) {
      if (v < 0) return false;
      max_label = std::max(max_label, v);
    }
  local_of_.assign(static_cast<std::size_t>(max_label + 1), -1);
  corner_.resize(4 * static_cast<std::size_t>(nq));
  for (int q = 0; q < nq; ++q)
    for (int i = 0; i < 4; ++i) {
      int& loc = local_of_[quads[q][i]];
      if (loc < 0) {
        loc = static_cast<int>(label_.size());
        label_.push_back(quads[q][i]);
      }
      corner_[4 * q + i] = loc;
    }
  nq_ = nq;
  const int nv = num_vertices();
  degree_.assign(nv, 0);
  out_.resize(nv);
  for (int h = 0; h < 4 * nq; ++h) {
    ++degree_[corner_[h]];
    out_[corner_[h]] = h;
  }
  if (!(nv <= small ? link_twins_small() : link_twins_large())) {
    if (nv <= small) clear_dense();
    nq_ = 0;
    label_.clear();
    return false;
  }
  return true;
}

bool QuadGraph::link_twins_small() {
  const int nh = 4 * nq_;
  for (int h = 0; h < nh; ++h) {
    std::int16_t& slot = dense_[corner_[h] * small + corner_[next(h)]];
    if (slot || corner_[h] == corner_[next(h)]) {
      // A directed edge twice: undo what was set so far.
      for (int k = 0; k < h; ++k) dense_[corner_[k] * small + corner_[next(k)]] = 0;
      nq_ = 0;
      return false;
    }
    slot = static_cast<std::int16_t>(h + 1);
  }
  twin_.resize(nh);
  for (int h = 0; h < nh; ++h) {
    twin_[h] = dense_[corner_[next(h)] * small + corner_[h]] - 1;
    if (twin_[h] < 0) return false;  // an edge with one quad: not closed
  }
  return true;
}

bool QuadGraph::link_twins_large() {
  // The twin of a -> b is the half-edge leaving b towards a; a directed
  // edge listed twice (or a missing reverse) shows as twin(twin(h)) != h.
  const int nv = num_vertices(), nh = 4 * nq_;
  out_begin_.assign(nv + 1, 0);
  for (int h = 0; h < nh; ++h) ++out_begin_[corner_[h] + 1];
  for (int v = 0; v < nv; ++v) out_begin_[v + 1] += out_begin_[v];
  out_list_.resize(nh);
  fill_.assign(out_begin_.begin(), out_begin_.end() - 1);
  for (int h = 0; h < nh; ++h) out_list_[fill_[corner_[h]]++] = h;
  out_end_.resize(nh);
  for (int k = 0; k < nh; ++k) out_end_[k] = corner_[next(out_list_[k])];
  twin_.resize(nh);
  for (int h = 0; h < nh; ++h) {
    const int a = corner_[h], b = corner_[next(h)];
    int found = -1;
    for (int k = out_begin_[b]; k < out_begin_[b + 1]; ++k)
      if (out_end_[k] == a) {
        found = out_list_[k];
        break;
      }
    if (found < 0 || a == b) return false;
    twin_[h] = found;
  }
  for (int h = 0; h < nh; ++h)
    if (twin_[twin_[h]] != h) return false;
  return true;
}

}  // namespace hexcp::sym
