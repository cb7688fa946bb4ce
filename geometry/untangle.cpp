// hexcp — geometry: untangling by a regularised barrier and Newton's method.
#include "geometry/untangle.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>

#include "geometry/placement.hpp"

namespace hexcp {

namespace untangle_detail {

double chi(double d, double eps) {
  const double r = std::sqrt(eps * eps + d * d);
  return d >= 0 ? (d + r) / 2 : eps * eps / (2 * (r - d));
}

namespace {

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

/// The Hessian of det J with respect to J's columns (g0, g1, g2).
Eigen::Matrix<double, 9, 9> det_hessian(const Eigen::Matrix3d& j) {
  Eigen::Matrix<double, 9, 9> h = Eigen::Matrix<double, 9, 9>::Zero();
  const Eigen::Matrix3d x0 = cross_matrix(j.col(0)), x1 = cross_matrix(j.col(1)),
                        x2 = cross_matrix(j.col(2));
  h.block<3, 3>(0, 3) = -x2;
  h.block<3, 3>(3, 0) = x2;
  h.block<3, 3>(0, 6) = x1;
  h.block<3, 3>(6, 0) = -x1;
  h.block<3, 3>(3, 6) = -x0;
  h.block<3, 3>(6, 3) = x0;
  return h;
}

}  // namespace

double frame_energy(const Eigen::Matrix3d& j, double eps, double theta,
                    Eigen::Matrix<double, 9, 1>* gradient, Eigen::Matrix<double, 9, 9>* hessian) {
  const double d = j.determinant(), t = j.squaredNorm();
  const double r = std::sqrt(eps * eps + d * d), u = chi(d, eps);
  const double u1 = u / r, u2 = eps * eps / (2 * r * r * r);  // chi', chi''
  const double a = std::pow(u, -2.0 / 3) / 3, b = (d * d + 1) / (2 * u);
  const double value = (1 - theta) * t * a + theta * b;
  if (!gradient) return value;
  // a(D), b(D) and their derivatives in D; t = |J|^2 has gradient 2J.
  const double a1 = -2.0 / 9 * std::pow(u, -5.0 / 3) * u1;
  const double a2 = 10.0 / 27 * std::pow(u, -8.0 / 3) * u1 * u1 - 2.0 / 9 * std::pow(u, -5.0 / 3) * u2;
  const double b1 = d / u - (d * d + 1) * u1 / (2 * u * u);
  const double b2 = 1 / u - 2 * d * u1 / (u * u) -
                    (d * d + 1) / 2 * (u2 / (u * u) - 2 * u1 * u1 / (u * u * u));
  Eigen::Matrix<double, 9, 1> c, jv;
  c << j.col(1).cross(j.col(2)), j.col(2).cross(j.col(0)), j.col(0).cross(j.col(1));
  jv << j.col(0), j.col(1), j.col(2);
  *gradient = (1 - theta) * (2 * a * jv + t * a1 * c) + theta * b1 * c;
  if (hessian) {
    const Eigen::Matrix<double, 9, 9> hd = det_hessian(j);
    *hessian = (1 - theta) * (2 * a * Eigen::Matrix<double, 9, 9>::Identity() +
                              2 * a1 * (jv * c.transpose() + c * jv.transpose()) +
                              t * a2 * c * c.transpose() + t * a1 * hd) +
               theta * (b2 * c * c.transpose() + b1 * hd);
  }
  return value;
}

double frame_energy(const std::array<double, 9>& j, double eps, double theta, std::array<double, 9>* gradient,
                    std::array<double, 81>* hessian) {
  const Eigen::Map<const Eigen::Matrix3d> jm(j.data());
  Eigen::Matrix<double, 9, 1> g;
  Eigen::Matrix<double, 9, 9> h;
  const double value = frame_energy(Eigen::Matrix3d(jm), eps, theta, gradient ? &g : nullptr, hessian ? &h : nullptr);
  if (gradient) Eigen::Map<Eigen::Matrix<double, 9, 1>>(gradient->data()) = g;
  if (hessian) Eigen::Map<Eigen::Matrix<double, 9, 9>>(hessian->data()) = h;
  return value;
}

}  // namespace untangle_detail

namespace {

using untangle_detail::frame_energy;
using Clock = std::chrono::steady_clock;
using Triplets = std::vector<Eigen::Triplet<double>>;

/// A frame that moves: hexahedron `hex`, frame `frame` of hex_frames.
struct Term {
  int hex = 0, frame = 0;
  double inv_scale = 1;
};

/// The energy's data: the moving frames, the fixed ones, the dofs.
struct System {
  const std::vector<Hex>* hexes = nullptr;
  int nb = 0, ni = 0;
  double theta = 0.1;
  double power = 1;  ///< each frame's energy to this power
  std::vector<Term> terms;
  std::vector<Term> fixed;  ///< frames of boundary vertices only
};

/// The reference length h: the boundary's bounding box shared out among
/// the hexahedra, h^3 = box volume / hexahedra (for a flat box, its
/// diagonal over the cube root of the count; 1 for a single point).
double reference_length(const std::vector<Vec3>& boundary, std::size_t hexes) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Vec3& p : boundary) {
    lo = lo.cwiseMin(Eigen::Vector3d(p.x, p.y, p.z));
    hi = hi.cwiseMax(Eigen::Vector3d(p.x, p.y, p.z));
  }
  const Eigen::Vector3d size = (hi - lo).cwiseMax(0.0);
  const double n = static_cast<double>(std::max<std::size_t>(hexes, 1));
  const double volume = size.prod(), diagonal = size.norm();
  if (volume > 0) return std::cbrt(volume / n);
  return diagonal > 0 ? diagonal / std::cbrt(n) : 1.0;
}

