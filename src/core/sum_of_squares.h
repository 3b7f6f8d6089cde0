#pragma once
// The one real-only fact of the ZeroProof kind `squares`: over the reals a sum of squares with
// positive coefficients vanishes only where every square does. So when sum_i c_i a_i^2 = 0 at a
// point (its own proof says so) and every c_i > 0, every a_i is 0 there, and with it p = +-a_k.
//
// Why the checks below are enough: the coefficients are positive rationals and the a_i
// polynomials with rational coefficients in the setting's variables, which take real values at
// every real point where the originals are defined (core/abstraction.h). Each term c_i a_i^2 is
// then >= 0, and a sum of such terms that is 0 has every term 0.
#include <optional>

#include "core/zero_proof.h"

namespace dc::core {

/// sum_i c_i a_i^2, expanded, when the proof's squares have that form and p = +-a_which (by
/// expansion); nullopt otherwise. The caller must still show that the sum vanishes (proof.sub).
std::optional<GiNaC::ex> square_sum_for(const GiNaC::ex& p, const ZeroProof& proof);

}  // namespace dc::core
