#pragma once
// A value of the numeric twin: the same shapes as core::Value, held in Eigen types, so that the
// operations of the Eigen path are Eigen's own (its quaternion product in particular).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/type.h"

namespace dc::numeric {

using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;

struct NumValue {
  core::Type type;
  Mat m;                 // scalars (1x1) and matrices
  Eigen::Quaterniond q;  // quaternions

  static NumValue scalar(double s) {
    NumValue v{core::Type::scalar(), Mat(1, 1), Eigen::Quaterniond::Identity()};
    v.m(0, 0) = s;
    return v;
  }
  static NumValue matrix(const Mat& m) {
    if (m.rows() == 1 && m.cols() == 1) return scalar(m(0, 0));
    return {core::Type::matrix(unsigned(m.rows()), unsigned(m.cols())), m,
            Eigen::Quaterniond::Identity()};
  }
  static NumValue quaternion(const Eigen::Quaterniond& q) {
    return {core::Type::quaternion(), Mat(0, 0), q};
  }
  double s() const { return m(0, 0); }

  /// Components in core::Value's order (row-major; quaternions w, x, y, z).
  std::vector<double> components() const;
};

}  // namespace dc::numeric
