#pragma once
// Where a value is defined. Operations that divide (x/s, inv, N, tan, negative powers) or take
// roots record what they needed here, so that a verdict can say "proved where |q|^2 != 0"
// instead of silently assuming it.
#include <ginac/ginac.h>

#include <vector>

namespace dc::core {

struct Domain {
  std::vector<GiNaC::ex> nonzero;      // each must be != 0
  std::vector<GiNaC::ex> nonnegative;  // each must be >= 0 (arguments of sqrt)

  void require_nonzero(const GiNaC::ex& e);
  void require_nonnegative(const GiNaC::ex& e);
};

/// The distinct non-constant irreducible factors of the recorded divisors: the conditions a
/// report shows ("q0^2+q1^2+q2^2+q3^2 != 0").
std::vector<GiNaC::ex> nonzero_conditions(const Domain& d);

}  // namespace dc::core