System make_system(const std::vector<Vec3>& pts, const std::vector<Hex>& hexes, int nb,
                   double theta) {
  System s;
  s.hexes = &hexes;
  s.nb = nb;
  s.ni = static_cast<int>(pts.size()) - nb;
  s.theta = theta;
  const double h = reference_length({pts.begin(), pts.begin() + nb}, hexes.size());
  for (int k = 0; k < static_cast<int>(hexes.size()); ++k)
    for (int f = 0; f < 9; ++f) {
      bool moves = false;
      for (int i = 0; i < 8; ++i)
        for (int c = 0; c < 3; ++c)
          if (hex_frames[f][c][i] != 0 && hexes[k][i] >= nb) moves = true;
      const Term t{k, f, 1 / (f == 0 ? 4 * h : h)};
      (moves ? s.terms : s.fixed).push_back(t);
    }
  return s;
}

Eigen::Matrix3d frame_matrix(const System& s, const Term& t, const std::vector<Vec3>& pts) {
  const std::array<Vec3, 8> p = hex_points(pts, (*s.hexes)[t.hex]);
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < 8; ++i)
      j.col(c) += hex_frames[t.frame][c][i] * Eigen::Vector3d(p[i].x, p[i].y, p[i].z);
  return j * t.inv_scale;
}

double min_det(const System& s, const std::vector<Term>& terms, const std::vector<Vec3>& pts) {
  double m = std::numeric_limits<double>::infinity();
  for (const Term& t : terms) m = std::min(m, frame_matrix(s, t, pts).determinant());
  return m;
}

/// The scaled Jacobian of one frame (0 if a vector has length 0).
double frame_quality(const System& s, const Term& t, const std::vector<Vec3>& pts) {
  const Eigen::Matrix3d j = frame_matrix(s, t, pts);
  const double lengths = j.col(0).norm() * j.col(1).norm() * j.col(2).norm();
  return lengths > 0 ? j.determinant() / lengths : 0.0;
}

