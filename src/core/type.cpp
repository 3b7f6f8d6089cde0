#include "core/type.h"

namespace dc::core {

std::string Type::name() const {
  switch (kind) {
    case Kind::scalar: return "scalar";
    case Kind::quaternion: return "quaternion";
    case Kind::matrix: break;
  }
  if (is_vector()) return "vector";
  if (is_row()) return "row vector";
  return std::to_string(rows) + "x" + std::to_string(cols) + " matrix";
}

}  // namespace dc::core
