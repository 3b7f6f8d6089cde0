#pragma once
#include <stdexcept>

namespace dc::expand {

/// The input cannot be expanded (not a product of quaternions the rules cover, unknown names,
/// an expression that does not parse): E310 in a file, exit 65 from `derivcheck expand`.
struct ExpandError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace dc::expand
