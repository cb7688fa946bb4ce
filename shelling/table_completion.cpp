// hexcp — shelling: finishing a region from the table.
#include "shelling/table_completion.hpp"

#include "mesh/pillow.hpp"

namespace hexcp::shell {

namespace {

Hex mirrored(const Hex& h) { return {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]}; }

/// The stored mesh over the region's labels: surface label c goes to
/// onto[c], interior labels to first_interior, first_interior + 1, ...;
/// mirrored if needed so that its outward boundary runs as `region` does.
std::vector<Hex> stored_onto(const std::vector<Hex>& stored, int nv, const std::vector<int>& onto,
                             int first_interior, const std::vector<Quad>& region) {
  std::vector<Hex> out = stored;
  for (Hex& h : out)
    for (int& v : h) v = v < nv ? onto[v] : first_interior + (v - nv);
  // The table's surface is oriented into its mesh and starts with the quad
  // (0, 1, 2, 3): its mesh's outward boundary runs 1 -> 0 there. The
  // region's quad on those 4 vertices must run that way too.
  bool region_runs_0_1 = false;
  for (const Quad& q : region) {
    int on = 0;
    for (int v : q) on += v == onto[0] || v == onto[1] || v == onto[2] || v == onto[3];
    if (on != 4) continue;
    for (int i = 0; i < 4; ++i)
      if (q[i] == onto[0] && q[(i + 1) & 3] == onto[1]) region_runs_0_1 = true;
  }
  if (region_runs_0_1)
    for (Hex& h : out) h = mirrored(h);
  return out;
}

/// The stored hexahedra as flips from the state, outermost first; false
/// if one is refused (the caller pops back).
bool insert_directly(ShellState& state, const std::vector<Hex>& hexes) {
  bool ok = true;
  for (auto it = hexes.rbegin(); it != hexes.rend() && ok; ++it) {
    Flip f;
    ok = flip_for_hex(state.graph(), *it, [&](int v) { return !state.used(v); }, &f) &&
         compatible(f, state.relations());
    if (ok) state.push(f);
  }
  return ok && state.surface().empty();
}

/// A shelling of the region of at most `left` hexahedra, each flip
/// compatible with the partial mesh and leaving a region the table knows
/// within what is left (a cube closes it); true with the state holding the
/// whole mesh. At most `budget` regions visited.
bool descend(ShellState& state, const ShellTable& table, int left, int& budget) {
  Flip f;
  if (find_closing(state.graph(), &f) && compatible(f, state.relations())) {
    state.push(f);
    return true;
  }
  if (--budget < 0 || left <= 1) return false;
  std::vector<Flip> flips;
  find_flips(state.graph(), state.next_label(), flips);
  for (const Flip& c : flips) {
    if (c.pattern == Pattern::Close || !state.room_for(c) || !compatible(c, state.relations())) continue;
    state.push(c);
    const std::int64_t e = table.find(state.graph());
    if (e >= 0 && table.level(e) <= left - 1 && descend(state, table, left - 1, budget)) return true;
    state.pop();
    if (budget < 0) return false;
  }
  return false;
}

/// The stored shelling straight in, or a descent; false if neither.
bool without_buffer(ShellState& state, const ShellTable& table, std::int64_t entry,
                    const std::vector<Hex>& placed, int left, const CompletionOptions& how) {
  const int depth = state.depth();
  if (static_cast<int>(placed.size()) <= left && insert_directly(state, placed)) return true;
  state.pop_to(depth);
  int budget = how.descent_budget;
  if (descend(state, table, std::min(left, table.level(entry) + how.descent_slack), budget)) return true;
  state.pop_to(depth);
  return false;
}

/// The buffer layer around the region and the stored shelling inside: the
/// stored shelling put onto the region's surface, then pillowed
/// (mesh/pillow.hpp), so that it meets the hexahedra around the region only
/// through the layer.
Completion with_buffer(ShellState& state, const std::vector<Hex>& stored, int table_vertices,
                       const std::vector<int>& canon) {
  const sym::QuadGraph& g = state.graph();
  const int nv = g.num_vertices(), first = state.next_label();
  std::vector<int> onto(nv);
  for (int v = 0; v < nv; ++v) onto[canon[v]] = g.label(v);
  const std::vector<Hex> inside = stored_onto(stored, nv, onto, first, state.surface());
  const Pillowed p = pillow_boundary(state.surface(), inside, first + table_vertices - nv);
  Completion c;
  c.hexes = state.hexes();
  c.hexes.insert(c.hexes.end(), p.hexes.begin(), p.hexes.end());
  c.buffer_hexes = static_cast<int>(state.surface().size());
  c.table_hexes = static_cast<int>(inside.size());
  c.num_vertices = p.num_vertices;
  return c;
}

}  // namespace

Completion complete_from_table(ShellState& state, const ShellTable& table, std::int64_t entry,
                               const std::vector<int>& canon, int bound,
                               const CompletionOptions& how) {
  const int have = static_cast<int>(state.hexes().size());
  const int left = bound > 0 ? bound - 1 - have : 1 << 20;  // hexahedra a completion may add
  if (left < 1) return {};
  const sym::QuadGraph& g = state.graph();
  const int nv = g.num_vertices();
  int table_vertices = 0;
  const std::vector<Hex> stored = table.mesh(entry, &table_vertices);
  std::vector<int> onto(nv);
  for (int v = 0; v < nv; ++v) onto[canon[v]] = g.label(v);
  const int depth = state.depth();
  std::vector<Hex> placed;
  if (state.next_label() + (table_vertices - nv) <= state.capacity())
    placed = stored_onto(stored, nv, onto, state.next_label(), state.surface());
  if (without_buffer(state, table, entry, placed, left, how)) {
    Completion c;
    c.hexes = state.hexes();
    c.table_hexes = static_cast<int>(c.hexes.size()) - have;
    c.num_vertices = state.next_label();
    state.pop_to(depth);
    return c;
  }
  if (g.num_quads() + static_cast<int>(stored.size()) > left) return {};
  return with_buffer(state, stored, table_vertices, canon);
}

}  // namespace hexcp::shell
