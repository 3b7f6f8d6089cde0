#pragma once
// The one place that knows Eigen's quaternion conventions. derivcheck writes quaternions
// scalar-first (w, x, y, z). Eigen's constructor Quaterniond(w, x, y, z) is scalar-first too,
// but its storage, coeffs(), is (x, y, z, w). Nothing else in derivcheck touches coeffs() or the
// constructor's argument order: go through these two functions.
#include <Eigen/Geometry>

#include <array>

namespace dc::numeric {

/// (w, x, y, z) -> Eigen::Quaterniond.
inline Eigen::Quaterniond to_eigen(const std::array<double, 4>& wxyz) {
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}

/// (w, v) -> Eigen::Quaterniond: a scalar and a vector part.
inline Eigen::Quaterniond to_eigen(double w, const Eigen::Vector3d& v) {
  return to_eigen({w, v.x(), v.y(), v.z()});
}

/// S(x), the cross-product matrix: S(x) y = x × y.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& x) {
  Eigen::Matrix3d s;
  s << 0, -x.z(), x.y(), x.z(), 0, -x.x(), -x.y(), x.x(), 0;
  return s;
}

/// Eigen::Quaterniond -> (w, x, y, z). coeffs() stores (x, y, z, w).
inline std::array<double, 4> from_eigen(const Eigen::Quaterniond& q) {
  const auto& c = q.coeffs();
  return {c[3], c[0], c[1], c[2]};
}

}  // namespace dc::numeric
