// hexcp — propagators: Manifold.
#include "propagators/manifold.hpp"

#include <algorithm>
#include <vector>

#include "mesh/hex_pattern.hpp"
#include "mesh/links.hpp"
#include "propagators/bit_ranges.hpp"

using namespace Gecode;

namespace hexcp::prop {

void Manifold::closed_labels(const PartialMesh& m, bits::Word* out) {
  // Without value precedence, labels below labels_used() need not be in the
  // mesh: an interior label is in it iff it has an edge.
  const int w = m.words();
  bits::Word e[bits::words_for(Problem::max_labels)];
  for (int v = 0; v < m.labels_used(); ++v) {
    if (m.front().touches(v)) continue;
    if (v >= m.nb()) {
      bits::clear(e, w);
      m.relations().edges_into(e, v);
      if (std::all_of(e, e + w, [](bits::Word x) { return x == 0; })) continue;
    }
    bits::set(out, v);
  }
}

void Manifold::closed_edges(const PartialMesh& m, int a, bits::Word* out) {
  const int w = m.words();
  bits::Word open[bits::words_for(Problem::max_labels)];
  bits::clear(open, w);
  m.front().for_each_around(a, [&](int r, int i) {
    bits::set(open, m.front()[r].v[(i + 1) & 3]);
    bits::set(open, m.front()[r].v[(i + 3) & 3]);
  });
  bits::Word edges[bits::words_for(Problem::max_labels)];
  bits::clear(edges, w);
  m.relations().edges_into(edges, a);
  for (int k = 0; k < w; ++k) out[k] |= edges[k] & ~open[k];
}

void Manifold::glued(const PartialMesh& m, const Glued& g, GluedRows forb) {
  const int w = m.words();
  bits::Word closed[bits::words_for(Problem::max_labels)];
  bits::clear(closed, w);
  closed_labels(m, closed);
  for (int j = 0; j < 4; ++j) {
    bits::Word* row = forb + static_cast<std::size_t>(j) * w;
    bits::or_into(row, closed, w);
    closed_edges(m, g[j], row);  // v(j+4) is joined to v(j)
  }
}

ExecStatus Manifold::post(Home home, const HexVars& x, const MeshStateView& s, int hex) {
  (void)new (home) Manifold(home, x, s, hex);
  return ES_OK;
}

Propagator* Manifold::copy(Space& home) { return new (home) Manifold(home, *this); }

ExecStatus Manifold::filter(Space& home) {
  const PartialMesh& m = mesh();
  const int w = m.words();
  for (unsigned fresh = fixed_mask() & ~done_; fresh; fresh = fixed_mask() & ~done_) {
    done_ |= fresh;
    for (int i = 0; i < 8; ++i) {
      if (!(fresh >> i & 1u)) continue;
      bits::Word closed[bits::words_for(Problem::max_labels)];
      bits::clear(closed, w);
      closed_edges(m, x_[i].val(), closed);
      for (auto [a, b] : cube::edges) {
        if (a != i && b != i) continue;
        const int j = a == i ? b : a;
        if (x_[j].assigned()) {
          if (bits::test(closed, x_[j].val())) return ES_FAILED;
          continue;
        }
        BitRanges it(closed, m.label_limit());
        if (me_failed(x_[j].minus_r(home, it, false))) return ES_FAILED;
      }
    }
  }
  return ES_FIX;
}

namespace {

/// Per vertex position of h, the faces at it that lie on open quads (bits
/// of a 6-bit face mask), and the open quads around it; a vertex closes if
/// all 3 of its faces are on open quads and there are no others.
struct Closing {
  unsigned vertices = 0;  ///< positions whose vertex closes
  unsigned edges = 0;     ///< cube edges (index into cube::edges) that close
};

Closing closing(const PartialMesh& m, const Hex& h) {
  unsigned on_front = 0;
  for (int f = 0; f < 6; ++f)
    if (m.front().find(h[cube::faces[f][0]], h[cube::faces[f][2]]) >= 0) on_front |= 1u << f;
  auto faces_at = [](int a, int b) {
    unsigned s = 0;
    for (int f = 0; f < 6; ++f) {
      const auto& q = cube::faces[f];
      if (std::find(q.begin(), q.end(), a) != q.end() && std::find(q.begin(), q.end(), b) != q.end())
        s |= 1u << f;
    }
    return s;
  };
  Closing c;
  for (int i = 0; i < 8; ++i) {
    const unsigned at = faces_at(i, i);
    if ((on_front & at) != at) continue;
    int open = 0;
    m.front().for_each_around(h[i], [&](int, int) { ++open; });
    if (open == 3) c.vertices |= 1u << i;
  }
  for (int e = 0; e < 12; ++e) {
    const auto [a, b] = cube::edges[e];
    const unsigned at = faces_at(a, b);
    if ((on_front & at) != at) continue;
    int open = 0;
    m.front().for_each_around(h[a], [&](int r, int i) {
      const auto& q = m.front()[r].v;
      open += q[(i + 1) & 3] == h[b] || q[(i + 3) & 3] == h[b];
    });
    if (open == 2) c.edges |= 1u << e;
  }
  return c;
}

}  // namespace

bool Manifold::closes_pinch(const PartialMesh& m, const Hex& h) {
  const Closing c = closing(m, h);
  if (!c.vertices && !c.edges) return false;
  thread_local std::vector<Hex> all;  // reused: no allocation per node
  all.clear();
  for (int k = 0; k < m.num_hexes(); ++k) all.push_back(m.hex(k));
  all.push_back(h);
  for (int e = 0; e < 12; ++e)
    if (c.edges >> e & 1u && edge_fan_components(all, h[cube::edges[e][0]], h[cube::edges[e][1]]) != 1)
      return true;
  for (int i = 0; i < 8; ++i)
    if (c.vertices >> i & 1u && vertex_pinched(all, h[i], m.nb())) return true;
  return false;
}

ExecStatus Manifold::check_complete(Space&) { return closes_pinch(mesh(), labels()) ? ES_FAILED : ES_OK; }

}  // namespace hexcp::prop
