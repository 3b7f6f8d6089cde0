#include "numeric/num_value.h"

#include "numeric/eigen_convention.h"

namespace dc::numeric {

std::vector<double> NumValue::components() const {
  if (type.is_quaternion()) {
    const auto w = from_eigen(q);
    return {w.begin(), w.end()};
  }
  std::vector<double> out;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) out.push_back(m(i, j));
  return out;
}

}  // namespace dc::numeric
