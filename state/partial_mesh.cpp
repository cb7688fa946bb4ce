// hexcp — mesh core: the state of a partial mesh.
#include "state/partial_mesh.hpp"

#include <algorithm>

#include "mesh/hex_pattern.hpp"

namespace hexcp {

bool PartialMesh::init(Arena& a, const Problem& pb, Parts parts) {
  pb_ = &pb;
  parts_ = parts;
  f_ = pb.nb();
  rows_ = parts.precedence ? std::min(pb.labels(), f_ + 4) : pb.labels();
  rel_.resize(a, static_cast<int>(PairRelations::size_words(rows_, pb.words())));
  PairRelations(rel_.data(), rows_, pb.words()).init(pb);
  front_.init(a, pb.boundary().quads(), rows_, pb.words());
  if (parts.colours) {
    if (!pb.boundary().bipartite()) return false;
    colours_.init(a, pb.boundary(), rows_, pb.words());
  }
  if (parts.cycles && !cycles_.init(a, pb.boundary().edges(), pb.boundary().quads())) return false;
  return true;
}

void PartialMesh::copy_from(Arena& a, const PartialMesh& o) {
  pb_ = o.pb_;
  parts_ = o.parts_;
  f_ = o.f_;
  rows_ = o.rows_;
  const int room = parts_.precedence ? 4 : 0;
  rel_.copy_from(a, o.rel_, room * 2 * words());
  front_.copy_from(a, o.front_, 6);
  hexes_.copy_from(a, o.hexes_, 8);
  if (parts_.colours) colours_.copy_from(a, o.colours_);
  if (parts_.cycles) cycles_.copy_from(a, o.cycles_);
}

Hex PartialMesh::hex(int k) const {
  Hex h;
  for (int i = 0; i < 8; ++i) h[i] = hexes_[8 * static_cast<std::size_t>(k) + i];
  return h;
}

std::vector<Hex> PartialMesh::hexes() const {
  std::vector<Hex> out;
  for (int k = 0; k < num_hexes(); ++k) out.push_back(hex(k));
  return out;
}

void PartialMesh::grow_rows(Arena& a) {
  const int rows = parts_.precedence ? std::min(pb_->labels(), f_ + 4) : pb_->labels();
  if (rows <= rows_) return;
  rows_ = rows;
  rel_.resize(a, static_cast<int>(PairRelations::size_words(rows_, words())));
  front_.grow_labels(a, rows_);
  if (parts_.colours) colours_.grow_labels(a, rows_);
}

bool PartialMesh::fold_faces(Arena& a, const Hex& h, Quad* fresh, int* num_fresh) {
  const PairRelationsView rel = relations();
  *num_fresh = 0;
  for (const auto& f : cube::faces) {
    const int u = h[f[0]], w = h[f[2]];
    int rot;
    const int q = front_.find(u, w, &rot);
    if (q >= 0) {
      // The face covers open quad q: it must present q's wanted cycle.
      const FrontQuad& c = front_[q];
      if (c.v[(rot + 1) & 3] != h[f[1]] || c.v[(rot + 3) & 3] != h[f[3]]) return false;
      front_.close(q);
      continue;
    }
    // A new quad: neither diagonal may belong to another quad.
    if (rel.has(PairRelations::DQ, u, w) || rel.has(PairRelations::DQ, h[f[1]], h[f[3]])) return false;
    const Quad wanted{h[f[0]], h[f[3]], h[f[2]], h[f[1]]};
    front_.open(a, wanted);
    fresh[(*num_fresh)++] = {h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
  }
  return true;
}

bool PartialMesh::add_hex(Arena& a, const Hex& h, const Z2Reduction* reduction) {
  for (int v : h)
    if (v < 0 || v >= rows_) return false;
  Quad fresh[6];
  int num_fresh = 0;
  if (!fold_faces(a, h, fresh, &num_fresh)) return false;
  for (int v : h) f_ = std::max(f_, v + 1);
  grow_rows(a);
  PairRelations(rel_.data(), rows_, words()).add_hex(h);
  for (int v : h) hexes_.push_back(a, static_cast<std::int16_t>(v));
  if (parts_.colours && !colours_.add_hex(h)) return false;
  if (parts_.cycles && reduction) cycles_.add_reduced(a, *reduction);
  if (parts_.cycles && !reduction)
    for (int i = 0; i < num_fresh; ++i)
      if (!cycles_.add_quad(a, fresh[i])) return false;
  return true;
}

std::size_t PartialMesh::bytes_used() const {
  std::size_t b = rel_.bytes_used() + front_.bytes_used() + hexes_.bytes_used();
  if (parts_.colours) b += colours_.bytes_used();
  if (parts_.cycles) b += cycles_.bytes_used();
  return b;
}

}  // namespace hexcp
