// hexcp — symmetry: canonical codes of quad surfaces.
#include "symmetry/canonical_code.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace hexcp::sym {

void Canonizer::starting_darts(const QuadGraph& g) {
  const int nv = g.num_vertices(), nh = g.num_half_edges();
  inv_.assign(nv, 0);
  for (int h = 0; h < nh; ++h) {
    const std::uint64_t d = g.degree(g.origin(QuadGraph::next(h)));
    inv_[g.origin(h)] += d * d;
  }
  std::uint64_t top = 0;
  for (int v = 0; v < nv; ++v) {
    inv_[v] += static_cast<std::uint64_t>(g.degree(v)) << 32;
    top = std::max(top, inv_[v]);
  }
  // Darts starting at a vertex of the largest invariant, the best tuple kept.
  darts_.clear();
  std::uint64_t best[4] = {0, 0, 0, 0};
  for (int v = 0; v < nv; ++v) {
    if (inv_[v] != top) continue;
    const int h0 = g.out_edge(v);
    int h = h0;
    do {
      for (int mir = 0; mir < 2; ++mir) {
        const int d = QuadGraph::dart(h, mir);
        std::uint64_t t[4];
        for (int k = 0; k < 4; ++k) t[k] = inv_[g.corner(d, k)];
        const int c = std::lexicographical_compare(best, best + 4, t, t + 4)   ? 1
                      : std::lexicographical_compare(t, t + 4, best, best + 4) ? -1
                                                                               : 0;
        if (c > 0) darts_.clear(), std::copy(t, t + 4, best);
        if (c >= 0) darts_.push_back(d);
      }
      h = g.around(h);
    } while (h != h0);
  }
}

bool Canonizer::run(const QuadGraph& g, int d0, std::uint8_t* best, bool have_best) {
  // cmp: 0 while equal to best so far, -1 once smaller. Labels and seen
  // quads are valid when stamped with this run's stamp (no clearing).
  if (++stamp_ == 0) {  // wrapped: clear the stamps once
    std::fill(label_stamp_.begin(), label_stamp_.end(), 0u);
    std::fill(seen_.begin(), seen_.end(), 0u);
    stamp_ = 1;
  }
  const unsigned stamp = stamp_;
  const int* corner = g.origins();
  int* label = label_.data();
  unsigned *lstamp = label_stamp_.data(), *seen = seen_.data();
  int* queue = queue_.data();
  std::uint8_t* buf = buf_.data();
  int cmp = have_best ? 0 : -1, pos = 0, next = 4;
  for (int k = 0; k < 4; ++k) {
    const int v = corner[QuadGraph::corner_edge(d0, k)];
    label[v] = k;
    lstamp[v] = stamp;
  }
  seen[QuadGraph::quad_of(QuadGraph::half_edge_of(d0))] = stamp;
  queue[0] = d0;
  for (int head = 0, tail = 1; head < tail; ++head) {
    const int d = queue[head];
    for (int k = 0; k < 4; ++k) {
      const int n = g.neighbour(d, k);
      const int q = n >> 3;  // quad_of(half_edge_of(n))
      if (seen[q] == stamp) continue;
      seen[q] = stamp;
      queue[tail++] = n;
      for (int t = 2; t < 4; ++t) {
        const int v = corner[QuadGraph::corner_edge(n, t)];
        if (lstamp[v] != stamp) lstamp[v] = stamp, label[v] = next++;
        const auto byte = static_cast<std::uint8_t>(label[v]);
        if (cmp == 0) {
          if (byte > best[pos]) return false;
          if (byte < best[pos]) cmp = -1;
        }
        buf[pos++] = byte;
      }
    }
  }
  if (cmp < 0) std::memcpy(best, buf, buf_.size());
  return cmp < 0;
}

int Canonizer::canonical(const QuadGraph& g, std::uint8_t* code, std::vector<int>* canon) {
  if (g.num_vertices() > max_vertices)
    throw std::length_error("canonical code: more than 255 vertices");
  starting_darts(g);
  if (static_cast<int>(label_.size()) < g.num_vertices()) {
    label_.resize(g.num_vertices());
    label_stamp_.resize(g.num_vertices(), 0);
  }
  if (static_cast<int>(seen_.size()) < g.num_quads()) {
    seen_.resize(g.num_quads(), 0u);
    queue_.resize(g.num_quads());
  }
  buf_.resize(code_size(g.num_quads()));
  bool have = false;
  for (int d : darts_) {
    if (run(g, d, code, have)) {
      have = true;
      if (canon) canon->assign(label_.begin(), label_.begin() + g.num_vertices());
    }
  }
  return static_cast<int>(darts_.size());
}

bool decode_code(const std::uint8_t* code, int nq, std::vector<Quad>& quads, int* num_vertices) {
  quads.assign(1, Quad{0, 1, 2, 3});
  if (nq < 1) return false;
  int next = 4, pos = 0;
  const int end = 2 * (nq - 1);
  // Directed edges of the quads decoded so far: (a, b) -> present.
  std::vector<std::vector<int>> out(4);
  auto has = [&](int a, int b) {
    return a < static_cast<int>(out.size()) &&
           std::find(out[a].begin(), out[a].end(), b) != out[a].end();
  };
  auto add = [&](const Quad& q) {
    for (int i = 0; i < 4; ++i) {
      if (has(q[i], q[(i + 1) & 3])) return false;
      out[q[i]].push_back(q[(i + 1) & 3]);
    }
    return true;
  };
  add(quads[0]);
  for (std::size_t head = 0; head < quads.size(); ++head) {
    for (int k = 0; k < 4; ++k) {
      const Quad c = quads[head];
      const int a = c[k], b = c[(k + 1) & 3];
      if (has(b, a)) continue;
      if (pos + 2 > end) return false;
      int xy[2];
      for (int t = 0; t < 2; ++t) {
        xy[t] = code[pos++];
        if (xy[t] > next) return false;
        if (xy[t] == next) ++next, out.emplace_back();
      }
      const Quad n{b, a, xy[0], xy[1]};
      if (n[2] == n[3] || n[2] == a || n[2] == b || n[3] == a || n[3] == b || !add(n)) return false;
      quads.push_back(n);
    }
  }
  if (pos != end || static_cast<int>(quads.size()) != nq) return false;
  for (int a = 0; a < next; ++a)
    for (int b : out[a])
      if (!has(b, a)) return false;  // an edge with one quad
  *num_vertices = next;
  return true;
}

}  // namespace hexcp::sym
