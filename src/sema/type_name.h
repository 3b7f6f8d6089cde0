#pragma once
// The words diagnostics and reports use for a shape: presentation, so not in the core.
#include <string>

#include "core/type.h"

namespace dc::sema {

/// "scalar", "vector", "row vector", "3x3 matrix", "quaternion".
std::string type_name(const core::Type& t);

}  // namespace dc::sema
