#pragma once
// Where a value is defined. Operations that divide (x/s, inv, N, tan, negative powers) or take
// roots record what they needed here, so that a verdict can say "proved where |q|^2 != 0"
// instead of silently assuming it.
#include <ginac/ginac.h>

#include <optional>
#include <utility>
#include <vector>

namespace dc::core {

struct Domain {
  std::vector<GiNaC::ex> nonzero;      // each must be != 0
  std::vector<GiNaC::ex> nonnegative;  // each must be >= 0 (arguments of sqrt)

  void require_nonzero(const GiNaC::ex& e);
  void require_nonnegative(const GiNaC::ex& e);
};

/// The conditions c != 0 the recorded divisors give: the numerator of each (fraction.h), each
/// once (c and -c vanish together), none for a non-zero constant.
std::vector<GiNaC::ex> nonzero_conditions(const Domain& d);

/// A proposed factorisation of a condition c: c = prod f^k over its pairs (f, k), every k a
/// positive rational (sqrt(e) is (e, 1/2)). Proposed by untrusted code (search/factor.h).
using Factoring = std::vector<std::pair<GiNaC::ex, GiNaC::numeric>>;

/// The conditions with each c != 0 replaced by f != 0 for the factors f of its proposal, when
/// the factors multiply back to c exactly: c^m = prod f^(m k), m the least integer that makes
/// every m k one (m = 2 for roots: no branch of sqrt plays a part); a condition whose proposal
/// is missing or does not multiply back is kept whole. Sound for any proposal: where every
/// factor is defined and non-zero, so is their product, which is c^m.
std::vector<GiNaC::ex> split_conditions(const std::vector<GiNaC::ex>& conditions,
                                        const std::vector<std::optional<Factoring>>& proposals);

}  // namespace dc::core
