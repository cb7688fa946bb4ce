// hexcp — simplify: cavities of a hexahedral mesh (thesis 4.2.1, 4.2.2).
#include "simplify/cavity.hpp"

#include <algorithm>
#include <map>

#include "mesh/error.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/hex_pattern.hpp"

namespace hexcp {

MeshIndex::MeshIndex(const std::vector<Hex>& hexes, int num_vertices) : vertex_hexes(num_vertices) {
  for (int k = 0; k < static_cast<int>(hexes.size()); ++k) {
    for (const Quad& q : hex_faces(hexes[k])) face_hexes[quad_key(q)].push_back(k);
    for (int v : hexes[k]) vertex_hexes.at(v).push_back(k);
  }
}

const char* seed_name(CavitySeed s) {
  switch (s) {
    case CavitySeed::Hexahedron: return "hexahedron";
    case CavitySeed::Vertex: return "vertex";
    case CavitySeed::Edge: return "edge";
  }
  return "?";
}

std::vector<int> grow_cavity(const std::vector<Hex>& hexes, const MeshIndex& index,
                             std::vector<int> cavity, int n, std::mt19937_64& rng, bool compact) {
  std::vector<char> in(hexes.size(), 0);
  for (int k : cavity) in[k] = 1;
  while (static_cast<int>(cavity.size()) < n) {
    std::vector<int> next;  // with repeats: a hexahedron on several faces is likelier
    for (int k : cavity)
      for (const Quad& q : hex_faces(hexes[k]))
        for (int o : index.face_hexes.at(quad_key(q)))
          if (!in[o]) next.push_back(o);
    if (next.empty()) break;
    if (compact) {  // keep the hexahedra that appear most often (the most faces shared)
      std::sort(next.begin(), next.end());
      std::vector<int> best;
      std::size_t most = 0;
      for (std::size_t i = 0, j; i < next.size(); i = j) {
        for (j = i; j < next.size() && next[j] == next[i]; ++j) {}
        if (j - i > most) best.clear(), most = j - i;
        if (j - i == most) best.push_back(next[i]);
      }
      next = best;
    }
    const int o = next[rng() % next.size()];
    in[o] = 1;
    cavity.push_back(o);
  }
  return cavity;
}

std::vector<int> vertex_star(const MeshIndex& index, int v) {
  std::vector<int> star = index.vertex_hexes.at(v);
  std::sort(star.begin(), star.end());
  star.erase(std::unique(star.begin(), star.end()), star.end());
  return star;
}

std::vector<int> edge_star(const std::vector<Hex>& hexes, const MeshIndex& index, int u, int v) {
  std::vector<int> star;
  for (int k : vertex_star(index, u))
    for (const auto& e : cube::edges)
      if ((hexes[k][e[0]] == u && hexes[k][e[1]] == v) || (hexes[k][e[0]] == v && hexes[k][e[1]] == u)) {
        star.push_back(k);
        break;
      }
  return star;
}

CavitySurface cavity_surface(const std::vector<Hex>& hexes, const std::vector<int>& cavity) {
  std::map<std::uint64_t, std::pair<int, Quad>> count;  // ordered: the surface is fixed by the cavity
  for (int k : cavity)
    for (const Quad& q : hex_faces(hexes[k])) {
      auto& [n, quad] = count[quad_key(q)];
      ++n;
      quad = q;
    }
  CavitySurface s;
  std::map<int, int> local;
  for (const auto& [key, nq] : count) {
    if (nq.first != 1) continue;
    Quad q = nq.second;
    for (int& v : q) {
      const auto [at, fresh] = local.try_emplace(v, static_cast<int>(s.global.size()));
      if (fresh) s.global.push_back(v);
      v = at->second;
    }
    s.quads.push_back(q);
  }
  std::vector<int> all;
  for (int k : cavity) all.insert(all.end(), hexes[k].begin(), hexes[k].end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  s.interior = static_cast<int>(all.size()) - static_cast<int>(s.global.size());
  return s;
}

std::optional<QuadMesh> surface_sphere(const CavitySurface& s) {
  if (s.quads.empty()) return std::nullopt;
  MeshData d;
  d.source = "cavity";
  d.points.assign(s.global.size(), Vec3{});
  d.quads = s.quads;
  try {
    QuadMesh m = QuadMesh::from_data(d);
    if (m.components().size() == 1 && m.components()[0].euler == 2 && m.reoriented_quads() == 0) return m;
  } catch (const InputError&) {
  }
  return std::nullopt;
}

Problem::OutsidePairs cavity_context(const std::vector<Hex>& hexes, const MeshIndex& index,
                                     const std::vector<int>& cavity, const CavitySurface& s) {
  std::unordered_map<int, int> local;
  for (int i = 0; i < static_cast<int>(s.global.size()); ++i) local[s.global[i]] = i;
  std::vector<char> in(hexes.size(), 0);
  for (int k : cavity) in[k] = 1;
  std::vector<char> seen(hexes.size(), 0);
  Problem::OutsidePairs pairs;
  for (int g : s.global)
    for (int k : index.vertex_hexes.at(g)) {  // an outside hexahedron with two surface vertices has one here
      if (in[k] || seen[k]) continue;
      seen[k] = 1;
      const Hex& h = hexes[k];
      for (int i = 0; i < 8; ++i)
        for (int j = i + 1; j < 8; ++j) {
          const auto a = local.find(h[i]), b = local.find(h[j]);
          if (a != local.end() && b != local.end())
            pairs.push_back({a->second, b->second, static_cast<int>(cube::kind[i][j]) - 1});
        }
    }
  return pairs;
}

std::vector<Hex> replace_cavity(const std::vector<Hex>& hexes, const std::vector<int>& cavity,
                                const CavitySurface& s, const std::vector<Hex>& inside, int nb,
                                int* num_vertices, std::vector<int>* old_label) {
  std::vector<char> in(hexes.size(), 0);
  for (int k : cavity) in[k] = 1;
  std::vector<Hex> mesh;
  for (std::size_t k = 0; k < hexes.size(); ++k)
    if (!in[k]) mesh.push_back(hexes[k]);
  const int nloc = static_cast<int>(s.global.size());
  constexpr int fresh_base = 1 << 29;  // new vertices, kept apart from every old label
  for (Hex h : inside) {
    for (int& v : h) v = v < nloc ? s.global[v] : fresh_base + (v - nloc);
    mesh.push_back(h);
  }
  std::unordered_map<int, int> to;
  std::vector<int> old(nb);
  for (int v = 0; v < nb; ++v) old[v] = v;
  for (Hex& h : mesh)
    for (int& v : h) {
      if (v < nb) continue;
      const auto [at, fresh] = to.try_emplace(v, static_cast<int>(old.size()));
      if (fresh) old.push_back(v >= fresh_base ? -1 : v);
      v = at->second;
    }
  *num_vertices = static_cast<int>(old.size());
  if (old_label) *old_label = std::move(old);
  return mesh;
}

}  // namespace hexcp
