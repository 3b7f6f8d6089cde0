#pragma once
// Untrusted search for ZeroProofs (core/zero_proof.h) under premises: ideal membership by a
// Groebner basis with cofactors (search/groebner.h), then the sign case t = u for a root t and
// a non-negative u, then the squares of premises that are sums of squares (search/
// sum_of_squares.h: over the reals each square vanishes) as lemmas, then a factor of the
// target that vanishes. Premises e != 0 are in the setting's generators as 1 - t e (the core
// builds them). The core checks whatever this proposes.
#include <optional>
#include <vector>

#include "core/theorem.h"
#include "search/groebner.h"

namespace dc::check {

struct ProofSearch {
  std::optional<std::vector<core::ZeroProof>> proofs;  // one per target, when all were found
  bool hit_limit = false;                              // some search ran out of budget
  bool inconsistent = false;                           // the premises generate the unit ideal
};

/// The variables of the setting's polynomials (its targets', then its generators'), by name:
/// the searches' monomial order follows this list (determinism; the core checks any order).
std::vector<GiNaC::symbol> search_variables(const core::Setting& setting);

ProofSearch search_zero_proofs(const core::Setting& setting, const search::Budget& budget = {});

}  // namespace dc::check