/// "hexahedron 2's corner at vertex 5 (edges to vertices 6 8 2, all on the
/// boundary)", 1-based.
std::string describe_fixed(const System& s, const Term& t) {
  const Hex& h = (*s.hexes)[t.hex];
  std::ostringstream o;
  o << "hexahedron " << t.hex + 1;
  if (t.frame == 0) {
    o << "'s centre frame (all its vertices on the boundary)";
  } else {
    o << "'s corner at vertex " << h[t.frame - 1] + 1 << " (edges to vertices";
    for (int c = 0; c < 3; ++c)
      for (int i = 0; i < 8; ++i)
        if (hex_frames[t.frame][c][i] > 0) o << ' ' << h[i] + 1;
    o << ", all on the boundary)";
  }
  return o.str();
}

/// The lowest frame that cannot move: the scaled Jacobian no placement of
/// the interior vertices can raise (1 and no frame if there is none).
std::pair<double, const Term*> lowest_fixed(const System& s, const std::vector<Vec3>& pts) {
  std::pair<double, const Term*> low{1.0, nullptr};
  for (const Term& t : s.fixed) {
    const double q = frame_quality(s, t, pts);
    if (!low.second || q < low.first) low = {q, &t};
  }
  return low;
}

Eigen::Matrix<double, 9, 9> project_psd(const Eigen::Matrix<double, 9, 9>& h) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> es(h);
  const Eigen::Matrix<double, 9, 1> lambda = es.eigenvalues().cwiseMax(0.0);
  return es.eigenvectors() * lambda.asDiagonal() * es.eigenvectors().transpose();
}

/// Adds one frame's gradient and projected Hessian to the dofs.
void add_term(const System& s, const Term& t, const Eigen::Matrix<double, 9, 1>& gj,
              const Eigen::Matrix<double, 9, 9>& hj, Eigen::VectorXd* grad, Triplets* hess) {
  const Hex& hx = (*s.hexes)[t.hex];
  const HexFrame& f = hex_frames[t.frame];
  const double k = t.inv_scale;
  for (int i = 0; i < 8; ++i) {
    const int vi = hx[i] - s.nb;
    if (vi < 0) continue;
    for (int c = 0; c < 3; ++c)
      if (f[c][i]) grad->segment<3>(3 * vi) += k * f[c][i] * gj.segment<3>(3 * c);
    if (!hess) continue;
    for (int m = 0; m < 8; ++m) {
      const int vm = hx[m] - s.nb;
      if (vm < 0) continue;
      Eigen::Matrix3d block = Eigen::Matrix3d::Zero();
      for (int c = 0; c < 3; ++c)
        for (int e = 0; e < 3; ++e)
          if (f[c][i] && f[e][m]) block += f[c][i] * f[e][m] * hj.block<3, 3>(3 * c, 3 * e);
      if (block.isZero(0.0)) continue;
      for (int r = 0; r < 3; ++r)
        for (int q = 0; q < 3; ++q)
          hess->emplace_back(3 * vi + r, 3 * vm + q, k * k * block(r, q));
    }
  }
}

/// The energy at `pts`; with `grad`, its gradient, and with `hess` the
/// triplets of its (per-frame projected) Hessian over the interior dofs.
double energy(const System& s, const std::vector<Vec3>& pts, double eps, Eigen::VectorXd* grad,
              Triplets* hess) {
  if (grad) *grad = Eigen::VectorXd::Zero(3 * s.ni);
  if (hess) hess->clear();
  double e = 0;
  Eigen::Matrix<double, 9, 1> gj;
  Eigen::Matrix<double, 9, 9> hj;
  const double p = s.power;
  for (const Term& t : s.terms) {
    const Eigen::Matrix3d j = frame_matrix(s, t, pts);
    const double f = frame_energy(j, eps, s.theta, grad ? &gj : nullptr, hess ? &hj : nullptr);
    e += p == 1 ? f : std::pow(f, p);
    if (!grad) continue;
    if (p != 1) {  // d(f^p) = p f^(p-1) df; d2(f^p) = p f^(p-1) d2f + p (p-1) f^(p-2) df df^T
      if (hess) hj = p * std::pow(f, p - 1) * hj + p * (p - 1) * std::pow(f, p - 2) * gj * gj.transpose();
      gj *= p * std::pow(f, p - 1);
    }
    add_term(s, t, gj, hess ? project_psd(hj) : hj, grad, hess);
  }
  return e;
}

