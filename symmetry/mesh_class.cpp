// hexcp — symmetry: canonical forms of meshes up to boundary symmetry.
#include "symmetry/mesh_class.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <queue>

#include "mesh/hex_pattern.hpp"

namespace hexcp::sym {

const std::vector<Hex>& cube_symmetries() {
  static const std::vector<Hex> perms = [] {
    std::vector<Hex> out;
    Hex p;
    std::iota(p.begin(), p.end(), 0);
    do {
      bool ok = true;
      for (auto [a, b] : cube::edges) ok = ok && cube::kind[p[a]][p[b]] == cube::PairKind::Edge;
      if (ok) out.push_back(p);
    } while (std::next_permutation(p.begin(), p.end()));
    return out;
  }();
  return perms;
}

namespace {

using FaceKey = std::array<int, 4>;

FaceKey sorted_face(const Hex& h, int f, const std::vector<int>& lab) {
  FaceKey k;
  for (int t = 0; t < 4; ++t) k[t] = lab[h[cube::faces[f][t]]];
  std::sort(k.begin(), k.end());
  return k;
}

/// The smallest reading of h under the labelling.
Hex smallest_reading(const Hex& h, const std::vector<int>& lab) {
  Hex best{};
  bool first = true;
  for (const Hex& p : cube_symmetries()) {
    Hex r;
    for (int i = 0; i < 8; ++i) r[i] = lab[h[p[i]]];
    if (first || r < best) best = r, first = false;
  }
  return best;
}

/// The faces of the mesh, by input labels, computed once per mesh.
struct Faces {
  std::vector<std::array<int, 6>> id;     // face id of each hexahedron's faces
  std::vector<std::vector<int>> hexes;    // hexahedra of each face id
  std::vector<char> on_boundary;          // in one hexahedron, boundary vertices only
};

Faces faces_of(const std::vector<Hex>& hexes, int nb, int num_labels) {
  std::vector<int> identity(num_labels);
  std::iota(identity.begin(), identity.end(), 0);
  std::map<FaceKey, int> ids;
  Faces out;
  for (int i = 0; i < static_cast<int>(hexes.size()); ++i) {
    out.id.emplace_back();
    for (int f = 0; f < 6; ++f) {
      const FaceKey k = sorted_face(hexes[i], f, identity);
      auto [it, fresh] = ids.emplace(k, static_cast<int>(out.hexes.size()));
      if (fresh) {
        out.hexes.emplace_back();
        out.on_boundary.push_back(k[3] < nb);
      }
      out.hexes[it->second].push_back(i);
      out.id.back()[f] = it->second;
    }
  }
  for (std::size_t f = 0; f < out.hexes.size(); ++f)
    out.on_boundary[f] = out.on_boundary[f] && out.hexes[f].size() == 1;
  return out;
}

/// Numbers the vertices of hexahedron h not yet labelled, in the order of
/// the corners of its face f (by label) they sit above.
void label_above(const Hex& h, int f, std::vector<int>& lab, int& next) {
  int order[4] = {0, 1, 2, 3};
  std::sort(order, order + 4, [&](int x, int y) {
    return lab[h[cube::faces[f][x]]] < lab[h[cube::faces[f][y]]];
  });
  for (int t : order) {
    const int c = cube::faces[f][t];
    for (int o = 0; o < 8; ++o) {
      if (cube::kind[c][o] != cube::PairKind::Edge || lab[h[o]] >= 0) continue;
      bool in_face = false;
      for (int u : cube::faces[f]) in_face = in_face || u == o;
      if (!in_face) lab[h[o]] = next++;
    }
  }
}

/// The form of the mesh with boundary labels given by `lab` (interior -1).
std::vector<int> form_for(const std::vector<Hex>& hexes, const Faces& faces, std::vector<int> lab,
                          int nb) {
  using Item = std::pair<FaceKey, std::pair<int, int>>;  // (canonical key, (hex, face))
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> todo;
  for (int h = 0; h < static_cast<int>(hexes.size()); ++h)
    for (int f = 0; f < 6; ++f)
      if (faces.on_boundary[faces.id[h][f]]) todo.push({sorted_face(hexes[h], f, lab), {h, f}});
  std::vector<char> done(hexes.size(), 0);
  int next = nb;
  while (!todo.empty()) {
    const auto [key, hf] = todo.top();
    todo.pop();
    for (int h : faces.hexes[faces.id[hf.first][hf.second]]) {
      if (done[h]) continue;
      done[h] = 1;
      for (int f = 0; f < 6; ++f)
        if (faces.id[h][f] == faces.id[hf.first][hf.second]) label_above(hexes[h], f, lab, next);
      for (int f = 0; f < 6; ++f) todo.push({sorted_face(hexes[h], f, lab), {h, f}});
    }
  }
  // Hexahedra not reached (not a mesh of a connected domain): in input order.
  for (const Hex& h : hexes)
    for (int v : h)
      if (lab[v] < 0) lab[v] = next++;
  std::vector<Hex> readings;
  for (const Hex& h : hexes) readings.push_back(smallest_reading(h, lab));
  std::sort(readings.begin(), readings.end());
  std::vector<int> form{static_cast<int>(hexes.size()), next - nb};
  for (const Hex& r : readings) form.insert(form.end(), r.begin(), r.end());
  return form;
}

}  // namespace

std::vector<int> mesh_class_form(const std::vector<Hex>& hexes, int nb,
                                 const std::vector<SurfaceMap>& group) {
  int max_label = nb - 1;
  for (const Hex& h : hexes)
    for (int v : h) max_label = std::max(max_label, v);
  const Faces faces = faces_of(hexes, nb, max_label + 1);
  std::vector<int> best;
  for (const SurfaceMap& s : group) {
    std::vector<int> lab(static_cast<std::size_t>(max_label + 1), -1);
    for (int v = 0; v < nb && v < static_cast<int>(s.image.size()); ++v) lab[v] = s.image[v];
    std::vector<int> f = form_for(hexes, faces, std::move(lab), nb);
    if (best.empty() || f < best) best = std::move(f);
  }
  return best;
}

}  // namespace hexcp::sym
