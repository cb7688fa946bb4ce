// hexcp — geometry: the scaled Jacobian of hexahedra (Verdict's definition).
#include "geometry/quality.hpp"

#include <algorithm>
#include <cmath>

namespace hexcp {

namespace {

/// The three edges leaving each corner, in Verdict's order.
constexpr std::array<std::array<int, 3>, 8> corner_edges{{
    {1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}}};

constexpr std::array<HexFrame, 9> make_frames() {
  std::array<HexFrame, 9> f{};
  f[0] = {{{-1, 1, 1, -1, -1, 1, 1, -1}, {-1, -1, 1, 1, -1, -1, 1, 1},
           {-1, -1, -1, -1, 1, 1, 1, 1}}};
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 3; ++j) {
      f[k + 1][j] = {};
      f[k + 1][j][k] = -1;
      f[k + 1][j][corner_edges[k][j]] = 1;
    }
  return f;
}

constexpr double verdict_dbl_min = 1e-30;

Vec3 frame_vector(const HexFrame& f, int j, const std::array<Vec3, 8>& p) {
  Vec3 v;
  for (int i = 0; i < 8; ++i) {
    v.x += f[j][i] * p[i].x;
    v.y += f[j][i] * p[i].y;
    v.z += f[j][i] * p[i].z;
  }
  return v;
}

double squared_length(const Vec3& v) { return v.x * v.x + v.y * v.y + v.z * v.z; }

}  // namespace

const std::array<HexFrame, 9> hex_frames = make_frames();

double hex_scaled_jacobian(const std::array<Vec3, 8>& p) {
  double lowest = verdict_dbl_max;
  for (const HexFrame& f : hex_frames) {
    const Vec3 a = frame_vector(f, 0, p), b = frame_vector(f, 1, p), c = frame_vector(f, 2, p);
    const double la = squared_length(a), lb = squared_length(b), lc = squared_length(c);
    if (la <= verdict_dbl_min || lb <= verdict_dbl_min || lc <= verdict_dbl_min)
      return verdict_dbl_max;
    const double det = a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) +
                       a.z * (b.x * c.y - b.y * c.x);
    lowest = std::min(lowest, det / std::sqrt(la * lb * lc));
  }
  return std::clamp(lowest, -verdict_dbl_max, verdict_dbl_max);
}

std::array<Vec3, 8> hex_points(const std::vector<Vec3>& points, const Hex& h) {
  std::array<Vec3, 8> p;
  for (int i = 0; i < 8; ++i) p[i] = points[h[i]];
  return p;
}

std::vector<double> scaled_jacobians(const std::vector<Vec3>& points,
                                     const std::vector<Hex>& hexes) {
  std::vector<double> q;
  q.reserve(hexes.size());
  for (const Hex& h : hexes) q.push_back(hex_scaled_jacobian(hex_points(points, h)));
  return q;
}

QualityReport mesh_quality(const std::vector<Vec3>& points, const std::vector<Hex>& hexes,
                           std::size_t num_worst) {
  QualityReport r;
  r.hexes = static_cast<long>(hexes.size());
  if (hexes.empty()) return r;
  const std::vector<double> q = scaled_jacobians(points, hexes);
  std::vector<CellQuality> cells;
  std::vector<double> values;  // a collapsed cell as 0
  for (std::size_t i = 0; i < q.size(); ++i) {
    cells.push_back({static_cast<int>(i), q[i]});
    const bool collapsed = q[i] >= verdict_dbl_max;
    values.push_back(collapsed ? 0.0 : q[i]);
    if (collapsed || std::abs(q[i]) <= quality_tolerance) ++r.degenerate;
    else if (q[i] < 0) ++r.inverted;
  }
  // The worst cells: collapsed ones (value 0 in `values`) rank with the flat ones.
  std::stable_sort(cells.begin(), cells.end(), [&](const CellQuality& a, const CellQuality& b) {
    return values[a.hex] < values[b.hex];
  });
  cells.resize(std::min(num_worst, cells.size()));
  r.worst = cells;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  r.min = values.front();
  r.max = values.back();
  r.median = n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
  return r;
}

}  // namespace hexcp