std::vector<Vec3> moved(const std::vector<Vec3>& pts, int nb, const Eigen::VectorXd& d, double t) {
  std::vector<Vec3> q = pts;
  for (std::size_t v = nb; v < q.size(); ++v) {
    const std::size_t i = 3 * (v - nb);
    q[v].x += t * d[i];
    q[v].y += t * d[i + 1];
    q[v].z += t * d[i + 2];
  }
  return q;
}

/// The Newton direction: solves (H + shift I) d = -g, raising the shift
/// until the factorisation succeeds.
Eigen::VectorXd newton_direction(const System& s, const Triplets& hess, const Eigen::VectorXd& g) {
  const int n = 3 * s.ni;
  Eigen::SparseMatrix<double> h(n, n);
  h.setFromTriplets(hess.begin(), hess.end());
  double diag = 0;
  for (int i = 0; i < n; ++i) diag = std::max(diag, h.coeff(i, i));
  double shift = 1e-10 * std::max(diag, 1.0);
  for (int attempt = 0; attempt < 12; ++attempt, shift *= 100) {
    Eigen::SparseMatrix<double> a = h;
    for (int i = 0; i < n; ++i) a.coeffRef(i, i) += shift;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(a);
    if (ldlt.info() != Eigen::Success) continue;
    Eigen::VectorXd d = ldlt.solve(-g);
    if (ldlt.info() == Eigen::Success && d.allFinite() && d.dot(g) < 0) return d;
  }
  return -g;  // steepest descent
}

/// One damped Newton step at fixed eps; returns the energy decrease
/// (0 if no step decreased it).
double newton_step(const System& s, std::vector<Vec3>* pts, double eps) {
  Eigen::VectorXd g;
  Triplets hess;
  const double e0 = energy(s, *pts, eps, &g, &hess);
  const Eigen::VectorXd d = newton_direction(s, hess, g);
  const double slope = d.dot(g);
  for (double t = 1; t > 1e-12; t /= 2) {
    std::vector<Vec3> q = moved(*pts, s.nb, d, t);
    const double e = energy(s, q, eps, nullptr, nullptr);
    if (std::isfinite(e) && e <= e0 + 1e-4 * t * slope) {
      *pts = std::move(q);
      return e0 - e;
    }
  }
  return 0;
}

}  // namespace

namespace {

/// The state of a run: the iterate, the best valid one, the limits.
struct Run {
  Run(const std::vector<Hex>& h, const UntangleOptions& o) : hexes(h), opt(o) {}
  const std::vector<Hex>& hexes;
  const UntangleOptions& opt;
  Clock::time_point start = Clock::now();
  std::vector<Vec3> pts, best;
  double best_min = -std::numeric_limits<double>::infinity();
  int iterations = 0;

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start).count(); }
  bool out_of_budget() const {
    return iterations >= opt.max_iterations || elapsed() >= opt.time_limit_s;
  }
  /// Keeps `pts` if it is valid and better than the best so far.
  void consider() {
    const QualityReport q = mesh_quality(pts, hexes, 0);
    if (q.valid() && q.min > best_min) {
      best_min = q.min;
      best = pts;
    }
  }
};

constexpr double barrier_eps = 1e-10;

/// Newton steps at a fixed eps until the decrease is negligible or `steps`
/// were taken; returns the total decrease.
double descend(const System& s, Run* run, double eps, int steps) {
  double gain = 0;
  for (int k = 0; k < steps && !run->out_of_budget(); ++k) {
    const double before = energy(s, run->pts, eps, nullptr, nullptr);
    const double dec = newton_step(s, &run->pts, eps);
    ++run->iterations;
    run->consider();
    gain += dec;
    if (dec <= 1e-12 * std::max(1.0, std::abs(before))) break;
  }
  return gain;
}

