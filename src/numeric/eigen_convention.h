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

/// Eigen::Quaterniond -> (w, x, y, z). coeffs() stores (x, y, z, w).
inline std::array<double, 4> from_eigen(const Eigen::Quaterniond& q) {
  const auto& c = q.coeffs();
  return {c[3], c[0], c[1], c[2]};
}

}  // namespace dc::numeric
