#pragma once
// The irreducible factors of divisors, for a Theorem's side conditions: d != 0 holds exactly
// where every irreducible factor of d's numerator is non-zero. Factoring is FLINT's
// (fmpq_mpoly_factor); GiNaC's factor() took most of the time of R(g1 ... g5) on the squared
// norm of the product. Each result is checked before it is used: the product of the factors
// found, with their multiplicities, must equal the numerator up to a non-zero constant, so a
// wrong factorisation cannot change the conditions a Theorem states.
#include <ginac/ginac.h>

#include <optional>
#include <vector>

namespace dc::core {

/// For each expression, the distinct irreducible factors over Q of its numerator (written as a
/// fraction without gcds; the denominators are divisors recorded on their own), as integral
/// primitive polynomials, up to sign. Factors found for one expression are tried as exact
/// divisors of the next (|g h|^2 = |g|^2 |h|^2), smallest first; what is too large to factor
/// is kept whole. nullopt for an expression that is not a rational function in symbols (sqrt,
/// sin, pi ...) or whose numerator is zero: the caller factors those by other means.
std::vector<std::optional<std::vector<GiNaC::ex>>> numerator_factors(const std::vector<GiNaC::ex>& es);

}  // namespace dc::core
