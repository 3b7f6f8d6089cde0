#pragma once
// Printed forms that are the same in every run. GiNaC orders the operands of sums and products
// by hashes of type descriptors' addresses, which move from run to run (address-space layout
// randomisation, core/symbol_order.h), and GiNaC's normal() names temporary symbols in that
// order: the numerator and denominator it gives an expression with roots, sines or exp in it
// (a residual, a condition, a side's value at a point) can be another, equal, fraction in the
// next run. Every printer takes its fractions and its order of atoms from here instead.
#include <ginac/ginac.h>

#include <string>
#include <utility>

#include "check/monomial_order.h"
#include "core/symbol_order.h"

namespace dc::check {

/// core::canonical_key (core/symbol_order.h): a text for e that GiNaC's operand order does not
/// change; equal expressions get equal keys in every run.
using core::canonical_key;

/// e as num/den in lowest terms, the same fraction in every run: the atoms that are not
/// polynomial (functions, roots, constants) stand for variables named by their canonical_key,
/// and FLINT takes the lowest terms of the rational function in those (core/fraction.h).
/// With atoms, also with integer coefficients (integer_coefficients) and square roots out of the
/// denominator: (x + y - 2*sqrt(x*y))/2, not x/2 + y/2 - sqrt(x*y), and sqrt(b)/b, not 1/sqrt(b).
std::pair<GiNaC::ex, GiNaC::ex> canonical_fraction(const GiNaC::ex& e);

/// num/den, expanded, with integer coefficients that share no factor: (a + b)/2, not (a/2 + b/2)/1.
std::pair<GiNaC::ex, GiNaC::ex> integer_coefficients(const GiNaC::ex& num, const GiNaC::ex& den);

/// The fraction every printer shows (console and LaTeX alike): canonical_fraction with integer
/// coefficients that share no factor (a slide writes (a + b)/2, not (a/2 + b/2)/1), and the
/// denominator's leading term, in the one term order, positive.
std::pair<GiNaC::ex, GiNaC::ex> printed_fraction(const GiNaC::ex& e, const MonomialOrder& order);

}  // namespace dc::check
