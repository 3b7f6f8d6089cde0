#include "sema/type_name.h"

namespace dc::sema {

std::string type_name(const core::Type& t) {
  if (t.is_scalar()) return "scalar";
  if (t.is_quaternion()) return "quaternion";
  if (t.is_vector()) return "vector";
  if (t.is_row()) return "row vector";
  return std::to_string(t.rows) + "x" + std::to_string(t.cols) + " matrix";
}

}  // namespace dc::sema
