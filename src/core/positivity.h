#pragma once
// Syntactic sign arguments over the reals, the only real-only reasoning the core does itself:
// an expanded polynomial whose every term has a positive coefficient and whose every odd power
// is of a variable known to be >= 0 (a root, an absolute value, a slack) is >= 0 everywhere;
// if one of its terms is a positive constant, or a monomial in positive constants only
// (pi), it is > 0 everywhere. Checked term by term on GiNaC's expansion: nothing is searched.
#include <ginac/ginac.h>

#include <vector>

namespace dc::core {

struct SignFacts {
  std::vector<GiNaC::symbol> nonnegative;  // variables >= 0 by definition
  std::vector<GiNaC::symbol> positive;     // variables > 0 by definition (pi)
};

/// e >= 0 at every real point where the facts hold.
bool termwise_nonnegative(const GiNaC::ex& e, const SignFacts& facts);

/// e > 0 at every real point where the facts hold.
bool termwise_positive(const GiNaC::ex& e, const SignFacts& facts);

}  // namespace dc::core
