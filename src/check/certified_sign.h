#pragma once
// The sign of a number at a sample point, decided so that a verdict can rest on it. Exactly
// where the number is rational or a sum of rational multiples of square roots (exact_zero.h);
// otherwise by ball arithmetic (numeric/ball_ex.h) at 50, 100, 200 and 400 digits, and only
// when the ball excludes 0 at two successive precisions and the two balls agree. A number
// that is zero but not provably so (10^80 sin(1)^2 - 10^80 (1 - cos 2)/2) stays `undecided`
// at every precision: its balls shrink around 0 instead of settling on a value.
#include <ginac/ginac.h>

#include "check/sampler.h"
#include "core/domain.h"

namespace dc::check {

enum class Sign {
  negative,
  zero,  // only ever exact
  positive,
  nonzero,    // exactly nonzero, sign not settled
  undecided,  // nothing can be relied on: never a counterexample, never a satisfied condition
};

struct SignAnswer {
  Sign sign = Sign::undecided;
  bool exact = false;  // by rational arithmetic or exact_zero, not by balls
};

/// The sign of a value without symbols.
SignAnswer certified_sign(const GiNaC::ex& value);

/// The sign of e at the point.
SignAnswer sign_at(const GiNaC::ex& e, const ExactPoint& at);

/// e >= 0 at the point, exactly or certified; false when undecided. For the `>= 0` conditions
/// of a domain (arguments of square roots) and premises `e >= 0`.
bool certainly_nonnegative_at(const GiNaC::ex& e, const ExactPoint& at);

/// e > 0 at the point, exactly or certified.
bool certainly_positive_at(const GiNaC::ex& e, const ExactPoint& at);

/// Every condition of the domain (divisors != 0, arguments of roots >= 0) holds at the point,
/// exactly or certified: the point is inside the domain of both sides.
bool defined_at(const core::Domain& d, const ExactPoint& at);

}  // namespace dc::check
