// hexcp — shelling: dominance detection.
#include "shelling/dominance.hpp"

#include "mesh/hex_pattern.hpp"
#include "shelling/cube_tables.hpp"

namespace hexcp::shell {

void NoGoods::enter(const Hex& h, int glued_face) { items_.push_back({h, glued_face, true}); }

void NoGoods::leave() {
  while (!items_.back().path) items_.pop_back();
  items_.back().path = false;
}

bool NoGoods::extend(int v, int w) {
  if (sigma_[v] == w && inverse_[w] == v) return true;
  if (sigma_[v] >= 0 || inverse_[w] >= 0) return false;
  sigma_[v] = w;
  inverse_[w] = v;
  trail_.push_back(v);
  return true;
}

void NoGoods::undo_to(std::size_t mark) {
  while (trail_.size() > mark) {
    const int v = trail_.back();
    trail_.pop_back();
    inverse_[sigma_[v]] = -1;
    sigma_[v] = -1;
  }
}

int NoGoods::match(const Item& it, const ShellState& state) {
  const auto& fa = cube::faces[it.face];
  int img[4];
  for (int t = 0; t < 4; ++t) {
    img[t] = sigma_[it.hex[fa[t]]];
    if (img[t] < 0) return -1;
  }
  int found = -1;
  state.for_each_hex_with(quad_key(img[0], img[1], img[2], img[3]), [&](int hi) {
    if (found >= 0 || seen_[hi]) return;
    const Hex& other = state.hexes()[hi];
    for (int b = 0; b < 6 && found < 0; ++b) {
      const auto& fb = cube::faces[b];
      for (int t0 = 0; t0 < 4 && found < 0; ++t0) {
        if (other[fb[t0]] != img[0]) continue;
        for (int dir : {1, 3}) {  // +1 or -1 around face b
          bool same = true;
          for (int t = 1; t < 4; ++t) same = same && other[fb[(t0 + dir * t) & 3]] == img[t];
          if (!same) continue;
          const std::size_t mark = trail_.size();
          bool ok = true;
          for (int t = 0; t < 4 && ok; ++t)
            ok = extend(it.hex[tables.off_face[it.face][t]],
                        other[tables.off_face[b][(t0 + dir * t) & 3]]);
          if (ok) {
            found = hi;
            break;
          }
          undo_to(mark);
        }
      }
    }
  });
  return found;
}

bool NoGoods::dominated(const ShellState& state, const std::vector<Quad>& boundary,
                        const std::vector<sym::SurfaceMap>& group, int budget) {
  const int nb = state.num_boundary_vertices(), cap = state.capacity();
  const std::vector<Hex>& hexes = state.hexes();
  for (const sym::SurfaceMap& s : group) {
    sigma_.assign(cap, -1);
    inverse_.assign(cap, -1);
    trail_.clear();
    for (int v = 0; v < nb; ++v) sigma_[v] = s.image[v], inverse_[s.image[v]] = v;
    seen_.assign(hexes.size(), 0);
    for (const Item& it : items_) {
      const std::size_t mark = trail_.size();
      const int m = match(it, state);
      if (m < 0) {
        if (it.path) break;  // every later no-good holds this hexahedron
        continue;
      }
      seen_[m] = 1;
      if (it.path) continue;
      // A no-good is contained: can the rest be shelled onto it?
      std::vector<Hex> base, rest;
      for (std::size_t h = 0; h < hexes.size(); ++h) (seen_[h] ? base : rest).push_back(hexes[h]);
      ShellState from(boundary, nb, cap, base);
      if (try_reverse_shell(from, rest, budget)) return true;
      seen_[m] = 0;
      undo_to(mark);
    }
  }
  return false;
}

namespace {

bool shell_rest(ShellState& s, std::vector<Hex>& rest, std::vector<char>& done, int left,
                int budget, int& failures) {
  if (left == 0) return true;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (done[i]) continue;
    Flip f;
    if (!flip_for_hex(s.graph(), rest[i], [&](int v) { return !s.used(v); }, &f) ||
        !compatible(f, s.relations()))
      continue;
    s.push(f);
    done[i] = 1;
    const bool ok = shell_rest(s, rest, done, left - 1, budget, failures);
    done[i] = 0;
    s.pop();
    if (ok) return true;
    if (++failures >= budget) return false;
  }
  return false;
}

}  // namespace

bool try_reverse_shell(ShellState& state, std::vector<Hex>& rest, int budget) {
  std::vector<char> done(rest.size(), 0);
  int failures = 0;
  return shell_rest(state, rest, done, static_cast<int>(rest.size()), budget, failures);
}

}  // namespace hexcp::shell
