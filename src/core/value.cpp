#include "core/value.h"

#include <stdexcept>

namespace dc::core {

Value Value::matrix(unsigned rows, unsigned cols, std::vector<GiNaC::ex> entries) {
  if (entries.size() != rows * cols) throw std::logic_error("Value::matrix: wrong number of entries");
  return {Type::matrix(rows, cols), std::move(entries)};
}

}  // namespace dc::core
