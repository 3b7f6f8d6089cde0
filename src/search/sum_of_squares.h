#pragma once
// Untrusted search for a sum-of-squares form p = sum_i w_i b_i^2 (w_i > 0 rational, b_i
// polynomials): the certificate the core's `squares` proofs check (core/sum_of_squares.h).
//
// The heuristic, enough for the course's cases (norms, x^2 + y^2, (x - 1)^2, Lagrange's
// |x|^2 |y|^2 - (x.y)^2): the Gram matrix over the monomials m whose squares m^2 occur in p with
// a positive coefficient, each other term of p split evenly over the pairs of those monomials
// whose product it is, then an exact LDL^T factorisation. It is not complete (a Gram matrix is
// not unique, and only one is tried): nullopt means "none found", not "none exists".
#include <ginac/ginac.h>

#include <optional>
#include <vector>

namespace dc::search {

struct WeightedSquare {
  GiNaC::numeric weight;  // > 0
  GiNaC::ex base;
};

/// p = sum of the weighted squares, exactly (checked by expansion before returning), or
/// nullopt. Deterministic: the monomials are ordered by exponents over the symbols by name.
/// Polynomials beyond max_terms terms, or not polynomials with rational coefficients, give
/// nullopt.
std::optional<std::vector<WeightedSquare>> sum_of_squares(const GiNaC::ex& p,
                                                          std::size_t max_terms = 120);

}  // namespace dc::search
