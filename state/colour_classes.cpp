// hexcp — mesh core: the colour classes of a partial mesh.
#include "state/colour_classes.hpp"

#include <bit>

#include "mesh/hex_pattern.hpp"

namespace hexcp {

void ColourClasses::init(Arena& a, const QuadMesh& boundary, int labels, int w) {
  w_ = w;
  classes_ = live_ = static_cast<int>(boundary.components().size());
  sides_.resize(a, 2 * classes_ * w);
  grow_labels(a, labels);
  for (int v = 0; v < labels; ++v) cls_[v] = -1;
  const auto& comp = boundary.vertex_component();
  const auto& colouring = boundary.colouring();
  for (int v = 0; v < boundary.num_vertices(); ++v) join(v, comp[v], colouring[v]);
}

void ColourClasses::copy_from(Arena& a, const ColourClasses& o) {
  w_ = o.w_;
  classes_ = o.classes_;
  live_ = o.live_;
  cls_.copy_from(a, o.cls_, 4);
  col_.copy_from(a, o.col_, 4);
  sides_.copy_from(a, o.sides_, 0);
}

void ColourClasses::grow_labels(Arena& a, int labels) {
  const int old = cls_.size();
  if (labels <= old) return;
  cls_.resize(a, labels);
  col_.resize(a, labels);
  for (int v = old; v < labels; ++v) cls_[v] = -1;
}

void ColourClasses::join(int v, int c, int k) {
  cls_[v] = static_cast<std::int16_t>(c);
  col_[v] = static_cast<std::uint8_t>(k);
  bits::set(sides_.data() + (2 * static_cast<std::size_t>(c) + k) * w_, v);
}

void ColourClasses::merge(int into, int from, int flip) {
  for (int k = 0; k < 2; ++k) {
    bits::Word* src = sides_.data() + (2 * static_cast<std::size_t>(from) + k) * w_;
    for (int wi = 0; wi < w_; ++wi)
      for (bits::Word b = src[wi]; b; b &= b - 1) {
        const int u = 64 * wi + std::countr_zero(b);
        cls_[u] = static_cast<std::int16_t>(into);
        col_[u] = static_cast<std::uint8_t>(k ^ flip);
      }
    bits::or_into(sides_.data() + (2 * static_cast<std::size_t>(into) + (k ^ flip)) * w_, src, w_);
  }
  bits::clear(sides_.data() + 2 * static_cast<std::size_t>(from) * w_, 2 * w_);
  --live_;
}

bool ColourClasses::add_hex(const Hex& h) {
  // Colour that position 0 has in the class of h[0] (h[0] is a front
  // vertex, so it is used).
  const int c0 = cls_[h[0]], o0 = col_[h[0]] ^ cube::colour[0];
  for (int i = 1; i < 8; ++i) {
    const int want = o0 ^ cube::colour[i], c = cls_[h[i]];
    if (c < 0)
      join(h[i], c0, want);
    else if (c == c0) {
      if (col_[h[i]] != want) return false;
    } else {
      merge(c0, c, col_[h[i]] ^ want);
    }
  }
  return true;
}

}  // namespace hexcp