/// The minimisations with the eps schedule of Garanzha et al. (2021);
/// true once every frame is positive and the barrier energy converged.
bool untangle_phase(const System& s, Run* run) {
  double dmin = min_det(s, s.terms, run->pts);
  double eps = dmin > 0 ? barrier_eps : 1.0;
  double e_prev = energy(s, run->pts, eps, nullptr, nullptr);
  for (int stalls = 0; !run->out_of_budget() && stalls < 3;) {
    const double gain = descend(s, run, eps, 8);
    const double e = energy(s, run->pts, eps, nullptr, nullptr);
    dmin = min_det(s, s.terms, run->pts);
    if (eps <= barrier_eps && dmin > 0 && gain <= 1e-9 * std::max(1.0, std::abs(e))) return true;
    stalls = gain > 0 ? 0 : stalls + 1;
    const double sigma = std::max(1 - e / e_prev, 0.1);
    const double mu = (1 - sigma) * untangle_detail::chi(dmin, eps);
    eps = dmin < mu ? 2 * std::sqrt(mu * (mu - dmin)) : barrier_eps;
    e_prev = energy(s, run->pts, eps, nullptr, nullptr);
  }
  return false;
}

/// Raising the minimum: from the best valid placement, the barrier energy
/// with each frame's term to the power p = 2, 4, 8 (the sum weighs the
/// worst frames more as p grows); a placement is kept only if its measured
/// minimum scaled Jacobian is higher (Run::consider).
void polish_phase(System s, Run* run) {
  for (const double p : {2.0, 4.0, 8.0, 16.0, 32.0}) {
    if (run->best.empty() || run->out_of_budget()) return;
    run->pts = run->best;
    s.power = p;
    descend(s, run, barrier_eps, 50);
  }
}

}  // namespace

UntangleResult untangle(const std::vector<Vec3>& boundary, const std::vector<Hex>& hexes,
                        int num_vertices, const UntangleOptions& options,
                        const std::vector<Vec3>* start) {
  const int nb = static_cast<int>(boundary.size());
  Run run(hexes, options);
  run.pts = start ? *start : place_interior_vertices(boundary, hexes, num_vertices);
  run.pts.resize(std::max(num_vertices, nb));
  std::copy(boundary.begin(), boundary.end(), run.pts.begin());
  UntangleResult r;
  r.before = mesh_quality(run.pts, hexes);
  run.consider();
  if (!hexes.empty()) {
    const System s = make_system(run.pts, hexes, nb, options.volume_weight);
    const auto [bound, frame] = lowest_fixed(s, run.pts);
    r.boundary_bound = bound;
    if (frame) r.boundary_bound_at = describe_fixed(s, *frame);
    if (bound <= quality_tolerance)
      r.reason = r.boundary_bound_at + " is " + (bound < 0 ? "inverted" : "flat") +
                 ": no placement of the interior vertices can change it";
    if (r.reason.empty() && s.ni > 0 && !s.terms.empty() && untangle_phase(s, &run))
      polish_phase(s, &run);
  }
  r.points = run.best.empty() ? run.pts : run.best;
  r.after = mesh_quality(r.points, hexes);
  r.iterations = run.iterations;
  r.time_s = run.elapsed();
  r.success = r.after.valid() && r.after.min > options.min_quality;
  if (!r.success && r.reason.empty() && r.after.valid())
    r.reason = "the best placement found has a minimum scaled Jacobian of " +
               std::to_string(r.after.min) + ", not above the minimum asked for";
  if (!r.success && r.reason.empty())
    r.reason = run.iterations >= options.max_iterations ? "no valid placement found within the iteration limit"
               : r.time_s >= options.time_limit_s       ? "no valid placement found within the time limit"
                                                        : "no valid placement found (the minimisation stalled)";
  return r;
}

}  // namespace hexcp
