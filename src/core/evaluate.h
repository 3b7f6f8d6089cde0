#pragma once
// The exact evaluator: a term becomes a Value whose components are GiNaC expressions, built
// only from the operations in algebra.h. Shared subterms (from let and def) are evaluated once.
#include <stdexcept>

#include "core/domain.h"
#include "core/term.h"
#include "core/value.h"

namespace dc::core {

/// The input asks for something that cannot be evaluated (division by the constant zero, a
/// matrix_of that is not linear). A user error, not an internal one; its kind says which, so
/// that the diagnostic code follows the kind and never the wording of the message.
struct EvalError : std::runtime_error {
  enum class Kind { division_by_zero, negative_root, not_linear, undefined };
  EvalError(Kind k, const std::string& what) : std::runtime_error(what), kind(k) {}
  Kind kind;
};

/// The input is too large to evaluate within derivcheck's size limits (verdict `limit`).
struct LimitError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Size limits. A power whose exact expansion could not be held in memory is refused up front.
struct Limits {
  long max_symbolic_exponent = 200;  // |n| for non-atomic scalar bases, quaternions and matrices
  long max_exponent = 10000;         // |n| for anything
};

Value evaluate(const Term& t, Domain& domain, const Limits& limits = {});

}  // namespace dc::core
