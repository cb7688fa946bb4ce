// hexcp — geometry: Laplacian placement of interior vertices.
#include "geometry/placement.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include "mesh/hex_mesh.hpp"

namespace hexcp {

std::vector<Vec3> place_interior_vertices(const std::vector<Vec3>& boundary,
                                          const std::vector<Hex>& hexes, int num_vertices) {
  const int nb = static_cast<int>(boundary.size());
  std::vector<Vec3> p(boundary);
  p.resize(std::max(num_vertices, nb));
  const int ni = num_vertices - nb;
  if (ni <= 0) return p;
  Vec3 centre;
  for (auto& b : boundary) {
    centre.x += b.x / nb;
    centre.y += b.y / nb;
    centre.z += b.z / nb;
  }
  std::vector<std::vector<int>> adj(num_vertices);
  for (auto& e : hex_edges(hexes)) {
    adj[e[0]].push_back(e[1]);
    adj[e[1]].push_back(e[0]);
  }
  // deg(i) x_i - sum_{interior j ~ i} x_j = sum_{boundary j ~ i} x_j; an
  // isolated interior vertex gets x_i = centre (and so does a component
  // with no boundary neighbour, through a small pull towards the centre).
  std::vector<Eigen::Triplet<double>> t;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(ni, 3);
  const double pull = 1e-6;
  for (int i = 0; i < ni; ++i) {
    const int v = nb + i;
    double diag = static_cast<double>(adj[v].size()) + pull;
    rhs(i, 0) += pull * centre.x;
    rhs(i, 1) += pull * centre.y;
    rhs(i, 2) += pull * centre.z;
    for (int u : adj[v]) {
      if (u < nb) {
        rhs(i, 0) += p[u].x;
        rhs(i, 1) += p[u].y;
        rhs(i, 2) += p[u].z;
      } else {
        t.emplace_back(i, u - nb, -1.0);
      }
    }
    t.emplace_back(i, i, diag);
  }
  Eigen::SparseMatrix<double> a(ni, ni);
  a.setFromTriplets(t.begin(), t.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
  Eigen::MatrixXd x = solver.solve(rhs);
  for (int i = 0; i < ni; ++i) p[nb + i] = {x(i, 0), x(i, 1), x(i, 2)};
  return p;
}

MeshData solution_mesh(const std::vector<Vec3>& boundary_points,
                       const std::vector<Quad>& boundary_quads, const std::vector<Hex>& hexes,
                       int num_vertices) {
  MeshData m;
  m.points = place_interior_vertices(boundary_points, hexes, num_vertices);
  m.quads = boundary_quads;
  m.hexes = hexes;
  return m;
}

}  // namespace hexcp
