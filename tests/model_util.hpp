// hexcp tests: building partial meshes by hand in the model, hexahedron by
// hexahedron, as the front brancher would (HexSpace::glue and fold).
#pragma once

#include <algorithm>
#include <optional>
#include <set>
#include <vector>

#include <gecode/int.hh>

#include "mesh/hex_pattern.hpp"
#include "model/hex_space.hpp"

namespace hexcp::test {

/// The 24 rotations of the cube, as maps of VTK positions: h relabelled by
/// rotation r is h'[i] = h[r[i]], the same oriented hexahedron.
inline const std::vector<std::array<int, 8>>& cube_rotations() {
  static const std::vector<std::array<int, 8>> all = [] {
    const std::array<int, 8> z{1, 2, 3, 0, 5, 6, 7, 4}, x{3, 2, 6, 7, 0, 1, 5, 4};
    std::vector<std::array<int, 8>> g{{0, 1, 2, 3, 4, 5, 6, 7}};
    for (size_t i = 0; i < g.size(); ++i)
      for (const auto& s : {z, x}) {
        std::array<int, 8> c;
        for (int k = 0; k < 8; ++k) c[k] = g[i][s[k]];
        if (std::find(g.begin(), g.end(), c) == g.end()) g.push_back(c);
      }
    return g;
  }();
  return all;
}

/// h relabelled so that face (v0, v3, v2, v1) is the wanted cycle of an open
/// front quad of m, or nothing.
inline std::optional<Hex> on_front(const PartialMesh& m, const Hex& h) {
  for (const auto& r : cube_rotations()) {
    Hex c;
    for (int k = 0; k < 8; ++k) c[k] = h[r[k]];
    int rot;
    const int q = m.front().find(c[0], c[2], &rot);
    if (q >= 0 && m.front()[q].v[(rot + 1) & 3] == c[3] && m.front()[q].v[(rot + 3) & 3] == c[1]) return c;
  }
  return std::nullopt;
}

/// A HexSpace in which a test builds a partial mesh by hand.
class Builder {
 public:
  Builder(const Problem& pb, const ModelOptions& mo) : space_(pb, mo) { ok_ = space_.status() != Gecode::SS_FAILED; }
  HexSpace& space() { return space_; }
  bool ok() const { return ok_; }

  /// Glues h (rotated onto the front): false if it cannot be glued or the
  /// rules fail at once. x() are then its variables.
  bool glue(const Hex& h) {
    const auto c = on_front(space_.mesh(), h);
    if (!ok_ || !c) return ok_ = false;
    hex_ = *c;
    x_ = space_.glue({hex_[0], hex_[1], hex_[2], hex_[3]});
    return ok_ = !space_.failed() && space_.status() != Gecode::SS_FAILED;
  }
  /// Fixes position i of the glued hexahedron and propagates.
  bool fix(int i, int label) {
    if (!ok_) return false;
    Gecode::rel(space_, x_[i], Gecode::IRT_EQ, label);
    return ok_ = space_.status() != Gecode::SS_FAILED;
  }
  /// Fixes position i to the label the glued hexahedron has there.
  bool fix(int i) { return fix(i, hex_[i]); }
  std::set<int> dom(int i) const {
    std::set<int> s;
    for (Gecode::IntVarValues it(x_[i]); it(); ++it) s.insert(it.val());
    return s;
  }
  const Hex& glued() const { return hex_; }
  /// Glues h, fixes its free vertices in order and folds it in.
  bool place(const Hex& h) {
    if (!glue(h)) return false;
    for (int i = 4; i < 8; ++i)
      if (!fix(i)) return false;
    return ok_ = space_.fold(hex_);
  }

 private:
  HexSpace space_;
  Gecode::IntVarArgs x_;
  Hex hex_{};
  bool ok_ = true;
};

/// Builds `hexes` one by one, each time the first remaining one that has a
/// face on the front; true unless none has, or a rule fails.
inline bool model_accepts(const Problem& pb, const ModelOptions& mo, std::vector<Hex> hexes) {
  Builder b(pb, mo);
  while (b.ok() && !hexes.empty()) {
    auto it = std::find_if(hexes.begin(), hexes.end(),
                           [&](const Hex& h) { return on_front(b.space().mesh(), h).has_value(); });
    if (it == hexes.end() || !b.place(*it)) return false;
    hexes.erase(it);
  }
  return b.ok();
}

}  // namespace hexcp::test
