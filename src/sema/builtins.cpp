#include "sema/builtins.h"

#include <vector>

namespace dc::sema {

using core::Op;

const std::vector<Builtin>& builtins() {
  static const std::vector<Builtin> table = {
      {"dot", 2, Op::dot, "dot(vector, vector) -> scalar"},
      {"cross", 2, Op::cross, "cross(vector, vector) -> vector"},
      {"S", 1, Op::skew, "S(vector) -> 3x3 matrix, the skew matrix with S(x) y = cross(x, y)"},
      {"N", 1, Op::normalize, "N(vector or quaternion) -> x / |x|"},
      {"pure", 1, Op::pure, "pure(vector) -> the quaternion (0, v)"},
      {"conj", 1, Op::conj, "conj(quaternion) -> quaternion"},
      {"inv", 1, Op::inv,
       "inv(quaternion or square matrix) -> conj(q) / |q|^2, or M^-1 = adj(M) / det(M)"},
      {"quat", 4, Op::pair, "quat(w, x, y, z) -> the quaternion (w, [x, y, z])"},
      {"exp", 1, Op::exp,
       "exp(scalar or quaternion) -> e^x; exp((w, v)) = e^w (cos|v|, sin|v| v/|v|)"},
      {"log", 1, Op::log,
       "log(scalar or quaternion) -> ln x (x > 0); log(q) = (ln|q|, acos(w/|q|) v/|v|)"},
      {"acos", 1, Op::acos, "acos(scalar in [-1, 1]) -> the angle in [0, pi]"},
      {"atan2", 2, Op::atan2, "atan2(y, x) -> the angle of the point (x, y), in (-pi, pi)"},
      {"re", 1, Op::re, "re(quaternion) -> scalar part"},
      {"vec", 1, Op::vec, "vec(quaternion) -> vector part"},
      {"norm", 1, Op::norm, "norm(vector, quaternion or scalar) -> |x|"},
      {"norm2", 1, Op::norm2, "norm2(vector, quaternion or scalar) -> |x|^2"},
      {"det", 1, Op::det, "det(square matrix) -> scalar"},
      {"trace", 1, Op::trace, "trace(square matrix) -> scalar"},
      {"sin", 1, Op::sin, "sin(scalar) -> scalar"},
      {"cos", 1, Op::cos, "cos(scalar) -> scalar"},
      {"tan", 1, Op::tan, "tan(scalar) -> scalar"},
      {"sqrt", 1, Op::sqrt, "sqrt(scalar) -> scalar"},
      {"abs", 1, Op::abs, "abs(scalar) -> scalar"},
      {"matrix_of", 2, Op::matrix_of, "matrix_of(vector e, vector p) -> the matrix M with e = M p"},
      {"I3", -1, Op::identity, "I3, the 3x3 identity matrix"},
      {"pi", -1, Op::pi, "pi"},
  };
  return table;
}

const Builtin* find_builtin(std::string_view name) {
  for (const auto& b : builtins())
    if (b.name == name) return &b;
  return nullptr;
}

}  // namespace dc::sema
