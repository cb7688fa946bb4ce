// hexcp — geometry: the cell energy of the untangler (geometry/untangle.hpp),
// in Eigen's types: internal to geometry/ and its unit test.
#pragma once

#include <Eigen/Core>

namespace hexcp {

namespace untangle_detail {

/// chi(D, eps) without cancellation for D << 0.
double chi(double d, double eps);

/// f(J) above; with `gradient` and `hessian` (not projected) with respect
/// to J's entries, column by column.
double frame_energy(const Eigen::Matrix3d& j, double eps, double theta,
                    Eigen::Matrix<double, 9, 1>* gradient = nullptr,
                    Eigen::Matrix<double, 9, 9>* hessian = nullptr);

}  // namespace untangle_detail

}  // namespace hexcp
