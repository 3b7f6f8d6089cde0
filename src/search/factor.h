#pragma once
// Factoring, untrusted: the irreducible factors of polynomials (FLINT's fmpq_mpoly_factor), for
// the conditions c != 0 of a Theorem (c != 0 exactly where every factor is non-zero), for the
// conditions a report shows, and for the premise search's "one factor vanishes". GiNaC's
// factor() took most of the time of R(g1 ... g5) on the squared norm of the product. Nothing
// here is trusted: the core accepts a factorisation of a condition only if it multiplies back
// (core/domain.h, split_conditions).
#include <ginac/ginac.h>

#include <optional>
#include <vector>

#include "core/theorem.h"

namespace dc::search {

/// For each polynomial with rational coefficients in symbols, its factorisation over Q: the
/// irreducible factors (integral, primitive, with FLINT's sign) with their multiplicities, and
/// the constant that makes the product exact. Factors found for one polynomial are tried as
/// exact divisors of the next (|g h|^2 = |g|^2 |h|^2), smallest first; what is too large to
/// factor is kept whole. nullopt for what is not such a polynomial, or is zero.
std::vector<std::optional<core::Factoring>> factor_polynomials(const std::vector<GiNaC::ex>& es);

/// The distinct non-constant factors of each polynomial (factor_polynomials without the
/// multiplicities and the constant).
std::vector<std::optional<std::vector<GiNaC::ex>>> numerator_factors(
    const std::vector<GiNaC::ex>& es);

/// A factorisation of each condition: factor_polynomials for polynomials, GiNaC's factor() for
/// what holds roots or functions (sqrt(e) as (e, 1/2): sqrt(e) != 0 iff e != 0), kept whole
/// when it is too large for factor() or holds conjugate(), on which GiNaC 1.8's factor() crashes.
std::vector<std::optional<core::Factoring>> propose_factorings(
    const std::vector<GiNaC::ex>& conditions);

/// The theorem with its conditions split by propose_factorings, as the core checks them.
core::Theorem factor_conditions(const core::Theorem& theorem);

}  // namespace dc::search
