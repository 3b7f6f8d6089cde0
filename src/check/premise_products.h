#pragma once
// Untrusted search for one kind of real-infeasibility certificate (core/real_system.h): a
// constraint X > 0 (the system's generator X v - 1 with v >= 0, e.g. the negation -c > 0 of a
// condition c >= 0) against premises whose products give -X:
//   -X = sum_m lambda_m m(e),  every lambda_m >= 0,
// m a product of at most two non-negative quantities: the premises' sides e_i (the generators
// e_i - w_i with slack w_i >= 0) and the abstraction's variables that are >= 0 by definition
// (roots, absolute values). Then p = 1 + v sum_m lambda_m m(w) is in the ideal,
//   p = -(X v - 1) + v sum_m lambda_m (m(w) - m(e)),
// and positive term by term; the core checks both. So 1 - c^2 >= 0 is discharged under
// -1 <= c and c <= 1 as (1 + c)(1 - c), which the Groebner basis does not show (it eliminates
// one slack by the other: w1 + w2 = 2).
#include <optional>

#include "core/real_system.h"

namespace dc::check {

/// A certificate of that form for the system, with its cofactors, or nullopt.
std::optional<core::InfeasibilityProof> premise_product_certificate(const core::RealSystem& sys);

}  // namespace dc::check
