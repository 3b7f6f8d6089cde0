#pragma once
// Rational functions in FLINT: the core's one conversion from GiNaC to FLINT's fmpq_mpoly, and
// the three questions it answers with it. GiNaC's normal() computes polynomial gcds of
// everything it touches and becomes the bottleneck on products of rotation matrices; here an
// expression is brought to a fraction num/den without any gcd (equal denominators are
// recognised and kept, each distinct subexpression converted once), and a/b = c/d is decided by
// a d = c b in exact FLINT arithmetic, measured ~45x faster than GiNaC's expand on large products.
// Only lowest_terms pays for a gcd (FLINT's, far faster than GiNaC's).
//
// The polynomial ring is Q[the expression's symbols], ordered by name (symbol_order.h): the
// signs FLINT gives a gcd follow the ring's order, which must be the same in every run.
#include <ginac/ginac.h>

#include <optional>
#include <utility>

namespace dc::core {

/// true / false when both are rational functions with rational coefficients in symbols;
/// nullopt when either holds anything else (roots, functions, pi, floating-point numbers) or a
/// denominator that is the zero polynomial.
std::optional<bool> equal_rational_functions(const GiNaC::ex& a, const GiNaC::ex& b);

/// e is zero as a function: decided by FLINT for rational functions, by GiNaC's expand and
/// normal for anything else.
bool identically_zero(const GiNaC::ex& e);

/// Numerator and denominator of e without a common factor, the denominator monic under the
/// ring's order (1 when it is a constant), so that the same rational function always gives the
/// same pair whatever form it came in; GiNaC's numer_denom() for what is not a rational
/// function in symbols (roots, functions).
std::pair<GiNaC::ex, GiNaC::ex> lowest_terms(const GiNaC::ex& e);

/// The numerator of e as a condition e != 0 states it, expanded: of the fraction without gcds
/// for a rational function (its denominator's factors are divisors recorded on their own),
/// GiNaC's normal(e).numer() for anything else. e != 0 exactly where it is != 0, wherever e is
/// defined.
GiNaC::ex numerator(const GiNaC::ex& e);

}  // namespace dc::core
