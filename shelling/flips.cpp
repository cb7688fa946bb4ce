// hexcp — shelling: quad flips.
#include "shelling/flips.hpp"

#include <algorithm>
#include <bit>

#include "mesh/hex_pattern.hpp"
#include "shelling/cube_tables.hpp"

namespace hexcp::shell {

namespace {

/// A pattern: its glued faces and where it is anchored (corner k0 of face
/// f0 sits at the origin of the anchor half-edge).
struct Spec {
  Pattern pattern;
  unsigned glued;
  int f0, k0;
};

constexpr unsigned bit(int f) { return 1u << f; }

// Face 1 is (4, 5, 6, 7); face 2 (0, 1, 5, 4) meets it along 4-5, face 5
// (3, 0, 4, 7) along 7-4, face 4 (2, 3, 7, 6) along 6-7, face 3 along 5-6.
constexpr Spec specs[num_patterns] = {
    {Pattern::OneFace, bit(1), 1, 0},
    {Pattern::TwoFaces, bit(1) | bit(2), 1, 0},            // anchored on the shared edge 4-5
    {Pattern::Corner, bit(1) | bit(2) | bit(5), 1, 0},     // around vertex 4
    {Pattern::Strip, bit(1) | bit(2) | bit(4), 1, 0},      // face 1 in the middle
    {Pattern::FourFaces, bit(1) | bit(3) | bit(4) | bit(5), 1, 2},  // inner edge 6-7
    {Pattern::FiveFaces, 62u, 1, 0},                       // all but face 0
    {Pattern::Close, 63u, 1, 0},
};

/// Maps the glued faces of `s` into g from half-edge h; fills f.
bool embed(const QuadGraph& g, const Spec& s, int h, int first_fresh, Flip& f) {
  int img[8], he0[6];
  std::fill(img, img + 8, -1);
  std::fill(he0, he0 + 6, -1);
  f.quad.fill(-1);
  auto assign = [&](int face, int e0) {
    const int q = QuadGraph::quad_of(e0);
    for (int o = 0; o < 6; ++o)
      if (he0[o] >= 0 && QuadGraph::quad_of(he0[o]) == q) return false;
    he0[face] = e0;
    f.quad[face] = q;
    for (int t = 0; t < 4; ++t) {
      const int c = cube::faces[face][t], v = g.origin((e0 & ~3) | ((e0 + t) & 3));
      if (img[c] == v) continue;
      if (img[c] >= 0) return false;
      for (int o = 0; o < 8; ++o)
        if (img[o] == v) return false;
      img[c] = v;
    }
    return true;
  };
  if (!assign(s.f0, (h & ~3) | ((h - s.k0) & 3))) return false;
  int queue[6], n = 0;
  queue[n++] = s.f0;
  for (int head = 0; head < n; ++head) {
    const int face = queue[head];
    for (int j = 0; j < 4; ++j) {
      const auto [other, m] = tables.across[face][j];
      if (!(s.glued & bit(other))) continue;
      const int t = g.twin((he0[face] & ~3) | ((he0[face] + j) & 3));
      const int want = (t & ~3) | ((t - m) & 3);
      if (he0[other] >= 0) {
        if (he0[other] != want) return false;
        continue;
      }
      if (!assign(other, want)) return false;
      queue[n++] = other;
    }
  }
  if (n != std::popcount(s.glued)) return false;
  for (int i = 0; i < 8; ++i)
    if (!(tables.vertex_faces[i] & ~s.glued) && g.degree(img[i]) != 3) return false;
  f.glued = static_cast<std::uint8_t>(s.glued);
  f.pattern = s.pattern;
  f.anchor = h;
  f.fresh = 0;
  for (int i = 0; i < 8; ++i) f.hex[i] = img[i] >= 0 ? g.label(img[i]) : first_fresh + f.fresh++;
  return true;
}

void try_anchor(const QuadGraph& g, const Spec& s, int h, int first_fresh, std::vector<Flip>& out) {
  Flip f;
  if (embed(g, s, h, first_fresh, f)) out.push_back(f);
}

bool all_degree_3(const QuadGraph& g, int q) {
  for (int i = 0; i < 4; ++i)
    if (g.degree(g.origin(4 * q + i)) != 3) return false;
  return true;
}

Pattern pattern_of(unsigned glued) {
  switch (std::popcount(glued)) {
    case 1: return Pattern::OneFace;
    case 2: return Pattern::TwoFaces;
    case 3: {
      // Three faces around a vertex, or a row (which holds two opposite faces).
      bool row = false;
      for (int f = 0; f < 6; ++f) row = row || ((glued & bit(f)) && (glued & bit(cube::opposite_face[f])));
      return row ? Pattern::Strip : Pattern::Corner;
    }
    case 4: return Pattern::FourFaces;
    case 5: return Pattern::FiveFaces;
    default: return Pattern::Close;
  }
}

}  // namespace

const char* pattern_name(Pattern p) {
  static const char* names[num_patterns] = {"1 face",  "2 faces", "3 faces around a vertex",
                                            "3 faces in a row", "4 faces", "5 faces", "closing cube"};
  return names[static_cast<int>(p)];
}

bool Flip::old_vertex(int i) const { return tables.vertex_faces[i] & glued; }

void find_flips(const QuadGraph& g, int first_fresh, std::vector<Flip>& out) {
  out.clear();
  const int nq = g.num_quads(), nh = g.num_half_edges();
  for (int q = 0; q < nq; ++q) try_anchor(g, specs[0], 4 * q, first_fresh, out);
  for (int h = 0; h < nh; ++h)
    if (h < g.twin(h)) try_anchor(g, specs[1], h, first_fresh, out);
  for (int v = 0; v < g.num_vertices(); ++v)
    if (g.degree(v) == 3) try_anchor(g, specs[2], g.out_edge(v), first_fresh, out);
  for (int q = 0; q < nq; ++q)
    for (int r = 0; r < 2; ++r) try_anchor(g, specs[3], 4 * q + r, first_fresh, out);
  for (int h = 0; h < nh; ++h)
    if (h < g.twin(h) && g.degree(g.origin(h)) == 3 && g.degree(g.origin(QuadGraph::next(h))) == 3)
      try_anchor(g, specs[4], h, first_fresh, out);
  for (int q = 0; q < nq; ++q)
    if (all_degree_3(g, q)) try_anchor(g, specs[5], 4 * q, first_fresh, out);
  Flip close;
  if (find_closing(g, &close)) out.push_back(close);
}

bool find_closing(const QuadGraph& g, Flip* f) {
  return g.num_quads() == 6 && embed(g, specs[6], 0, 0, *f);
}

bool flip_for_hex(const QuadGraph& g, const Hex& h, const std::function<bool(int)>& is_new,
                  Flip* f) {
  unsigned glued = 0;
  int anchor[6];
  for (int face = 0; face < 6; ++face) {
    int l[4];
    for (int t = 0; t < 4; ++t) l[t] = g.local(h[cube::faces[face][t]]);
    const int e = l[0] < 0 || l[1] < 0 ? -1 : g.half_edge(l[0], l[1]);
    if (e < 0 || g.origin(QuadGraph::next(QuadGraph::next(e))) != l[2] ||
        g.origin(QuadGraph::prev(e)) != l[3])
      continue;
    glued |= bit(face);
    anchor[face] = e;
  }
  if (glued == 63u ? g.num_quads() != 6 : !cube::faces_form_disk(glued)) return false;
  const int f0 = std::countr_zero(glued);
  const Spec s{pattern_of(glued), glued, f0, 0};
  if (!embed(g, s, anchor[f0], 0, *f)) return false;
  for (int i = 0; i < 8; ++i) {
    if (f->old_vertex(i) ? f->hex[i] != h[i] : !is_new(h[i])) return false;
    f->hex[i] = h[i];
  }
  return true;
}

namespace {

/// Whether (a, b) may be a pair of kind k in a new hexahedron: the rule of
/// PairRelations::forbidden_into for one pair (an edge not in D_Q or D_H, a
/// face diagonal not in E or D_H, an interior diagonal in none).
bool pair_allowed(const PairRelations& rel, cube::PairKind k, int a, int b) {
  if (k != cube::PairKind::FaceDiagonal && bits::test(rel.not_edge(a), b)) return false;
  return k == cube::PairKind::Edge || !bits::test(rel.not_face_diagonal(a), b);
}

/// Rules 1 and 2.
bool pairs_and_new_faces_fit(const Flip& f, const PairRelations& rel) {
  for (int i = 0; i < 8; ++i)
    for (int j = i + 1; j < 8; ++j)
      if (f.old_vertex(i) && f.old_vertex(j) && !pair_allowed(rel, cube::kind[i][j], f.hex[i], f.hex[j]))
        return false;
  for (int face = 0; face < 6; ++face) {
    if (f.is_glued(face)) continue;
    const auto& c = cube::faces[face];
    for (int d = 0; d < 2; ++d)
      if (f.old_vertex(c[d]) && f.old_vertex(c[d + 2]) &&
          rel.has(PairRelations::DQ, f.hex[c[d]], f.hex[c[d + 2]]))
        return false;
  }
  return true;
}

/// Calls fn(a, b) for each edge of f's hexahedron outside its glued faces
/// between two old vertices; false as soon as fn does.
template <class Fn>
bool new_edges_between_old(const Flip& f, Fn&& fn) {
  for (int e = 0; e < 12; ++e) {
    const auto [a, b] = cube::edges[e];
    if (!(tables.edge_faces[e] & f.glued) && f.old_vertex(a) && f.old_vertex(b) &&
        !fn(f.hex[a], f.hex[b]))
      return false;
  }
  return true;
}

}  // namespace

bool compatible(const Flip& f, const PairRelations& rel) {
  return pairs_and_new_faces_fit(f, rel) && new_edges_between_old(f, [&](int a, int b) {
           return !rel.has(PairRelations::E, a, b);
         });
}

bool compatible_allowing_pinches(const Flip& f, const PairRelations& rel, const QuadGraph& g) {
  return pairs_and_new_faces_fit(f, rel) && new_edges_between_old(f, [&](int a, int b) {
           return g.half_edge(g.local(a), g.local(b)) < 0;
         });
}

void apply_flip(const QuadGraph& g, const Flip& f, std::vector<Quad>& out) {
  out.clear();
  int glued[6], n = 0;
  for (int q : f.quad) {
    if (q < 0) continue;
    int k = n++;  // insertion: glued[0..n) sorted
    for (; k > 0 && glued[k - 1] > q; --k) glued[k] = glued[k - 1];
    glued[k] = q;
  }
  for (int q = 0, k = 0; q < g.num_quads(); ++q) {
    if (k < n && glued[k] == q) {
      ++k;
      continue;
    }
    out.push_back(g.quad_labels(q));
  }
  for (int face = 0; face < 6; ++face) {
    if (f.is_glued(face)) continue;
    const auto& c = cube::faces[face];
    out.push_back({f.hex[c[3]], f.hex[c[2]], f.hex[c[1]], f.hex[c[0]]});
  }
}

}  // namespace hexcp::shell
