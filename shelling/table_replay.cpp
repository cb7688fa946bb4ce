// hexcp — shelling: replaying a stored shelling from the cube.
#include <algorithm>
#include <set>

#include "shelling/flips.hpp"
#include "shelling/table.hpp"
#include "shelling/table_format.hpp"
#include "symmetry/canonical_code.hpp"

namespace hexcp::shell::table {

std::uint32_t crc32(const void* data, std::size_t n) {
  Crc32 c;
  c.add(data, n);
  return c.value();
}

namespace {

constexpr int interior_base = 1 << 20;

Hex mirrored(const Hex& h) { return {h[4], h[5], h[6], h[7], h[0], h[1], h[2], h[3]}; }

/// Renames the labels of the mesh after a flip from the parent's labels to
/// the child's canonical ones (`canon` of the child graph `gc`); vertices
/// that left the surface become interior. Mirrors the mesh if the child's
/// decoded surface runs the other way.
void relabel(const sym::QuadGraph& gc, const std::vector<int>& canon, int labels,
             const std::vector<Quad>& child, int& next_interior, std::vector<Hex>& hexes) {
  std::vector<int> to(labels, -1);
  for (const Hex& h : hexes)
    for (int v : h)
      if (v < labels && to[v] < 0) {
        const int loc = gc.local(v);
        to[v] = loc >= 0 ? canon[loc] : next_interior++;
      }
  for (Hex& h : hexes)
    for (int& v : h)
      if (v < labels) v = to[v];
  // Decoded quad 0 is (0, 1, 2, 3): does the child's quad on 0, 1, 2, 3
  // run 0 -> 1 too? (Every edge is run both ways, once by each of its
  // two quads: the quad must be that one.)
  bool forward = false;
  for (const Quad& q : child) {
    Quad r;
    for (int i = 0; i < 4; ++i) r[i] = to[q[i]];
    if (r[0] + r[1] + r[2] + r[3] != 6 || std::max({r[0], r[1], r[2], r[3]}) != 3) continue;
    for (int i = 0; i < 4; ++i)
      if (r[i] == 0 && r[(i + 1) & 3] == 1) forward = true;
  }
  if (!forward)
    for (Hex& h : hexes) h = mirrored(h);
}

/// The surface and the cube's hexahedron of the root record.
bool replay_root(const Record& root, std::vector<Quad>& surface, int& nv, std::vector<Hex>& hexes) {
  if (root.nq != 6 || !sym::decode_code(root.code(), 6, surface, &nv)) return false;
  std::vector<Quad> outward;
  for (const Quad& q : surface) outward.push_back({q[3], q[2], q[1], q[0]});
  sym::QuadGraph g;
  Flip c;
  if (!g.build(outward) || !find_closing(g, &c)) return false;
  hexes.assign(1, c.hex);
  return true;
}

}  // namespace

bool replay(std::uint32_t ref, const RecordOf& record_of, Replayed* out) {
  std::vector<std::uint32_t> chain;
  for (std::uint32_t r = ref; r != no_parent; r = record_of(r).parent()) {
    chain.push_back(r);
    if (chain.size() > static_cast<std::size_t>(max_table_levels)) return false;
  }
  std::reverse(chain.begin(), chain.end());
  std::vector<Quad> surface, child;
  std::vector<Hex>& hexes = out->hexes;
  int nv = 0, next_interior = interior_base;
  if (!replay_root(record_of(chain[0]), surface, nv, hexes)) return false;
  sym::QuadGraph gp, gc;
  sym::Canonizer canonizer;
  std::vector<Flip> flips;
  std::vector<int> canon;
  std::vector<std::uint8_t> code;
  for (std::size_t k = 1; k < chain.size(); ++k) {
    const Record rc = record_of(chain[k]);
    if (!gp.build(surface)) return false;
    find_flips(gp, nv, flips);
    if (rc.flip() >= static_cast<int>(flips.size())) return false;
    const Flip f = flips[rc.flip()];
    if (f.pattern == Pattern::Close) return false;
    hexes.push_back(f.hex);
    apply_flip(gp, f, child);
    if (static_cast<int>(child.size()) != rc.nq || !gc.build(child)) return false;
    code.resize(code_bytes(rc.nq));
    canonizer.canonical(gc, code.data(), &canon);
    if (std::memcmp(code.data(), rc.code(), code.size()) != 0) return false;
    relabel(gc, canon, nv + f.fresh, child, next_interior, hexes);
    if (!sym::decode_code(rc.code(), rc.nq, surface, &nv)) return false;
  }
  // Interior vertices after the surface's, in order of first use.
  std::vector<int> order;
  for (Hex& h : hexes)
    for (int& v : h)
      if (v >= interior_base) {
        auto it = std::find(order.begin(), order.end(), v);
        if (it == order.end()) it = order.insert(order.end(), v);
        v = nv + static_cast<int>(it - order.begin());
      }
  out->surface = surface;
  out->num_vertices = nv + static_cast<int>(order.size());
  return true;
}

}  // namespace hexcp::shell::table
